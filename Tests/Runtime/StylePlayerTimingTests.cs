using System.Collections;
using MotionStyle.Core.Features;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>
    /// PlayMode: the player's timing is Core's application model. A walker whose clip moves its hips forward at 1 m/s
    /// (root motion, generic avatar with "Hips" as root-motion node) covers a fixed path; with the elderly sample's
    /// ratios (cycle 0.9504, speed 0.6641, from Samples~/NpcWalkStyling/Styles/walk_elderly.sfset) it takes
    /// 1 / 0.6641 = 1.51 times as long as the neutral.
    /// </summary>
    [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class StylePlayerTimingTests : PlayerSceneFixture
    {
        const float PathMetres = 3f, ClipSeconds = TestClipAssets.WalkSeconds;
        const double ElderlyCycleRatio = 0.9504, ElderlySpeedRatio = 0.6641;
        // 5 %: the bound on ground speed; a frame at 60 Hz is 0.6 % of the 3 s neutral walk.
        const double Tolerance = 0.05;

        AnimationClip m_Clip;

        [UnityTest]
        public IEnumerator ElderlyNpc_TakesLongerOverTheSamePath_ByItsSpeedRatio()
        {
            int neutralFrames = 0, elderlyFrames = 0;
            yield return Walk(0f, n => neutralFrames = n);
            yield return Walk(1f, n => elderlyFrames = n);
            double ratio = elderlyFrames / (double)neutralFrames;
            Debug.Log($"frames over {PathMetres} m: neutral {neutralFrames}, elderly {elderlyFrames}, ratio {ratio:F3} (expected {1 / ElderlySpeedRatio:F3})");
            Assert.Greater(elderlyFrames, neutralFrames, "the elderly NPC takes longer");
            Assert.AreEqual(1 / ElderlySpeedRatio, ratio, Tolerance / ElderlySpeedRatio, "by its speed ratio");
        }

        IEnumerator Walk(float intensity, System.Action<int> framesTaken)
        {
            if (m_Root != null) Object.Destroy(m_Root);
            m_Root = new GameObject("Walker");
            m_Root.SetActive(false);
            var hips = new GameObject("Hips").transform;
            hips.SetParent(m_Root.transform, false);
            hips.localPosition = new Vector3(0f, 0.9f, 0f);
            Animator animator = m_Root.AddComponent<Animator>();
            animator.avatar = AvatarBuilder.BuildGenericAvatar(m_Root, "Hips");
            animator.applyRootMotion = true;
            if (m_Clip == null)
            {
                m_Clip = TestClipAssets.Load(TestClipAssets.WalkForward); // an asset: not destroyed in TearDown
                SecondaryFeatureSet elderly = StylePlayerTestRig.CyclicSet("Hips.rx", 2, 0, ElderlyCycleRatio);
                elderly.Temporal.SpeedRatio = ElderlySpeedRatio;
                m_Set = StyleFeatureSet.Create(elderly);
                m_Set.name = "Elderly";
            }
            StylePlayer player = m_Root.AddComponent<StylePlayer>();
            player.NeutralClip = m_Clip;
            player.SetWeight(m_Set, 1f, 0f);
            player.Intensity = intensity;
            player.BindNeutralPhase(new double[] { 0, ClipSeconds }); // one step a second
            m_Root.SetActive(true);
            Vector3 start = m_Root.transform.position;
            int frames = 0;
            while ((m_Root.transform.position - start).sqrMagnitude < PathMetres * PathMetres && frames < 2000)
            {
                yield return null;
                frames++;
            }
            Assert.Less(frames, 2000, "the walker moves (root motion applied)");
            framesTaken(frames);
        }
    }
}

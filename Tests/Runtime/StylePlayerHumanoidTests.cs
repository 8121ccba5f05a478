using System.Collections;
using MotionStyle.Internal;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>
    /// PlayMode on a humanoid rig (Documentation~/unity-verification.md, "Assumptions still open"): the style's ground
    /// speed reaches a humanoid through the default root-motion path (Unity ignores a humanoid's AnimationStream.velocity
    /// write, IN-41394), and a humanoid whose bone Transforms were optimized away still plants its feet, from the goals.
    /// </summary>
    [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class StylePlayerHumanoidTests : FixedFrameTimeFixture
    {
        const int Frames = 120;            // 2 s at 60 Hz
        const double SpeedRatio = 0.5;     // the set's walking speed over the neutral's; cycle ratio 1: root-motion scale 0.5
        const double RatioTolerance = 0.02; // a frame's travel either way at the start (which update the first evaluation follows)

        HumanoidTestRig m_Rig;
        StyleFeatureSet m_Set;

        [TearDown]
        public void TearDown()
        {
            m_Rig?.Dispose();
            m_Rig = null;
            if (m_Set != null) Object.Destroy(m_Set);
        }

        StyleFeatureSet SlowSet()
        {
            var core = StylePlayerTestRig.CyclicSet("Spine Front-Back", 0.05, 0.0, 1.0);
            core.Temporal.SpeedRatio = SpeedRatio;
            StyleFeatureSet set = StyleFeatureSet.Create(core);
            set.name = "Slow";
            return set;
        }

        IEnumerator Travel(float weight, RootMotionPath path, double[] travelled)
        {
            m_Rig?.Dispose();
            m_Rig = new HumanoidTestRig();
            m_Set = m_Set != null ? m_Set : SlowSet();
            m_Rig.Player.RootMotion = path;
            m_Rig.Player.SetWeight(m_Set, weight, 0f);
            m_Rig.Enable();
            yield return null;
            float start = m_Rig.Root.transform.position.z;
            for (int f = 0; f < Frames; f++) yield return null;
            travelled[0] = m_Rig.Root.transform.position.z - start;
        }

        [UnityTest]
        public IEnumerator SlowSet_HalvesTheHumanoidsTravel_OnTheDefaultPath()
        {
            var neutral = new double[1];
            var styled = new double[1];
            yield return Travel(0f, RootMotionPath.AnimatorDelta, neutral);
            Assert.Greater(neutral[0], 1.0, "the neutral walked about 2 m (1 unit/s times the human scale)");
            yield return Travel(1f, RootMotionPath.AnimatorDelta, styled);
            Assert.AreEqual(SpeedRatio, styled[0] / neutral[0], RatioTolerance, "Animator.deltaPosition scaled in OnAnimatorMove");
            var stream = new double[1];
            yield return Travel(1f, RootMotionPath.StreamVelocity, stream);
            // Recorded, not asserted: IN-41394 says the stream write does not take on humanoids (expect about 1).
            Debug.Log($"humanoid travel ratio through AnimationStream.velocity: {stream[0] / neutral[0]:F3}");
        }

        [UnityTest]
        public IEnumerator OptimizedHumanoid_PlantsFromTheGoals()
        {
            m_Rig = new HumanoidTestRig();
            m_Set = SlowSet();
            AnimatorUtility.OptimizeTransformHierarchy(m_Rig.Root, new string[0]);
            m_Rig.Player.SetWeight(m_Set, 1f, 0f);
            m_Rig.Enable();
            yield return null;
            Assert.That(m_Rig.Animator.GetBoneTransform(HumanBodyBones.LeftFoot), Is.Null, "the Transforms are gone");
            Assert.That(m_Rig.Player.PlantsFromGoals, Is.True, "before the fix the foot plant switched itself off");
            for (int f = 0; f < 30; f++) yield return null; // the job runs the goal path without throwing
        }
    }
}

using System.Collections;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>
    /// PlayMode: the player follows the direction the character travels frame by frame (root motion read from the
    /// animation stream, AnimationStream.velocity) and plays a forward-walk set whole while it walks forward, only its
    /// posture (DirectionRule: the phase mean at DirectionRule.PostureOnlyWeight) while it walks backward, without a rebind. The set sways the
    /// spine about x by 10 + 4 sin(2 pi phase) degrees; its posture-only table is PostureOnlyWeight x 10 degrees throughout.
    /// </summary>
    [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class StylePlayerDirectionTests : PlayerSceneFixture
    {
        const double Offset = 10, Amplitude = 4;
        // The smoothed velocity (0.5 s) and the 0.4 s cross-fade settle well within 2 s of walking.
        const int SettleFrames = 120;
        // Float tables and a rotation read back through the stream: a tenth of a degree.
        const float AngleToleranceDegrees = 0.1f;

        // Turned a quarter round, the character walks +x in the world but forward in its own frame: the direction is
        // the avatar-frame one (this is what checks that the stream's velocity is read in the avatar's frame).
        [UnityTest]
        public IEnumerator ForwardWalk_TurnedAQuarter_StaysForward_AndPlaysTheWholeSet()
        {
            Transform spine = Build(TestClipAssets.WalkForward, 90f, out StylePlayer player);
            float min = float.MaxValue, max = float.MinValue;
            for (int frame = 0; frame < 2 * SettleFrames; frame++)
            {
                yield return null;
                if (frame < SettleFrames) continue;
                float angle = SpineDegrees(spine);
                min = System.Math.Min(min, angle);
                max = System.Math.Max(max, angle);
            }
            Assert.AreEqual(TravelDirection.Forward, player.Travel);
            Assert.AreEqual(Offset + Amplitude, max, 0.5, "the whole cycle form: up to 14 degrees");
            Assert.AreEqual(Offset - Amplitude, min, 0.5, "down to 6 degrees");
        }

        [UnityTest]
        public IEnumerator BackwardWalk_WithAForwardSet_PlaysThePostureOnly()
        {
            Transform spine = Build(TestClipAssets.WalkBackward, 0f, out StylePlayer player);
            for (int frame = 0; frame < SettleFrames; frame++) yield return null;
            Assert.AreEqual(TravelDirection.Backward, player.Travel, "followed from the root motion, not rebound");
            for (int frame = 0; frame < 30; frame++)
            {
                yield return null;
                Assert.AreEqual((float)(DirectionRule.PostureOnlyWeight * Offset), SpineDegrees(spine), AngleToleranceDegrees, "the phase mean at the rule's weight");
            }
        }

        Transform Build(string clipName, float yawDegrees, out StylePlayer player)
        {
            m_Root = new GameObject("Walker");
            m_Root.SetActive(false);
            m_Root.transform.rotation = Quaternion.Euler(0f, yawDegrees, 0f);
            var hips = new GameObject("Hips").transform;
            hips.SetParent(m_Root.transform, false);
            hips.localPosition = new Vector3(0f, 0.9f, 0f);
            var spine = new GameObject("Spine").transform;
            spine.SetParent(hips, false);
            spine.localPosition = new Vector3(0f, 0.1f, 0f);
            Animator animator = m_Root.AddComponent<Animator>();
            animator.avatar = AvatarBuilder.BuildGenericAvatar(m_Root, "Hips");
            animator.applyRootMotion = true;
            SecondaryFeatureSet set = StylePlayerTestRig.CyclicSet("Spine.rx", Amplitude, Offset, 1);
            set.Source.Travel = TravelDirection.Forward;
            m_Set = StyleFeatureSet.Create(set);
            m_Set.name = "Sway";
            player = m_Root.AddComponent<StylePlayer>();
            player.NeutralClip = TestClipAssets.Load(clipName);
            player.SetWeight(m_Set, 1f, 0f);
            player.FootIkWeight = 0f;
            player.BindNeutralPhase(new double[] { 0, TestClipAssets.WalkSeconds }); // one step a second
            m_Root.SetActive(true);
            return spine;
        }

        // The spine's rotation about its local x axis, degrees (the only rotation the set gives it).
        static float SpineDegrees(Transform spine)
        {
            Quaternion q = spine.localRotation;
            return (float)(2 * System.Math.Atan2(q.x, q.w) * 180 / System.Math.PI);
        }
    }
}

using System.Collections;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using UnityEngine.TestTools.Constraints;
using Is = UnityEngine.TestTools.Constraints.Is;

namespace MotionStyle.Tests
{
    /// <summary>PlayMode tests of <see cref="StylePlayer"/> on a code-built generic biped (see <see cref="StylePlayerTestRig"/>).</summary>
    [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class StylePlayerTests : FixedFrameTimeFixture
    {
        const float NeutralToleranceDegrees = 1e-3f; // weight 0 adds exactly nothing; this is float noise only
        const float StanceToleranceMetres = 0.005f;  // 5 mm: the IK lands within its 1 % soft zone of an 0.8 m leg
        const float SwayFootMotionMetres = 0.02f;    // without IK the 8 degree sway moves the ankle several cm

        StylePlayerTestRig m_Rig;

        [TearDown]
        public void TearDown()
        {
            m_Rig?.Dispose();
            m_Rig = null;
        }

        [UnityTest]
        public IEnumerator Player_BuildsItsGraphOnEnable_AndTearsItDownOnDisable()
        {
            m_Rig = new StylePlayerTestRig(1f);
            Assert.That(m_Rig.Player.IsPlaying, Is.False, "nothing is built while the object is inactive");
            m_Rig.Enable();
            Assert.That(m_Rig.Player.IsPlaying, Is.True);
            yield return null;
            m_Rig.Player.enabled = false;
            Assert.That(m_Rig.Player.IsPlaying, Is.False, "OnDisable destroys the graph (and frees its native arrays)");
            m_Rig.Player.enabled = true;
            Assert.That(m_Rig.Player.IsPlaying, Is.True, "and OnEnable builds it again");
            Assert.AreEqual(1f, m_Rig.Player.GetWeight(m_Rig.Sway), 0f, "re-enabling keeps the blend");
            yield return null;
        }

        [UnityTest]
        public IEnumerator WeightZero_LeavesTheNeutralPoseUnchanged()
        {
            m_Rig = new StylePlayerTestRig(0f);
            Quaternion[] rest = LocalRotations();
            m_Rig.Enable();
            for (int frame = 0; frame < 20; frame++)
            {
                yield return null;
                Quaternion[] now = LocalRotations();
                for (int i = 0; i < rest.Length; i++)
                    Assert.That(Quaternion.Angle(rest[i], now[i]), Is.LessThan(NeutralToleranceDegrees), $"bone {i}, frame {frame}");
            }
            Assert.AreEqual(1f, m_Rig.Player.SpeedFactor, 0f, "weight 0 plays the clip at its own speed");
        }

        [UnityTest]
        public IEnumerator Fade_CompletesInTheGivenTime_AtTheTargetWeights()
        {
            m_Rig = new StylePlayerTestRig(1f);
            m_Rig.Enable();
            yield return null;
            const float fadeSeconds = 0.5f;
            int completedAtFrame = -1, frame = 0;
            m_Rig.Player.FadeCompleted += _ => completedAtFrame = frame;
            m_Rig.Player.SetStyle(m_Rig.Lean, fadeSeconds);
            Assert.That(m_Rig.Player.IsFading, Is.True);
            for (frame = 1; frame <= 40 && completedAtFrame < 0; frame++)
            {
                yield return null;
                if (completedAtFrame < 0)
                    Assert.That(m_Rig.Player.GetWeight(m_Rig.Lean), Is.LessThan(1f), "not there before the fade ends");
            }
            Assert.AreEqual(Mathf.RoundToInt(fadeSeconds / FrameSeconds), completedAtFrame, "30 frames of 1/60 s");
            Assert.AreEqual(1f, m_Rig.Player.GetWeight(m_Rig.Lean), 0f);
            Assert.AreEqual(0f, m_Rig.Player.GetWeight(m_Rig.Sway), 0f);
            Assert.AreEqual(1 / 0.8, m_Rig.Player.SpeedFactor, 1e-5, "the speed arrives with the weights: 1 / temporal");
        }

        [UnityTest]
        public IEnumerator Step_AllocatesNoGcMemory_EvenMidFade()
        {
            m_Rig = new StylePlayerTestRig(1f);
            m_Rig.Enable();
            yield return null;
            m_Rig.Player.SetStyle(m_Rig.Lean, 2f);
            yield return null;
            Assert.That(() => m_Rig.Player.Step(FrameSeconds), Is.Not.AllocatingGCMemory());
        }

        [UnityTest]
        public IEnumerator FootIk_KeepsStanceFeetWithinTolerance()
        {
            m_Rig = new StylePlayerTestRig(1f);
            m_Rig.Enable();
            // A coroutine resumes after Update, before this frame's animation: two frames in, the transforms hold
            // an animated (styled, planted) pose.
            yield return null;
            yield return null;
            Vector3 left = m_Rig.Left[2].position, right = m_Rig.Right[2].position;
            for (int frame = 0; frame < 60; frame++)
            {
                yield return null;
                Assert.That(Vector3.Distance(left, m_Rig.Left[2].position), Is.LessThan(StanceToleranceMetres), $"left ankle, frame {frame}");
                Assert.That(Vector3.Distance(right, m_Rig.Right[2].position), Is.LessThan(StanceToleranceMetres), $"right ankle, frame {frame}");
            }

            // The same sway without IK moves the feet: the test above measures the IK, not a style too weak to matter.
            m_Rig.Player.FootIkWeight = 0f;
            float moved = 0f;
            for (int frame = 0; frame < 60; frame++)
            {
                yield return null;
                moved = Mathf.Max(moved, Vector3.Distance(left, m_Rig.Left[2].position));
            }
            Assert.That(moved, Is.GreaterThan(SwayFootMotionMetres));
        }

        Quaternion[] LocalRotations()
        {
            var all = new Quaternion[1 + m_Rig.Left.Length + m_Rig.Right.Length];
            all[0] = m_Rig.Hips.localRotation;
            for (int i = 0; i < m_Rig.Left.Length; i++)
            {
                all[1 + i] = m_Rig.Left[i].localRotation;
                all[1 + m_Rig.Left.Length + i] = m_Rig.Right[i].localRotation;
            }
            return all;
        }
    }
}

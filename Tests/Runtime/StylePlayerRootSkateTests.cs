using System.Collections;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;

namespace MotionStyle.Tests
{
    /// <summary>
    /// PlayMode check of the root skate removal's Unity assumption (Documentation~/unity-verification.md, "Root skate
    /// removal through root motion"): the test biped (<see cref="StylePlayerTestRig"/>, both feet in contact throughout)
    /// plays <see cref="TestClipAssets.WalkForward"/> as root motion, so its planted feet glide forward with the body at
    /// 1 m/s. With the removal the job measures that skate on the pose and <c>OnAnimatorMove</c> takes it out of the
    /// travel a frame later, so the character stays within a few frames' travel of its start; without it, it travels.
    /// If the job's world positions did not move with the transform's root motion, the skate would read 0 and the
    /// character would travel either way (the fallback: Remove Root Skate off, the IK alone).
    /// </summary>
    [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class StylePlayerRootSkateTests : FixedFrameTimeFixture
    {
        const int Frames = 120; // 2 s at 60 Hz
        // One frame's travel at the clip's 1 m/s is 1.7 cm: the root takes the skate a frame late (or in the same frame,
        // if Unity's passes run the other way), plus which update the first evaluation follows.
        const float HeldWithinMetres = 0.1f;

        StylePlayerTestRig m_Rig;

        [TearDown]
        public void TearDown()
        {
            m_Rig?.Dispose();
            m_Rig = null;
        }

        IEnumerator Travel(bool removeRootSkate, float[] travelled)
        {
            m_Rig?.Dispose();
            m_Rig = new StylePlayerTestRig(1f);
            var animator = m_Rig.Root.GetComponent<Animator>();
            animator.avatar = AvatarBuilder.BuildGenericAvatar(m_Rig.Root, "Hips"); // the hips' travel is root motion
            animator.applyRootMotion = true;
            m_Rig.Player.NeutralClip = TestClipAssets.Load(TestClipAssets.WalkForward);
            m_Rig.Player.RemoveRootSkate = removeRootSkate;
            m_Rig.Enable();
            yield return null;
            Vector3 start = m_Rig.Root.transform.position;
            for (int f = 0; f < Frames; f++) yield return null;
            Vector3 moved = m_Rig.Root.transform.position - start;
            travelled[0] = (float)System.Math.Sqrt(moved.x * moved.x + moved.z * moved.z);
        }

        [UnityTest]
        public IEnumerator GlidingStanceFeet_TheRootMotionTakesTheirSkateOut()
        {
            var without = new float[1];
            var with = new float[1];
            yield return Travel(false, without);
            yield return Travel(true, with);
            Debug.Log($"travel over {Frames} frames: {without[0]:F3} m without the root skate removal, {with[0]:F3} m with it");
            Assert.Greater(without[0], 1f, "without the removal the character travels by the clip's root motion (scaled by the set's cadence)");
            Assert.Less(with[0], HeldWithinMetres, "with it the planted feet hold the character where it stood");
        }
    }
}

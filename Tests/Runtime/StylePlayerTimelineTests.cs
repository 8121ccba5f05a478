using System.Collections;
using MotionStyle.Internal;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>
    /// PlayMode: one non-gait set plays Core's timeline path. The walker's clip (<see cref="TestClipAssets.WalkForward"/>)
    /// moves the hips along +z at 1 m/s for 10 s, so the root motion Unity streams is the clip time it was set to, in
    /// metres: the character must be where the model's target time (<see cref="StyleFrame.TargetSeconds"/>, Core's
    /// <see cref="StyleApplication.ForTimelineOfClip"/> stepped at the fixture's frame time) puts it, every frame, and stop
    /// at 10 m when the style's timeline ends (not wrap to the clip's start). This is the check of the root-motion claim in
    /// Documentation~/unity-verification.md: one SetTime a frame streams the clip's root motion from the previous time.
    /// </summary>
        [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class StylePlayerTimelineTests : PlayerSceneFixture
    {
        // The style lasts half the neutral (temporal 0.5: 5 s over the 10 s clip), at the rig's analysis rate.
        const double Temporal = 0.5, Rate = StylePlayerTestRig.FrameRate;
        const int StyleFrames = 301, ClipFrames = 601;
        // Which frame's update the first evaluation follows is Unity's: one frame of the fastest clip motion (the map's
        // slope is steepest at the start, 600 sqrt(p) target frames) bounds it; see the per-frame check below.
        const int FramesAfterEnd = 60;

        // A non-gait set: a constant 2-degree hips pitch over 5 s of its own timeline, no cycle form.
        static SecondaryFeatureSet TimelineSet()
        {
            var posture = new double[StyleFrames][];
            var movement = new double[StyleFrames][];
            for (int f = 0; f < StyleFrames; f++) { posture[f] = new[] { 2.0 }; movement[f] = new[] { 0.0 }; }
            return new SecondaryFeatureSet
            {
                Source = { FrameRate = Rate, FrameCount = StyleFrames },
                Temporal = { Ratio = Temporal, RatioSource = TemporalRatio.Length },
                Dofs = new[] { new DofFeature("Hips.rx", 1, 4) },
                Timeline = { Movement = movement, Posture = posture, PostureAverage = new[] { 2.0 } },
            };
        }

        // The measured alignment (the clip's frame for each set frame): a square root, so the timeline is far from a uniform retiming.
        static double[] Alignment()
        {
            var clipFrames = new double[StyleFrames];
            for (int y = 0; y < StyleFrames; y++) clipFrames[y] = (ClipFrames - 1) * System.Math.Sqrt(y / (double)(StyleFrames - 1));
            return clipFrames;
        }

        [UnityTest]
        public IEnumerator NonGaitSet_MovesTheRootByTheModelsTargetTime_AndStopsAtTheEnd()
        {
            m_Root = new GameObject("Actor");
            m_Root.SetActive(false);
            var hips = new GameObject("Hips").transform;
            hips.SetParent(m_Root.transform, false);
            hips.localPosition = new Vector3(0f, 0.9f, 0f);
            Animator animator = m_Root.AddComponent<Animator>();
            animator.avatar = AvatarBuilder.BuildGenericAvatar(m_Root, "Hips");
            animator.applyRootMotion = true;
            m_Set = StyleFeatureSet.Create(TimelineSet());
            m_Set.name = "Timeline";
            StylePlayer player = m_Root.AddComponent<StylePlayer>();
            player.NeutralClip = TestClipAssets.Load(TestClipAssets.WalkForward);
            player.SetWeight(m_Set, 1f, 0f);
            player.BindAlignment(m_Set, Alignment());

            // The Core computation the player makes each frame (and `apply --runtime` makes): the model's target time.
            StyleApplication model = StyleApplication.ForTimelineOfClip(Temporal, Alignment(), StyleFrames, ClipFrames, Rate);
            StyleRates rates = model.Rates(new[] { 1.0 }, 1);
            double duration = model.DurationSeconds(rates);
            int frames = (int)System.Math.Ceiling(duration / FrameSeconds) + FramesAfterEnd;
            var expected = new double[frames + 2];
            StyleClock clock = default;
            for (int k = 0; k < expected.Length; k++)
            {
                if (k > 0) model.Advance(ref clock, FrameSeconds, rates);
                model.Sample(clock, rates, out StyleFrame frame);
                expected[k] = TestClipAssets.WalkMetresPerSecond * frame.TargetSeconds;
            }

            m_Root.SetActive(true);
            Vector3 start = m_Root.transform.position;
            double worst = 0, last = 0;
            for (int k = 1; k <= frames; k++)
            {
                yield return null;
                double z = m_Root.transform.position.z - start.z;
                // Within one frame of the clip's motion either side of frame k (which update Unity's first evaluation follows).
                double slack = System.Math.Abs(expected[k + 1] - expected[k - 1]) + 1e-3;
                Assert.AreEqual(expected[k], z, slack, $"frame {k}: the root is at the model's target time");
                Assert.GreaterOrEqual(z, last - 1e-4, $"frame {k}: the root never jumps back (no wrap)");
                worst = System.Math.Max(worst, System.Math.Abs(z - expected[k]));
                last = z;
            }
            Debug.Log($"timeline over {duration:F3} s: worst root offset from the model {worst * 100:F2} cm; at the end {last:F4} m");
            Assert.AreEqual(TestClipAssets.WalkMetresPerSecond * TestClipAssets.WalkSeconds, last, 0.01, "the whole clip's root motion once, held after the end");
        }

#if UNITY_EDITOR // the Inspector edit goes through SerializedObject
        // The review's A2 (Unity IN-36756): a gait walk, then a non-gait set (the timeline path), then the set removed (the
        // gait path again). Before the fix each switch set the clip to 0 and Unity streamed the jump: the character leapt
        // back by the clip's travel since its start. Now no frame moves the root backwards or by more than a frame of the
        // clip's own travel (1 m/s x 1/60 s; the timeline plays the clip at most at 1 / temporal over the quadratic map's
        // steepest stretch, 2 x, so twice that is the bound), on both root-motion paths.
        [UnityTest]
        public IEnumerator GaitToTimelineAndBack_NeverMovesTheRootBackOrByMoreThanTheClipsTravel(
            [Values(false, true)] bool streamVelocity)
        {
            m_Root = new GameObject("Actor");
            m_Root.SetActive(false);
            var hips = new GameObject("Hips").transform;
            hips.SetParent(m_Root.transform, false);
            hips.localPosition = new Vector3(0f, 0.9f, 0f);
            Animator animator = m_Root.AddComponent<Animator>();
            animator.avatar = AvatarBuilder.BuildGenericAvatar(m_Root, "Hips");
            animator.applyRootMotion = true;
            m_Set = StyleFeatureSet.Create(TimelineSet());
            m_Set.name = "Timeline";
            StylePlayer player = m_Root.AddComponent<StylePlayer>();
            player.RootMotion = streamVelocity ? RootMotionPath.StreamVelocity : RootMotionPath.AnimatorDelta;
            player.NeutralClip = TestClipAssets.Load(TestClipAssets.WalkForward);
            m_Root.SetActive(true);

            double maxStep = 2 * TestClipAssets.WalkMetresPerSecond * FrameSeconds / Temporal + 1e-4;
            float last = m_Root.transform.position.z;
            IEnumerator Frames(int count, string stage)
            {
                for (int k = 0; k < count; k++)
                {
                    yield return null;
                    float z = m_Root.transform.position.z;
                    Assert.GreaterOrEqual(z, last - 1e-4f, $"{stage}, frame {k}: the root moves backwards");
                    Assert.LessOrEqual(z - last, maxStep, $"{stage}, frame {k}: the root jumps");
                    last = z;
                }
            }
            yield return Frames(90, "neutral gait");
            Assert.Greater(last, 1f, "the neutral walked 1.5 s at 1 m/s");
            player.SetWeight(m_Set, 1f, 0f); // one non-gait set: the timeline path
            yield return Frames(90, "into the timeline");
            var so = new UnityEditor.SerializedObject(player); // off the (empty) Styles list: fades out, leaves, the gait path again
            so.FindProperty("m_Styles").arraySize = 1;
            so.FindProperty("m_Styles").GetArrayElementAtIndex(0).FindPropertyRelative("m_Set").objectReferenceValue = m_Set;
            so.ApplyModifiedProperties();
            yield return null;
            so.FindProperty("m_Styles").arraySize = 0;
            so.ApplyModifiedProperties();
            yield return Frames(60, "back to the gait");
            Assert.AreEqual(0, player.StyleCount, "the set left the blend");
        }
#endif
    }
}

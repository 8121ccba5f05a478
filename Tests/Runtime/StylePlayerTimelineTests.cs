using System.Collections;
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
                FrameRate = Rate,
                FrameCount = StyleFrames,
                Temporal = Temporal,
                TemporalSource = TemporalRatio.Length,
                Dofs = new[] { new DofFeature { Name = "Hips.rx", Weight = 1, Omega = 4 } },
                Movement = movement,
                Posture = posture,
                PostureAverage = new[] { 2.0 },
            };
        }

        // The baked alignment (the set's frame for each clip frame): quadratic, so the timeline is far from a uniform retiming.
        static double[] Alignment()
        {
            var styleFrames = new double[ClipFrames];
            for (int i = 0; i < ClipFrames; i++)
            {
                double u = i / (double)(ClipFrames - 1);
                styleFrames[i] = (StyleFrames - 1) * u * u;
            }
            return styleFrames;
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
    }
}

using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class PlayerModelTests
    {
        [Test]
        public void NoSets_PlaysTheNeutralGait_OverTheAssumedPhase()
        {
            // A 2 s clip of 1.5 cycles from phase 0.25: two phase "frames" over one play, rate (2 - 1) / 2 s.
            StyleApplication model = PlayerModel.Build(false, new double[0], new double?[0], null, 0, 0, 2.0, null, 0.25, 1.5);
            Assert.That(model.UsesPhase, Is.True);
            Assert.That(model.SetCount, Is.EqualTo(1), "the neutral's own cadence");
            Assert.That(model.FrameRate, Is.EqualTo(0.5).Within(1e-12));
            model.Sample(default, model.Rates(new[] { 1.0 }, 1), out StyleFrame frame);
            Assert.That(frame.Pose.PhaseCycles, Is.EqualTo(0.25).Within(1e-12));
        }

        [Test]
        public void ZeroCyclesPerPlay_IsRaisedToTheMinimum()
        {
            // The same model as one built over [0, MinCyclesPerPlay] directly, at every clock sampled.
            StyleApplication model = PlayerModel.Build(false, new[] { 0.9 }, new double?[] { 0.7 }, null, 0, 0, 1.0, null, 0, 0);
            StyleApplication expected = StyleApplication.ForGait(new[] { 0.9 }, new double?[] { 0.7 }, GaitLoop.Loop(new[] { 0, PlayerModel.MinCyclesPerPlay }), 1.0);
            StyleRates rates = model.Rates(new[] { 1.0 }, 1);
            for (double poseFrame = 0; poseFrame < 3; poseFrame += 0.37)
            {
                model.Sample(new StyleClock { PoseFrame = poseFrame }, rates, out StyleFrame frame);
                expected.Sample(new StyleClock { PoseFrame = poseFrame }, rates, out StyleFrame want);
                Assert.That(frame.Pose.PhaseCycles, Is.EqualTo(want.Pose.PhaseCycles), $"pose frame {poseFrame}");
            }
            Assert.That(rates.PeriodRatio, Is.EqualTo(0.9).Within(1e-12), "the set's own cadence, not the neutral's");
        }

        [Test]
        public void OneTimelineSet_PlaysTheTimeline_OverTheClipsFramesAtTheSetsRate()
        {
            // A 10 s clip at the set's 60 Hz: 601 frames; no alignment: the 301-frame style stretched uniformly.
            StyleApplication model = PlayerModel.Build(true, new[] { 0.5 }, new double?[] { null }, null, 301, 60, 10.0, null, 0, 1);
            Assert.That(model.UsesPhase, Is.False);
            Assert.That(model.TargetFrames, Is.EqualTo(601));
            model.Sample(new StyleClock { Progress = 0.5 }, model.Rates(new[] { 1.0 }, 1), out StyleFrame frame);
            Assert.That(frame.TargetSeconds, Is.EqualTo(5.0).Within(1e-9), "half the style's timeline is half the clip");
        }
    }
}

#nullable enable
using System;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    // A switch between the gait path and the timeline path, frame by frame as the Unity player runs it, on a clip whose
    // root walks forward at a constant speed. Unity is modelled as IN-36756 shows it: each evaluation streams the root's
    // displacement between the clip's previous and current local time, whether it advanced or was set.
    public class PathSwitchTests
    {
        const double Dt = 1.0 / 60;
        const double ClipSeconds = 2;          // a two-cycle walk loop
        const double RootMetresPerSecond = 1.5;
        const double ClipRate = 60;
        // The clip's own travel in one frame at the fastest the model plays it here (cadence 1, timeline stretched by 1.2).
        const double FrameTravel = RootMetresPerSecond * Dt;
        const double Rounding = 1e-9;

        static StyleApplication Gait() =>
            StyleApplication.ForGait(new[] { 1.0 }, new double?[] { null }, GaitLoop.Loop(new[] { 0.0, 2.0 }), 1 / ClipSeconds);

        static StyleApplication Timeline() =>
            StyleApplication.ForTimelineOfClip(1.2, null, 100, (int)(ClipSeconds * ClipRate) + 1, ClipRate);

        sealed class Simulation
        {
            public StyleApplication Model = Gait();
            public StyleClock Clock;
            public double ClipTime;       // the clip playable's local time
            public bool Discard;          // drop the next evaluation's root motion
            public bool UseSpeedToTarget; // the timeline path's SetSpeed alternative
            readonly WeightFader _fader = new WeightFader(1);
            readonly float[] _weights = new float[1];
            bool _resetClip;

            public Simulation() { _fader.SetTarget(0, 1); _fader.Begin(0); }

            public void Rebind(StyleApplication model, bool fixedSwitch)
            {
                bool wasTimeline = !Model.UsesPhase;
                Model = model;
                if (fixedSwitch) Clock = PathSwitch.Rebound(wasTimeline, model, Clock, ClipTime, out Discard);
                else if (wasTimeline != !model.UsesPhase) { Clock = default; _resetClip = true; } // the old SetTime(0) twice, streamed anyway
            }

            // One frame: the player's Update (StylePlayback.Step, then the clip's speed or time), Unity's evaluation, OnAnimatorMove.
            public double Frame()
            {
                double before = ClipTime;
                if (_resetClip) { ClipTime = 0; _resetClip = false; }
                StylePlayback.Step(Model, _fader, ref Clock, Dt, 1, new ArrayBuffer<float>(_weights), out StyleRates rates, out StyleFrame frame);
                if (Model.UsesPhase) ClipTime += Dt / rates.PeriodRatio;
                else if (UseSpeedToTarget && PathSwitch.TrySpeedTo(ClipTime, frame.TargetSeconds, Dt, out double speed)) ClipTime += speed * Dt;
                else { if (UseSpeedToTarget) Discard = true; ClipTime = Math.Min(frame.TargetSeconds, ClipSeconds - 1e-4); }
                double moved = RootMetresPerSecond * (ClipTime - before);
                if (Discard) { Discard = false; moved = 0; }
                return moved;
            }

            public double PoseClipTime()
            {
                Model.Sample(Clock, Model.Rates(new[] { 1.0 }, 1), out StyleFrame frame);
                return frame.Pose.FrameA / Model.FrameRate;
            }
        }

        static void Run(Simulation sim, double seconds, string stage)
        {
            for (int f = 0; f < (int)Math.Round(seconds / Dt); f++)
            {
                double moved = sim.Frame();
                Assert.That(moved, Is.GreaterThanOrEqualTo(-Rounding), $"{stage}, frame {f}: the root moves backwards");
                Assert.That(moved, Is.LessThanOrEqualTo(FrameTravel + Rounding), $"{stage}, frame {f}: the root jumps further than a frame of the clip's travel");
            }
        }

        [TestCase(false)]
        [TestCase(true)]
        public void GaitToTimelineAndBack_NoFrameMovesBackOrFurtherThanTheClipsTravel(bool speedToTarget)
        {
            var sim = new Simulation { UseSpeedToTarget = speedToTarget };
            Run(sim, 1.3, "gait");
            sim.Rebind(Timeline(), true);
            Run(sim, 1.0, "into the timeline");
            sim.Rebind(Gait(), true);
            double clip = sim.ClipTime;
            Assert.That(sim.PoseClipTime(), Is.EqualTo(clip).Within(1e-9), "the gait clock is seeded at the clip's time: the job's phase is the pose's");
            Run(sim, 1.0, "back to the gait");
        }

        [Test]
        public void TheOldReset_JumpsBack_AsIN36756Shows()
        {
            // What the test above would see before the fix: the reset streamed as root motion.
            var sim = new Simulation();
            Run(sim, 1.3, "gait");
            sim.Rebind(Timeline(), false);
            Assert.That(sim.Frame(), Is.LessThan(-1.9), "1.95 m back: the clip's travel over the 1.3 s since its start");
        }

        [Test]
        public void TheSamePath_KeepsTheClock()
        {
            var clock = new StyleClock { Seconds = 3, PoseFrame = 7.5, PathFrame = 7, Progress = 0.4 };
            StyleClock after = PathSwitch.Rebound(false, Gait(), clock, 1.1, out bool discard);
            Assert.That(after, Is.EqualTo(clock));
            Assert.That(discard, Is.False);
        }

        [TestCase(1.0, 1.1, 0.1, true, 1.0)]
        [TestCase(1.0, 1.0, 0.1, true, 0.0)]
        [TestCase(1.0, 0.5, 0.1, false, 0.0)]
        [TestCase(1.0, 1.1, 0.0, false, 0.0)]
        public void SpeedToTarget_CoversTheGapInOneFrame_OrAsksForAJump(double now, double target, double dt, bool ok, double speed)
        {
            Assert.That(PathSwitch.TrySpeedTo(now, target, dt, out double s), Is.EqualTo(ok));
            Assert.That(s, Is.EqualTo(speed).Within(1e-9));
        }
    }
}

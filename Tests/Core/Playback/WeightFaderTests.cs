using System;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class WeightFaderTests
    {
        const double Dt = 1.0 / 600;            // fine steps, so finite differences see any kink
        const double SlopeJumpTolerance = 1e-9; // analytic velocities: a C1 curve's velocity changes by O(dt) only

        static WeightFader MoodSwitch(double seconds)
        {
            var fader = new WeightFader(2);
            fader.SetTarget(0, 1);
            fader.Begin(0); // start at rest on set A
            fader.SetTarget(0, 0);
            fader.SetTarget(1, 1);
            fader.Begin(seconds);
            return fader;
        }

        [TestCase(0.25)]
        [TestCase(0.5)]
        [TestCase(1.7)]
        public void Fade_ReachesTargetsExactly_AtFadeSeconds(double seconds)
        {
            WeightFader fader = MoodSwitch(seconds);
            int steps = (int)Math.Round(seconds / Dt);
            for (int i = 0; i < steps - 1; i++) fader.Step(Dt);
            Assert.That(fader.IsFading, Is.True, "one step before the end the fade is still under way");
            Assert.That(fader[1], Is.LessThan(1.0));
            fader.Step(Dt);
            Assert.That(fader.IsFading, Is.False);
            Assert.AreEqual(0.0, fader[0], 0.0);
            Assert.AreEqual(1.0, fader[1], 0.0);
            Assert.AreEqual(0.0, fader.Velocity(1), 0.0);
        }

        [Test]
        public void Fade_FromRest_IsMonotone_AndKeepsTheSumAtOne()
        {
            WeightFader fader = MoodSwitch(0.8);
            double previous = fader[1];
            while (fader.IsFading)
            {
                fader.Step(Dt);
                Assert.That(fader[1], Is.GreaterThanOrEqualTo(previous));
                Assert.AreEqual(1.0, fader[0] + fader[1], 1e-12);
                previous = fader[1];
            }
        }

        [Test]
        public void Fade_IsC1_VelocityStartsAndEndsAtZero_AndNeverJumps()
        {
            const double seconds = 0.8;
            WeightFader fader = MoodSwitch(seconds);
            double maxAcceleration = 6.0 / (seconds * seconds); // smoothstep's |w''| <= 6 / T^2 for a unit step
            double v = fader.Velocity(1), w = fader[1];
            Assert.AreEqual(0.0, v, 0.0, "from rest the fade starts with zero velocity");
            for (int i = 0; i < 1000; i++)
            {
                fader.Step(Dt);
                double nv = fader.Velocity(1), nw = fader[1];
                Assert.That(Math.Abs(nv - v), Is.LessThanOrEqualTo(maxAcceleration * Dt + SlopeJumpTolerance), $"step {i}");
                // The reported velocity is the curve's derivative: it matches the finite difference to O(dt).
                Assert.AreEqual(0.5 * (v + nv), (nw - w) / Dt, maxAcceleration * Dt);
                v = nv;
                w = nw;
            }
            Assert.AreEqual(0.0, v, 0.0);
        }

        [Test]
        public void Fade_RestartedMidFade_KeepsValueAndVelocity_AndStillArrivesOnTime()
        {
            WeightFader fader = MoodSwitch(1.0);
            for (int i = 0; i < 180; i++) fader.Step(Dt); // 0.3 s in
            double w = fader[1], v = fader.Velocity(1);
            fader.SetTarget(0, 0.2);
            fader.SetTarget(1, 0.8);
            fader.Begin(0.5);
            Assert.AreEqual(w, fader[1], 0.0, "a new fade starts where the weight is");
            fader.Step(Dt);
            Assert.AreEqual(v, fader.Velocity(1), 6.0 / 0.25 * Dt * 2, "and carries on at its speed (C1)");
            double previous = fader[1];
            int steps = 1;
            while (fader.IsFading)
            {
                fader.Step(Dt);
                steps++;
                Assert.That(fader[1], Is.GreaterThanOrEqualTo(previous - 1e-15), "monotone toward the new target");
                Assert.That(fader[1], Is.LessThanOrEqualTo(0.8 + 1e-15), "no overshoot");
                previous = fader[1];
            }
            Assert.AreEqual(300, steps, 1);
            Assert.AreEqual(0.8, fader[1], 0.0);
        }

        [Test]
        public void Fade_Reversed_DoesNotOvershoot()
        {
            WeightFader fader = MoodSwitch(1.0);
            for (int i = 0; i < 300; i++) fader.Step(Dt);
            double w = fader[1];
            fader.SetTarget(0, 1);
            fader.SetTarget(1, 0);
            fader.Begin(0.4);
            double previous = w;
            while (fader.IsFading)
            {
                fader.Step(Dt);
                Assert.That(fader[1], Is.LessThanOrEqualTo(previous + 1e-15));
                previous = fader[1];
            }
            Assert.AreEqual(0.0, fader[1], 0.0);
        }

        [Test]
        public void Fade_OfZeroSeconds_Snaps()
        {
            WeightFader fader = MoodSwitch(0);
            Assert.That(fader.IsFading, Is.False);
            Assert.AreEqual(1.0, fader[1], 0.0);
            Assert.AreEqual(0.0, fader[0], 0.0);
        }

        [Test]
        public void Resize_AddsWeightsAtRest_AndRemoveAtShifts()
        {
            var fader = new WeightFader(1);
            fader.SetTarget(0, 0.5);
            fader.Begin(0);
            fader.Resize(3);
            Assert.AreEqual(0.5, fader[0], 0.0);
            Assert.AreEqual(0.0, fader[2], 0.0);
            fader.SetTarget(2, 1);
            fader.Begin(0);
            fader.RemoveAt(1);
            Assert.AreEqual(2, fader.Count);
            Assert.AreEqual(1.0, fader[1], 0.0);
        }

        // A target set mid-fade without Begin bends the running fade there (the same start, start slope and clock) and a
        // weight added mid-fade fades from rest: the fader keeps each fade's change and slope with it, and must keep them
        // in step. Reference: FadeCurve.Evaluate on the fade as it stands, bit for bit.
        [Test]
        public void TargetSetMidFade_OrWeightAdded_FollowTheCurveExactly()
        {
            var fader = new WeightFader(1);
            fader.SetTarget(0, 1);
            fader.Begin(1);
            fader.Step(0.25);
            fader.SetTarget(0, 0.5);
            fader.Resize(2);
            fader.SetTarget(1, 0.8);
            fader.Step(0.25);
            FadeCurve.Evaluate(0, 0, 0.5, 1, 0.5, out double value, out double velocity);
            Assert.AreEqual(0.25, value, 1e-15, "0.5 * smoothstep(0.5)");
            Assert.AreEqual(value, fader[0], 0.0);
            Assert.AreEqual(velocity, fader.Velocity(0), 0.0);
            FadeCurve.Evaluate(0, 0, 0.8, 1, 0.5, out value, out velocity);
            Assert.AreEqual(value, fader[1], 0.0);
            Assert.AreEqual(velocity, fader.Velocity(1), 0.0);
        }

        [TestCase(0.0, 0.0, 1.0, 0.5)]
        [TestCase(0.0, 0.0, 1.0, 0.0)]
        [TestCase(0.2, 0.0, -1.0, 1.0)]
        public void Curve_AtEnds_IsStartThenTarget(double start, double velocity, double target, double elapsed)
        {
            FadeCurve.Evaluate(start, velocity, target, 1.0, elapsed, out double value, out _);
            double expected = elapsed <= 0 ? start : elapsed >= 1 ? target : start + (target - start) * (3 * elapsed * elapsed - 2 * elapsed * elapsed * elapsed);
            Assert.AreEqual(expected, value, 1e-15);
        }
    }
}

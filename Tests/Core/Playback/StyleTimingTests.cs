using System;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class StyleTimingTests
    {
        // The pose's playback speed, 1 / the blended cadence, for weights and cycle ratios.
        static double PoseSpeed(double[] weights, double[] temporal, double intensity)
        {
            var log = new double[temporal.Length];
            for (int i = 0; i < log.Length; i++) log[i] = StyleTiming.LogRatio(temporal[i]);
            return 1 / StyleTiming.Blend(weights, log, log, intensity).PeriodRatio;
        }

        static double PoseSpeed(ArrayBuffer<float> weights, double[] temporal, double intensity)
        {
            var log = new double[temporal.Length];
            for (int i = 0; i < log.Length; i++) log[i] = StyleTiming.LogRatio(temporal[i]);
            return 1 / StyleTiming.Blend(weights, log, log, temporal.Length, intensity).PeriodRatio;
        }

        [Test]
        public void Rates_CombineCadenceAndSpeedGeometrically_AndRootMotionIsTheirProduct()
        {
            // Elderly (cycle ratio 0.9504, speed ratio 0.6641, the shipped sample) half and half with a set at 1.2 / 1.1.
            double[] logC = { Math.Log(0.9504), Math.Log(1.2) }, logS = { Math.Log(0.6641), Math.Log(1.1) };
            StyleRates r = StyleTiming.Blend(new[] { 0.5, 0.5 }, logC, logS, 1);
            Assert.AreEqual(Math.Sqrt(0.9504 * 1.2), r.PeriodRatio, 1e-12);
            Assert.AreEqual(Math.Sqrt(0.6641 * 1.1), r.SpeedRatio, 1e-12);
            Assert.AreEqual(r.SpeedRatio * r.PeriodRatio, r.RootMotionScale, 1e-12);
            StyleRates neutral = StyleTiming.Blend(new[] { 1.0, 1.0 }, logC, logS, 0);
            Assert.AreEqual(1.0, neutral.PeriodRatio, 0.0);
            Assert.AreEqual(1.0, neutral.SpeedRatio, 0.0);
        }
        const double Tolerance = 1e-12;

        [TestCase(1.25)]
        [TestCase(0.8)]
        public void Speed_OneSetAtFullWeight_IsInverseTemporal(double temporal)
        {
            Assert.AreEqual(1 / temporal, PoseSpeed(new[] { 1.0 }, new[] { temporal }, 1), Tolerance);
        }

        [Test]
        public void Speed_Neutral_IsOne()
        {
            Assert.AreEqual(1.0, PoseSpeed(new[] { 0.0, 0.0 }, new[] { 1.5, 0.7 }, 1), 0.0);
            Assert.AreEqual(1.0, PoseSpeed(new[] { 1.0, 0.0 }, new[] { 1.5, 0.7 }, 0), 0.0);
        }

        [Test]
        public void Speed_HalfAndHalf_IsTheGeometricMean()
        {
            double expected = 1 / Math.Sqrt(1.5 * 0.7);
            Assert.AreEqual(expected, PoseSpeed(new[] { 0.5, 0.5 }, new[] { 1.5, 0.7 }, 1), Tolerance);
        }

        [Test]
        public void Speed_IntensityAboveOne_Exaggerates()
        {
            Assert.AreEqual(1 / (1.2 * 1.2), PoseSpeed(new[] { 1.0 }, new[] { 1.2 }, 2), Tolerance);
        }

        // Each ratio is validated to 1/20..20 but ratio^weight is not: 0.25 at intensity 5 is 1/1024, at 10 about 1e-6, and
        // a player's clock then barely moves (or, for 20^10, runs 1e13 times fast). The blend is clamped to the same range.
        [TestCase(5.0, 0.05)]
        [TestCase(10.0, 0.05)]
        [TestCase(-10.0, 20.0)]
        public void Rates_ExaggeratedBeyondTheRatioRange_AreClamped(double intensity, double expected)
        {
            double[] log = { StyleTiming.LogRatio(0.25) };
            StyleRates r = StyleTiming.Blend(new[] { 1.0 }, log, log, intensity);
            Assert.AreEqual(expected, r.SpeedRatio, 1e-12);
            Assert.AreEqual(expected, r.PeriodRatio, 1e-12);
            Assert.IsFalse(StyleTiming.IsInRange(new[] { 1.0 }, log, log, intensity, out double cadence, out _));
            Assert.AreEqual(Math.Pow(0.25, intensity), cadence, 1e-9 * cadence, "the unclamped value, for the refusal's message");
            Assert.IsTrue(StyleTiming.IsInRange(new[] { 1.0 }, log, log, 2, out _, out _), "0.25^2 = 1/16 is inside");
            Assert.IsTrue(StyleTiming.IsInRange(new[] { 1.0 }, new[] { StyleTiming.LogRatio(0.05) }, log, 1, out _, out _), "a set at the bound itself");
        }

        [Test]
        public void Rates_NonFiniteWeightOrIntensity_AreTheNeutrals()
        {
            double[] log = { StyleTiming.LogRatio(0.25) };
            StyleRates nanWeight = StyleTiming.Blend(new ArrayBuffer<float>(new[] { float.NaN }), log, log, 1, 1);
            StyleRates infIntensity = StyleTiming.Blend(new[] { 1.0 }, log, log, double.PositiveInfinity);
            Assert.AreEqual(1.0, nanWeight.SpeedRatio, 0.0);
            Assert.AreEqual(1.0, nanWeight.PeriodRatio, 0.0);
            Assert.AreEqual(0.05, infIntensity.SpeedRatio, 1e-12, "infinite intensity: the bound, not 0");
        }

        // The player's clock over an hour of 60 fps frames at intensity 10 on a 1/4-speed set: finite and advancing
        // between 1/20 and 20 target frames per output frame (before: 1e-6 of one, a clip that never moves).
        [Test]
        public void PlayerClock_AtExtremeIntensity_StaysFiniteAndWithinTheRange()
        {
            var loopPhase = new double[121];
            for (int i = 0; i < loopPhase.Length; i++) loopPhase[i] = i / 60.0;
            StyleApplication model = StyleApplication.ForGait(new[] { 4.0 }, new double?[] { 0.25 }, GaitLoop.Open(loopPhase), 60);
            var fader = new WeightFader(1);
            fader.SetTarget(0, 1);
            fader.Begin(0);
            var weights = new ArrayBuffer<float>(new float[1]);
            var clock = new StyleClock();
            for (int k = 0; k < 60 * 3600; k++)
                StylePlayback.Step(model, fader, ref clock, 1.0 / 60, 10, weights, out StyleRates _, out StyleFrame _);
            double frames = 60 * 3600;
            Assert.IsTrue(double.IsFinite(clock.PoseFrame) && double.IsFinite(clock.PathFrame));
            Assert.AreEqual(frames / 20, clock.PoseFrame, 1e-6 * frames, "cadence 4^10 clamped to 20: 1/20 of a frame per frame");
            Assert.AreEqual(frames * 0.05, clock.PathFrame, 1e-6 * frames, "speed 0.25^10 clamped to 1/20");
        }

        [Test]
        public void Speed_BadRatios_CountAsOne()
        {
            Assert.AreEqual(1.0, PoseSpeed(new[] { 1.0, 1.0 }, new[] { 0.0, double.NaN }, 1), 0.0);
        }

        // A mood switch from a slow set (T = 1.4) to a fast one (T = 0.75) over 0.6 s while the clip plays: the speed
        // changes smoothly, the clip's time advances without a jump, and at the end the speed is exactly the new set's.
        [Test]
        public void SpeedCrossFade_IsContinuous_AndTheClipTimeNeverJumps()
        {
            const double dt = 1.0 / 120, seconds = 0.6, slow = 1.4, fast = 0.75;
            double[] temporal = { slow, fast };
            var fader = new WeightFader(2);
            fader.SetTarget(0, 1);
            fader.Begin(0);
            var weights = new float[2];
            fader.CopyTo(new ArrayBuffer<float>(weights));
            double speed = PoseSpeed(new ArrayBuffer<float>(weights), temporal, 1);
            Assert.AreEqual(1 / slow, speed, 1e-6);

            fader.SetTarget(0, 0);
            fader.SetTarget(1, 1);
            fader.Begin(seconds);
            // |d speed / dt| = speed * |d/dt sum w ln T| <= max speed * 1.5 / T_fade * |ln slow - ln fast| (smoothstep's peak slope 1.5 / T).
            double maxRate = (1 / fast) * 1.5 / seconds * Math.Abs(Math.Log(slow) - Math.Log(fast));
            double clipTime = 0;
            for (int i = 0; i < 120; i++)
            {
                fader.Step(dt);
                fader.CopyTo(new ArrayBuffer<float>(weights));
                double next = PoseSpeed(new ArrayBuffer<float>(weights), temporal, 1);
                Assert.That(Math.Abs(next - speed), Is.LessThanOrEqualTo(maxRate * dt * 1.001), $"step {i}");
                double advance = next * dt;
                Assert.That(advance, Is.InRange(dt / slow * 0.999, dt / fast * 1.001), "the clip advances by speed x dt, never jumps");
                clipTime += advance;
                speed = next;
            }
            Assert.AreEqual(1 / fast, speed, 1e-6, "the speed arrives exactly at the new set's (float weights)");
            Assert.That(clipTime, Is.GreaterThan(1.0 / slow).And.LessThan(1.0 / fast));
        }
    }
}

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
            return 1 / StyleTiming.Blend(weights, log, log, intensity).CadenceScale;
        }

        static double PoseSpeed(ArrayBuffer<float> weights, double[] temporal, double intensity)
        {
            var log = new double[temporal.Length];
            for (int i = 0; i < log.Length; i++) log[i] = StyleTiming.LogRatio(temporal[i]);
            return 1 / StyleTiming.Blend(weights, log, log, temporal.Length, intensity).CadenceScale;
        }

        [Test]
        public void Rates_CombineCadenceAndSpeedGeometrically_AndRootMotionIsTheirProduct()
        {
            // Elderly (cycle ratio 0.9504, speed ratio 0.6641, the shipped sample) half and half with a set at 1.2 / 1.1.
            double[] logC = { Math.Log(0.9504), Math.Log(1.2) }, logS = { Math.Log(0.6641), Math.Log(1.1) };
            StyleRates r = StyleTiming.Blend(new[] { 0.5, 0.5 }, logC, logS, 1);
            Assert.AreEqual(Math.Sqrt(0.9504 * 1.2), r.CadenceScale, 1e-12);
            Assert.AreEqual(Math.Sqrt(0.6641 * 1.1), r.SpeedRatio, 1e-12);
            Assert.AreEqual(r.SpeedRatio * r.CadenceScale, r.RootMotionScale, 1e-12);
            StyleRates neutral = StyleTiming.Blend(new[] { 1.0, 1.0 }, logC, logS, 0);
            Assert.AreEqual(1.0, neutral.CadenceScale, 0.0);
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

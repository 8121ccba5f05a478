using System;
using MotionStyle.Core.Signal;
using MotionStyle.Core.Tests.Alignment;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Signal
{
    /// <summary>
    /// Core's one linear interpolation and its inverse: a uniform stretch of a signal (UTW) and the capture of values
    /// recorded at irregular instants onto a uniform grid (the offline player's, <c>StyleTranslator</c>) are both built on it.
    /// </summary>
    public class LinearInterpolationTests
    {
        // Linear interpolation of a ramp is exact up to the rounding of the sample position.
        const double RampTolerance = 1e-12;

        [TestCase(1.7)]
        [TestCase(0.37)]
        [TestCase(1.0)]
        public void StretchingARampGivesAnExactRamp(double factor)
        {
            const int m = 50;
            var ramp = new double[m];
            for (int i = 0; i < m; i++) ramp[i] = 3 + 0.5 * i;
            double[] stretched = SyntheticMotion.Stretched(ramp, factor);
            int n = (int)Math.Round((m - 1) * factor, MidpointRounding.AwayFromZero) + 1;
            Assert.AreEqual(n, stretched.Length);
            for (int k = 0; k < n; k++)
                Assert.AreEqual(3 + 0.5 * k * (m - 1.0) / (n - 1), stretched[k], RampTolerance, $"frame {k}");
            Assert.AreEqual(ramp[0], stretched[0], 0);
            Assert.AreEqual(ramp[m - 1], stretched[n - 1], 0);
        }

        [Test]
        public void LinearInterpolationHoldsTheEnds()
        {
            var s = new double[] { 1, 3, 7 };
            Assert.AreEqual(1, LinearInterpolation.At(s, -2), 0);
            Assert.AreEqual(7, LinearInterpolation.At(s, 9), 0);
            Assert.AreEqual(5, LinearInterpolation.At(s, 1.5), RampTolerance);
            Assert.AreEqual(1, LinearInterpolation.At(s, double.NaN), 0, "NaN positions take the first sample, never NaN");
            Assert.Throws<ArgumentException>(() => LinearInterpolation.At(Array.Empty<double>(), 0));
        }

        [Test]
        public void ValuesAtIrregularInstants_AreCapturedOnAUniformGrid()
        {
            // A player stepped at jittered instants (s) recorded v = 10 t + 2; captured at 10 Hz the line is exact, and the
            // grid beyond the last instant holds the last value.
            double[] times = { 0, 0.07, 0.19, 0.26, 0.41, 0.5 };
            double[] values = Array.ConvertAll(times, t => 10 * t + 2);
            var positions = new double[7];
            for (int k = 0; k < positions.Length; k++) positions[k] = LinearInterpolation.FrameOf(times, k / 10.0);
            var captured = new double[positions.Length];
            LinearInterpolation.AtFrames(values, positions, captured);
            for (int k = 0; k < 6; k++) Assert.AreEqual(10 * (k / 10.0) + 2, captured[k], RampTolerance, $"frame {k}");
            Assert.AreEqual(values[5], captured[6], 0, "after the last instant: held");
            // Frame 2 (0.2 s) lies 1/7 of the way from the instant at 0.19 s to the one at 0.26 s.
            Assert.AreEqual(2 + 1 / 7.0, positions[2], RampTolerance);
        }

        [Test]
        public void FrameOf_AHeldStretch_MapsToItsLastFrame_WhereverItLies()
        {
            // The one convention: "the last frame at which the signal is at or below the value".
            Assert.AreEqual(3.0, LinearInterpolation.FrameOf(new[] { 0.0, 1, 1, 1, 2 }, 1), 0, "inside");
            Assert.AreEqual(2.0, LinearInterpolation.FrameOf(new[] { 1.0, 1, 1, 2 }, 1), 0, "at the start");
            Assert.AreEqual(3.0, LinearInterpolation.FrameOf(new[] { 0.0, 2, 2, 2 }, 2), 0, "at the end");
            Assert.AreEqual(3.5, LinearInterpolation.FrameOf(new[] { 0.0, 1, 1, 1, 2 }, 1.5), RampTolerance, "the ramp after it");
            Assert.AreEqual(0.0, LinearInterpolation.FrameOf(new[] { 0.0, 1, 2 }, -1), 0, "below: frame 0");
            Assert.AreEqual(0.0, LinearInterpolation.FrameOf(new[] { 0.0, 1, 2 }, double.NaN), 0, "NaN: frame 0");
            // A round trip At(FrameOf(v)) = v for every value the signal reaches, held stretches included.
            double[] p = { 0, 1, 1, 1, 2 };
            for (double v = 0; v <= 2; v += 0.25) Assert.AreEqual(v, LinearInterpolation.At(p, LinearInterpolation.FrameOf(p, v)), RampTolerance, $"value {v}");
        }
    }
}

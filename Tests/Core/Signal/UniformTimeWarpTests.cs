using System;
using MotionStyle.Authoring.Signal;
using MotionStyle.Core.Signal;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Signal
{
    public class UniformTimeWarpTests
    {
        // Linear interpolation of a ramp is exact up to the rounding of the sample position.
        const double RampTolerance = 1e-12;

        [TestCase(101, 1.5, 151)]
        [TestCase(10, 0.5, 6)]   // (10 - 1) * 0.5 = 4.5 rounds away from zero to 5
        [TestCase(600, 1.0, 600)]
        [TestCase(1, 3.0, 1)]
        [TestCase(0, 2.0, 0)]
        public void StretchedLengthIsRoundedScaledIntervalsPlusOne(int m, double factor, int expected)
        {
            Assert.AreEqual(expected, UniformTimeWarp.StretchedLength(m, factor));
        }

        [TestCase(1.7)]
        [TestCase(0.37)]
        [TestCase(1.0)]
        public void StretchingARampGivesAnExactRamp(double factor)
        {
            const int m = 50;
            var ramp = new double[m];
            for (int i = 0; i < m; i++) ramp[i] = 3 + 0.5 * i;
            double[] stretched = UniformTimeWarp.Stretch(ramp, factor);
            int n = UniformTimeWarp.StretchedLength(m, factor);
            Assert.AreEqual(n, stretched.Length);
            for (int k = 0; k < n; k++)
                Assert.AreEqual(3 + 0.5 * k * (m - 1.0) / (n - 1), stretched[k], RampTolerance, $"frame {k}");
            Assert.AreEqual(ramp[0], stretched[0], 0);
            Assert.AreEqual(ramp[m - 1], stretched[n - 1], 0);
        }

        [Test]
        public void SpanVersionWritesTheCallersBufferLikeTheArrayVersion()
        {
            var signal = new double[] { 0, 4, -2, 7, 1, 3 };
            var buffer = new double[13];
            UniformTimeWarp.Resample(signal, buffer);
            Assert.That(buffer, Is.EqualTo(UniformTimeWarp.Resample(signal, 13)));
            Assert.AreEqual(signal[5], buffer[12], 0);
            // Frame 6 of 13 lies at 2.5 of 5: half way between -2 and 7.
            Assert.AreEqual(2.5, buffer[6], RampTolerance);
        }

        [Test]
        public void DegenerateLengths()
        {
            Assert.That(UniformTimeWarp.Resample(new double[] { 5 }, 4), Is.EqualTo(new double[] { 5, 5, 5, 5 }));
            Assert.That(UniformTimeWarp.Resample(new double[] { 5, 9 }, 1), Is.EqualTo(new double[] { 5 }));
            Assert.That(UniformTimeWarp.Resample(new double[] { 5, 9 }, 0), Is.Empty);
            Assert.Throws<ArgumentException>(() => UniformTimeWarp.Resample(new double[0], 3));
        }

        [TestCase(0.0)]
        [TestCase(-1.0)]
        [TestCase(double.NaN)]
        [TestCase(double.PositiveInfinity)]
        public void BadFactorsThrow(double factor)
        {
            var e = Assert.Throws<ArgumentOutOfRangeException>(() => UniformTimeWarp.Stretch(new double[] { 1, 2 }, factor));
            Assert.AreEqual("factor", e!.ParamName);
        }

        [Test]
        public void LinearInterpolationHoldsTheEnds()
        {
            var s = new double[] { 1, 3, 7 };
            Assert.AreEqual(1, LinearInterpolation.At(s, -2), 0);
            Assert.AreEqual(7, LinearInterpolation.At(s, 9), 0);
            Assert.AreEqual(5, LinearInterpolation.At(s, 1.5), RampTolerance);
        }
    }
}

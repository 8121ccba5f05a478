using System;
using MotionStyle.Authoring.Sampling;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Sampling
{
    public class SamplingGridTests
    {
        [TestCase(1.0, 60.0, 61)]
        [TestCase(0.0, 60.0, 1)]
        [TestCase(1.0 / 30, 60.0, 3)]
        [TestCase(2.5, 30.0, 76)]
        public void FrameCount_CoversTheLength(double length, double rate, int expected)
        {
            Assert.AreEqual(expected, SamplingGrid.FrameCount(length, rate));
        }

        [Test]
        public void Times_EndAtTheLength()
        {
            double[] t = SamplingGrid.Times(1.005, 60);
            Assert.AreEqual(61, t.Length);
            Assert.AreEqual(0.0, t[0], 0.0);
            Assert.AreEqual(1.0 / 60, t[1], 1e-15);
            Assert.That(t[t.Length - 1], Is.LessThanOrEqualTo(1.005));
        }

        [TestCase(-1.0, 60.0)]
        [TestCase(double.NaN, 60.0)]
        [TestCase(1.0, 0.0)]
        [TestCase(100000.0, 60.0)]
        public void AbsurdInput_Throws(double length, double rate)
        {
            Assert.Throws<ArgumentOutOfRangeException>(() => SamplingGrid.FrameCount(length, rate));
        }
    }
}

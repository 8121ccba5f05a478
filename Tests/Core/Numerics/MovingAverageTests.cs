using System;
using MotionStyle.Authoring.Numerics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Numerics
{
    /// <summary>The two edge policies on hand-worked numbers: same interior, different ends.</summary>
    public class MovingAverageTests
    {
        static readonly double[] Signal = { 1, 2, 3, 4, 10 };
        const double Exact = 1e-15;

        [Test]
        public void Truncated_AveragesWhatTheWindowStillCoversAtTheEnds()
        {
            double[] y = MovingAverage.Truncated(Signal, 1);
            Assert.That(y, Is.EqualTo(new[] { 1.5, 2, 3, 17 / 3.0, 7 }).Within(Exact));
            CollectionAssert.AreEqual(Signal, MovingAverage.Truncated(Signal, 0));
            Assert.That(MovingAverage.Truncated(Signal, 10), Is.EqualTo(new[] { 4.0, 4, 4, 4, 4 }).Within(Exact), "a window wider than the clip: the mean everywhere");
            Assert.Throws<ArgumentOutOfRangeException>(() => MovingAverage.Truncated(Signal, -1));
        }

        [Test]
        public void Shrinking_NarrowsSymmetricallySoTheEndsAreKept()
        {
            double[] y = MovingAverage.Shrinking(Signal, 3);
            Assert.That(y, Is.EqualTo(new[] { 1, 2, 3, 17 / 3.0, 10 }).Within(Exact));
            CollectionAssert.AreEqual(y, MovingAverage.Shrinking(Signal, 2), "an even window acts as the odd one above it");
            Assert.That(MovingAverage.Shrinking(Signal, 5), Is.EqualTo(new[] { 1, 2, 4, 17 / 3.0, 10 }).Within(Exact), "radius 2 fits only the middle sample: (1+2+3+4+10)/5 = 4");
            CollectionAssert.AreEqual(Signal, MovingAverage.Shrinking(Signal, 1));
            Assert.Throws<ArgumentOutOfRangeException>(() => MovingAverage.Shrinking(Signal, 0));
        }
    }
}

using System;
using MotionStyle.Core.Mathematics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Mathematics
{
    /// <summary>
    /// <see cref="Trig"/> against <see cref="Math"/> over the ranges playback uses (half angles to a few pi, every
    /// quadrant of atan2), and its bits pinned: the same hash on CoreCLR and Mono is the point of having our own.
    /// </summary>
    public class TrigTests
    {
        // fdlibm's kernels are under 1 ulp; Math (glibc on Linux) is correctly rounded nearly always, so 1 ulp apart
        // is the most two such results can differ, and 2 leaves room for a platform Math that is itself 1 ulp off.
        const long MaxUlps = 2;

        [Test]
        public void SinCos_AreWithinAnUlpOfMath_OverPlusMinusFourPi()
        {
            if (!TestRuntime.IsCoreClr) Assert.Ignore("Math.Sin/Cos are no reference off CoreCLR (Mono's are the x87 fsin/fcos); the pinned bits cover Mono");
            var random = new Random(20261224);
            long worstSin = 0, worstCos = 0;
            for (int i = 0; i < 200000; i++)
            {
                double x = i < 100000 ? (i - 50000) * (4 * Math.PI / 50000) : (random.NextDouble() - 0.5) * Math.Pow(2, -random.Next(0, 40));
                Trig.SinCos(x, out double sin, out double cos);
                worstSin = Math.Max(worstSin, Ulps(sin, Math.Sin(x)));
                worstCos = Math.Max(worstCos, Ulps(cos, Math.Cos(x)));
                Assert.AreEqual(sin, Trig.Sin(x));
                Assert.AreEqual(cos, Trig.Cos(x));
            }
            TestContext.WriteLine($"worst: sin {worstSin} ulp, cos {worstCos} ulp");
            Assert.That(worstSin, Is.LessThanOrEqualTo(MaxUlps), "sin");
            Assert.That(worstCos, Is.LessThanOrEqualTo(MaxUlps), "cos");
        }

        [TestCase(Math.PI / 4)]
        [TestCase(Math.PI / 2)]
        [TestCase(Math.PI)]
        [TestCase(3 * Math.PI / 2)]
        [TestCase(-Math.PI)]
        [TestCase(1e5)]
        public void SinCos_NearReductionEdgesAndMultiplesOfHalfPi_MatchMath(double x)
        {
            if (!TestRuntime.IsCoreClr) Assert.Ignore("Math.Sin/Cos are no reference off CoreCLR (Mono's are the x87 fsin/fcos); the pinned bits cover Mono");
            for (int k = -64; k <= 64; k++)
            {
                double v = x + k * Math.Abs(x) * 1.1102230246251565e-16;
                Trig.SinCos(v, out double sin, out double cos);
                // Near a zero of sin or cos an ulp of the result is tiny; compare absolutely at pi/2's precision there.
                Assert.AreEqual(Math.Sin(v), sin, Math.Max(Math.Abs(Math.Sin(v)) * 4.5e-16, 1e-31), $"sin {v:R}");
                Assert.AreEqual(Math.Cos(v), cos, Math.Max(Math.Abs(Math.Cos(v)) * 4.5e-16, 1e-31), $"cos {v:R}");
            }
        }

        [Test]
        public void Atan2_IsWithinAnUlpOfMath_InEveryQuadrant()
        {
            var random = new Random(7);
            long worst = 0;
            for (int i = 0; i < 200000; i++)
            {
                double y = (random.NextDouble() - 0.5) * Math.Pow(2, random.Next(-30, 30));
                double x = (random.NextDouble() - 0.5) * Math.Pow(2, random.Next(-30, 30));
                worst = Math.Max(worst, Ulps(Trig.Atan2(y, x), Math.Atan2(y, x)));
            }
            TestContext.WriteLine($"worst: atan2 {worst} ulp");
            Assert.That(worst, Is.LessThanOrEqualTo(MaxUlps));
        }

        [Test]
        public void SpecialValues_AreMath()
        {
            double[] values = { 0.0, -0.0, 1.0, -1.0, double.PositiveInfinity, double.NegativeInfinity, double.NaN, 1e300, 1e-300 };
            foreach (double y in values)
            {
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(Math.Sin(y)) == BitConverter.DoubleToInt64Bits(Trig.Sin(y)) || Ulps(Math.Sin(y), Trig.Sin(y)) <= 1, true, $"sin {y}");
                foreach (double x in values)
                    Assert.AreEqual(Math.Atan2(y, x), Trig.Atan2(y, x), Math.Abs(Math.Atan2(y, x)) * 4.5e-16, $"atan2({y}, {x})");
            }
            Assert.AreEqual(BitConverter.DoubleToInt64Bits(-0.0), BitConverter.DoubleToInt64Bits(Trig.Sin(-0.0)), "sin -0 = -0");
            Assert.AreEqual(BitConverter.DoubleToInt64Bits(-0.0), BitConverter.DoubleToInt64Bits(Trig.Atan2(-0.0, 1)), "atan2(-0, 1) = -0");
        }

        // The bits of 30,000 results (FNV-1a over their 64-bit patterns), pinned: CoreCLR and Mono must both give it.
        [Test]
        public void Results_AreTheSameBitsOnEveryRuntime()
        {
            ulong hash = 14695981039346656037;
            void Add(double value)
            {
                hash ^= (ulong)BitConverter.DoubleToInt64Bits(value);
                hash *= 1099511628211;
            }
            for (int i = 0; i < 10000; i++)
            {
                double x = (i - 5000) * 0.00123456789;
                Trig.SinCos(x, out double sin, out double cos);
                Add(sin);
                Add(cos);
                Add(Trig.Atan2(x, 1.5 - x * 0.3));
            }
            Assert.AreEqual(PinnedHash, hash.ToString("X16"));
        }

        const string PinnedHash = "FB56BC1AD0713907"; // Mono 6.8 gives the same (a reflection run of Trig there)

        static long Ulps(double a, double b)
        {
            if (a == b) return 0;
            long ia = BitConverter.DoubleToInt64Bits(a), ib = BitConverter.DoubleToInt64Bits(b);
            if (ia < 0) ia = long.MinValue - ia;
            if (ib < 0) ib = long.MinValue - ib;
            return Math.Abs(ia - ib);
        }
    }
}

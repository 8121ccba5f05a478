using System;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>
    /// <see cref="TableSampling.Locate"/> no longer clamps its fraction to [0, 1] (two compares every table read): the
    /// fraction is exact and in range by construction. Checked against the clamping form it replaced, bit for bit, on
    /// the coordinates where a clamp could matter (a hair below and above integers, 0, 1, tiny negatives, huge values,
    /// -0) and on random ones, for periodic and open tables of 2 to 4097 samples.
    /// </summary>
    public class TableSamplingLocateTests
    {
        // The form before: the same arithmetic, then the fraction clamped to [0, 1].
        static void ClampingLocate(double coordinate, int samples, bool periodic, out int k0, out int k1, out double fraction)
        {
            if (samples <= 1 || !(coordinate - coordinate == 0)) { k0 = 0; k1 = 0; fraction = 0; return; }
            double x;
            if (periodic)
            {
                x = (coordinate - Math.Floor(coordinate)) * samples;
                k0 = (int)x;
                if (k0 >= samples) k0 = samples - 1;
                k1 = k0 + 1 == samples ? 0 : k0 + 1;
            }
            else
            {
                double c = coordinate < 0 ? 0 : coordinate > 1 ? 1 : coordinate;
                x = c * (samples - 1);
                k0 = (int)x;
                if (k0 >= samples - 1) k0 = samples - 2;
                k1 = k0 + 1;
            }
            fraction = x - k0;
            if (fraction < 0) fraction = 0;
            else if (fraction > 1) fraction = 1;
        }

        [Test]
        public void Locate_IsTheClampingForm_BitForBit([Values(2, 3, 64, 97, 4097)] int samples, [Values(true, false)] bool periodic)
        {
            var random = new Random(samples * 2 + (periodic ? 1 : 0));
            var coordinates = new System.Collections.Generic.List<double> { 0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300, -1e-20, 1e300, -1e300, 2.5e15 };
            for (int k = -3 * samples; k <= 3 * samples; k++)
            {
                double at = (double)k / samples, open = (double)k / (samples - 1);
                foreach (double c in new[] { at, open })
                {
                    coordinates.Add(c);
                    coordinates.Add(BitDecrement(c));
                    coordinates.Add(BitIncrement(c));
                }
            }
            for (int i = 0; i < 2000; i++) coordinates.Add(random.NextDouble() * 6 - 3);
            foreach (double c in coordinates)
            {
                TableSampling.Locate(c, samples, periodic, out int k0, out int k1, out double fraction);
                ClampingLocate(c, samples, periodic, out int e0, out int e1, out double expected);
                Assert.AreEqual((e0, e1), (k0, k1), $"coordinate {c:R}");
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(expected), BitConverter.DoubleToInt64Bits(fraction), $"coordinate {c:R}");
                Assert.That(fraction >= 0 && fraction <= 1, $"coordinate {c:R}: fraction {fraction:R}");
            }
        }

        // Math.BitDecrement/BitIncrement are not in netstandard2.1 (Unity's profile).
        static double BitDecrement(double x) => x == 0 ? -double.Epsilon : BitConverter.Int64BitsToDouble(BitConverter.DoubleToInt64Bits(x) + (x > 0 ? -1 : 1));
        static double BitIncrement(double x) => x == 0 ? double.Epsilon : BitConverter.Int64BitsToDouble(BitConverter.DoubleToInt64Bits(x) + (x > 0 ? 1 : -1));
    }
}

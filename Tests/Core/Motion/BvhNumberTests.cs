using System;
using System.Globalization;
using System.Linq;
using System.Text;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using MotionStyle.Core.Tests.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Motion
{
    /// <summary>
    /// The reader parses numbers with NumberText, not the runtime's double.Parse: every value must be the correctly
    /// rounded double, bit for bit, on both sides of the fast path's limits (2^53 as the digits' integer, 22 fraction
    /// digits): the exact BigInteger route's on every runtime, and CoreCLR's double.Parse where it runs (Mono's is not
    /// correctly rounded and reads "-0" as +0).
    /// </summary>
    public class BvhNumberTests
    {
        static readonly string[] Edges =
        {
            "0", "-0", "0.0", "-0.000000", "1", "-1", "1.", ".5", "-.5", "0.1", "0.2", "0.3", "-179.999999", "359.9999999999999",
            "9007199254740992", "9007199254740993", "-9007199254740993", "900719925474099.3", "90071992547409.93",
            "1234567890123456789", "12345678901234567890", "0.0000000000000000000001", "0.00000000000000000000001",
            "1.7976931348623157", "4.9406564584124654", "1e3", "-2.5E-3", "+7", "123.456000", "0.0333333",
        };

        static bool OnCoreClr => NumberTextTests.OnCoreClr;

        [Test]
        public void EveryValue_IsTheCorrectlyRoundedDouble()
        {
            var random = new Random(20261217);
            // The exporters' form (6 decimals, as the shipped clips) and longer ones up to 17 significant digits.
            var tokens = Edges.Concat(Enumerable.Range(0, 3000).Select(i =>
            {
                double v = (random.NextDouble() - 0.5) * Math.Pow(10, random.Next(-3, 6));
                return i % 2 == 0 ? v.ToString("F6", CultureInfo.InvariantCulture) : v.ToString("G" + random.Next(1, 18), CultureInfo.InvariantCulture);
            })).ToArray();
            int frames = (tokens.Length + 8) / 9;
            var sb = new StringBuilder(TinyBvh.Text.Substring(0, TinyBvh.Text.IndexOf("Frames:", StringComparison.Ordinal)));
            sb.Append("Frames: ").Append(frames).Append("\nFrame Time: 0.0333333\n");
            for (int i = 0; i < frames * 9; i++) sb.Append(tokens[i % tokens.Length]).Append(i % 9 == 8 ? '\n' : ' ');
            MotionClip clip = BvhReader.Parse(sb.ToString(), "numbers.bvh");
            for (int i = 0; i < frames * 9; i++)
            {
                string token = tokens[i % tokens.Length];
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(DecimalToDouble.Exact(token)), BitConverter.DoubleToInt64Bits(clip.Values[i]), $"'{token}'");
                if (OnCoreClr)
                    Assert.AreEqual(BitConverter.DoubleToInt64Bits(double.Parse(token, NumberStyles.Float, CultureInfo.InvariantCulture)), BitConverter.DoubleToInt64Bits(clip.Values[i]), $"'{token}', CoreCLR");
            }
        }
    }
}

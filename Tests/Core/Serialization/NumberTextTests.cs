using System;
using System.Globalization;
using System.IO;
using System.Text;
using System.Text.RegularExpressions;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    /// <summary>
    /// NumberText writes the shortest text that reads back to the same bits, spelled as CoreCLR's "R" spells it, and
    /// reads text correctly rounded, on every runtime. The expected texts and bits below are CoreCLR's (checked against
    /// its "R" and double.Parse where the tests run on CoreCLR, which are shortest and correctly rounded since .NET Core
    /// 3.0), so on Mono they pin what Mono's own "R" and double.Parse get wrong.
    /// </summary>
    public class NumberTextTests
    {
        /// <summary>CoreCLR 3.0 and later: its "R" and double.Parse are the references there.</summary>
        internal static bool OnCoreClr => TestRuntime.IsCoreClr;

        [TestCase(0x8000000000000000UL, "-0")]
        [TestCase(0x0000000000000001UL, "5E-324")]                    // the smallest subnormal
        [TestCase(0x000FFFFFFFFFFFFFUL, "2.225073858507201E-308")]    // the largest subnormal
        [TestCase(0x0010000000000000UL, "2.2250738585072014E-308")]   // the smallest normal
        [TestCase(0x7FEFFFFFFFFFFFFFUL, "1.7976931348623157E+308")]   // DBL_MAX
        [TestCase(0x3FB999999999999AUL, "0.1")]
        [TestCase(0x3FD3333333333334UL, "0.30000000000000004")]
        [TestCase(0x3FD5555555555555UL, "0.3333333333333333")]
        [TestCase(0x4340000000000000UL, "9007199254740992")]          // 2^53
        [TestCase(0x4340000000000001UL, "9007199254740994")]
        [TestCase(0x44B52D02C7E14AF6UL, "1E+23")]                     // 1e23 lies halfway between two 23-digit neighbours
        [TestCase(0x4415AF1D78B58C40UL, "1E+20")]
        [TestCase(0x4341C37937E08000UL, "10000000000000000")]         // 1e16: 17 places stay plain
        [TestCase(0x4376345785D8A000UL, "1E+17")]
        [TestCase(0x3F1A36E2EB1C432DUL, "0.0001")]
        [TestCase(0x3EE4F8B588E368F1UL, "1E-05")]
        [TestCase(0xC00921FB54442D18UL, "-3.141592653589793")]
        [TestCase(0x3FF0000000000001UL, "1.0000000000000002")]
        [TestCase(0x3FEFFFFFFFFFFFFFUL, "0.9999999999999999")]
        [TestCase(0x4330000000000000UL, "4503599627370496")]          // 2^52: the interval below is half as wide
        [TestCase(0x0350000000000000UL, "1.0020841800044864E-292")]   // 2^-970: a power of two deep in the exponents
        public void Doubles_AreWrittenInCoreClrsShortestForm(ulong bits, string expected)
        {
            double d = BitConverter.Int64BitsToDouble((long)bits);
            Assert.AreEqual(expected, NumberText.Format(d));
            if (OnCoreClr) Assert.AreEqual(d.ToString("R", CultureInfo.InvariantCulture), expected, "CoreCLR's own R");
            Assert.IsTrue(NumberText.TryParse(expected, out double back));
            Assert.AreEqual((long)bits, BitConverter.DoubleToInt64Bits(back), "reads back to the same bits, -0 included");
        }

        [TestCase(0x00000001, "1E-45")]
        [TestCase(0x00800000, "1.1754944E-38")]
        [TestCase(0x7F7FFFFF, "3.4028235E+38")]
        [TestCase(0x3DCCCCCD, "0.1")]
        [TestCase(0x4B800000, "16777216")]
        [TestCase(0x4E6E6B28, "1E+09")]
        [TestCase(0x4CBEBC20, "100000000")]
        [TestCase(unchecked((int)0xC1008F5C), "-8.035")]
        [TestCase(unchecked((int)0x80000000), "-0")]
        public void Floats_AreWrittenInCoreClrsShortestForm(int bits, string expected)
        {
            float f = BitConverter.Int32BitsToSingle(bits);
            Assert.AreEqual(expected, NumberText.Format(f));
            if (OnCoreClr) Assert.AreEqual(f.ToString("R", CultureInfo.InvariantCulture), expected, "CoreCLR's own R");
            Assert.IsTrue(NumberText.TryParse(expected, out double back));
            Assert.AreEqual(bits, BitConverter.SingleToInt32Bits((float)back));
        }

        const string HalfAboveOne = "1.00000000000000011102230246251565404236316680908203125"; // exactly 1 + 2^-53

        [TestCase("-0", 0x8000000000000000UL)]
        [TestCase("-0.000e12", 0x8000000000000000UL)]
        [TestCase("+0", 0UL)]
        [TestCase("9007199254740993", 0x4340000000000000UL)]         // halfway: to the even neighbour, down
        [TestCase("9007199254740995", 0x4340000000000002UL)]         // halfway: to the even neighbour, up
        [TestCase("9007199254740993.0000000000000000000001", 0x4340000000000001UL)]
        [TestCase(HalfAboveOne, 0x3FF0000000000000UL)]
        [TestCase(HalfAboveOne + "0000000000000000000000001", 0x3FF0000000000001UL)]
        [TestCase("2.4703282292062327e-324", 0UL)]                   // just under half the smallest subnormal
        [TestCase("2.4703282292062328e-324", 1UL)]                   // just over it
        [TestCase("2.2250738585072011e-308", 0x000FFFFFFFFFFFFFUL)]  // the number that once hung Java and PHP
        [TestCase("2.2250738585072012e-308", 0x0010000000000000UL)]
        [TestCase("1.7976931348623158e308", 0x7FEFFFFFFFFFFFFFUL)]   // under DBL_MAX + half an ulp
        [TestCase("1.7976931348623159e308", 0x7FF0000000000000UL)]   // over it: infinity, which callers reject
        [TestCase("-1e400", 0xFFF0000000000000UL)]
        [TestCase("1e-400", 0UL)]
        [TestCase("1e23", 0x44B52D02C7E14AF6UL)]
        [TestCase("-0.04377227555064667", 0xBFA66951D7EC4D60UL)]    // one Mono's double.Parse reads 1 ulp off (the review)
        [TestCase(".5", 0x3FE0000000000000UL)]
        [TestCase("7.", 0x401C000000000000UL)]
        [TestCase("2.5E-3", 0x3F647AE147AE147BUL)]
        public void Text_IsReadCorrectlyRounded(string text, ulong bits)
        {
            Assert.IsTrue(NumberText.TryParse(text, out double value));
            Assert.AreEqual((long)bits, BitConverter.DoubleToInt64Bits(value), text);
            Assert.AreEqual((long)bits, BitConverter.DoubleToInt64Bits(DecimalToDouble.Exact(text)), "the exact route");
            if (OnCoreClr) Assert.AreEqual((long)bits, BitConverter.DoubleToInt64Bits(double.Parse(text, NumberStyles.Float, CultureInfo.InvariantCulture)), "CoreCLR's double.Parse");
        }

        [Test]
        public void ADropped800thDigit_StillDecidesATie()
        {
            // Past 780 significant digits only whether a nonzero digit follows can matter: here it breaks a tie.
            string tie = HalfAboveOne + new string('0', 900);
            Assert.IsTrue(NumberText.TryParse(tie, out double down));
            Assert.IsTrue(NumberText.TryParse(tie + "1", out double up));
            Assert.AreEqual(1.0, down);
            Assert.AreEqual(BitConverter.Int64BitsToDouble(0x3FF0000000000001), up);
        }

        [TestCase("")]
        [TestCase("-")]
        [TestCase(".")]
        [TestCase("1e")]
        [TestCase("1e+")]
        [TestCase("1.2.3")]
        [TestCase("--1")]
        [TestCase("0x10")]
        [TestCase("NaN")]
        [TestCase("Infinity")]
        [TestCase("1,5")]
        [TestCase(" 1")]
        public void NotANumber_IsRefused(string text)
        {
            Assert.IsFalse(NumberText.TryParse(text, out _));
        }

        [Test]
        public void RandomDoublesAndFloats_AreShortest_AndReadBackBitForBit()
        {
            // 100,000 of each on CoreCLR (random bits, scaled uniforms, rounded decimals; scratch runs of 10^7 agreed
            // too), 25,000 on other runtimes, where there is no "R" to compare with and the tests run 3-4 times slower.
            var rng = new Random(20261224);
            var bytes = new byte[8];
            int checkedAgainstCoreClr = 0, count = OnCoreClr ? 100_000 : 25_000;
            for (int k = 0; k < count; k++)
            {
                double d;
                switch (k % 3)
                {
                    case 0: rng.NextBytes(bytes); d = BitConverter.ToDouble(bytes, 0); break;
                    case 1: d = (rng.NextDouble() - 0.5) * Math.Pow(10, rng.Next(-30, 30)); break;
                    default: d = Math.Round((rng.NextDouble() - 0.5) * 1000, rng.Next(0, 9)); break;
                }
                if (double.IsNaN(d) || double.IsInfinity(d)) continue;
                string text = NumberText.Format(d);
                Assert.IsTrue(NumberText.TryParse(text, out double back), text);
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(d), BitConverter.DoubleToInt64Bits(back), text);
                AssertNoShorterTextReadsBack(d, text);
                if (OnCoreClr)
                {
                    Assert.AreEqual(d.ToString("R", CultureInfo.InvariantCulture), text);
                    checkedAgainstCoreClr++;
                }
                float f = (float)d;
                if (float.IsInfinity(f)) continue;
                string ftext = NumberText.Format(f);
                Assert.IsTrue(NumberText.TryParse(ftext, out double fback), ftext);
                Assert.AreEqual(BitConverter.SingleToInt32Bits(f), BitConverter.SingleToInt32Bits((float)fback), ftext);
                if (OnCoreClr) Assert.AreEqual(f.ToString("R", CultureInfo.InvariantCulture), ftext);
            }
            if (OnCoreClr) Assert.Greater(checkedAgainstCoreClr, 99_000, "NaN and infinities are the only values left out");
        }

        /// <summary>
        /// Shortest: neither decimal one digit shorter next to the text (its digits cut, and cut plus one) reads back
        /// to <paramref name="d"/>; any shorter text that did would make one of those two read back too.
        /// </summary>
        static void AssertNoShorterTextReadsBack(double d, string text)
        {
            Match m = Regex.Match(text, @"^(-?)(\d+)(?:\.(\d+))?(?:E([+-]\d+))?$");
            Assert.IsTrue(m.Success, text);
            string digits = (m.Groups[2].Value + m.Groups[3].Value).TrimStart('0');
            int exponent = (m.Groups[4].Success ? int.Parse(m.Groups[4].Value, CultureInfo.InvariantCulture) - (m.Groups[2].Value.Length - 1) : 0) - m.Groups[3].Value.Length;
            string trimmed = digits.TrimEnd('0');
            exponent += digits.Length - trimmed.Length;
            if (trimmed.Length < 2) return;
            ulong cut = ulong.Parse(trimmed.Substring(0, trimmed.Length - 1), CultureInfo.InvariantCulture);
            foreach (ulong candidate in new[] { cut, cut + 1 })
            {
                string shorter = m.Groups[1].Value + candidate.ToString(CultureInfo.InvariantCulture) + "E" + (exponent + 1).ToString(CultureInfo.InvariantCulture);
                Assert.IsTrue(NumberText.TryParse(shorter, out double v));
                Assert.AreNotEqual(BitConverter.DoubleToInt64Bits(d), BitConverter.DoubleToInt64Bits(v), $"{shorter} is shorter than {text}");
            }
        }

        [Test]
        public void RandomDecimalText_IsReadAsTheExactRouteReadsIt()
        {
            // Every length up to 40 digits and exponents across the range: the fast paths (Clinger, Eisel-Lemire)
            // against the BigInteger quotient, and on CoreCLR against its double.Parse.
            var rng = new Random(20261225);
            var sb = new StringBuilder();
            for (int k = 0; k < 100_000; k++)
            {
                sb.Clear();
                if (rng.Next(4) == 0) sb.Append('-');
                int digits = rng.Next(1, k % 10 == 0 ? 41 : 21), pointAt = rng.Next(-1, digits + 1);
                for (int i = 0; i < digits; i++)
                {
                    if (i == pointAt) sb.Append('.');
                    sb.Append((char)('0' + rng.Next(10)));
                }
                if (rng.Next(3) == 0) sb.Append('e').Append(rng.Next(-345, 315));
                string text = sb.ToString();
                Assert.IsTrue(NumberText.TryParse(text, out double value), text);
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(DecimalToDouble.Exact(text)), BitConverter.DoubleToInt64Bits(value), text);
                if (OnCoreClr)
                    Assert.AreEqual(BitConverter.DoubleToInt64Bits(double.Parse(text, NumberStyles.Float, CultureInfo.InvariantCulture)), BitConverter.DoubleToInt64Bits(value), text);
            }
        }

        // CoreCLR's "F" texts (BvhWriter's fixed decimals, the CLI's 6-decimal apply output): exact, ties to even, sign kept.
        [TestCase(0.125, 2, "0.12")]
        [TestCase(0.375, 2, "0.38")]
        [TestCase(2.5, 0, "2")]
        [TestCase(3.5, 0, "4")]
        [TestCase(-2.5, 0, "-2")]
        [TestCase(-1e-7, 6, "-0.000000")]   // Mono writes 0.000000
        [TestCase(-0.0, 6, "-0.000000")]
        [TestCase(5e-7, 6, "0.000000")]     // the double is just under 5e-7
        [TestCase(1.0000005, 6, "1.000001")]
        [TestCase(123.4567895, 6, "123.456789")]
        [TestCase(9.9999995, 6, "9.999999")]
        [TestCase(1e20, 6, "100000000000000000000.000000")]
        [TestCase(12345678.9, 15, "12345678.900000000372529")]
        [TestCase(1.0 / 3, 15, "0.333333333333333")]
        [TestCase(5e-324, 15, "0.000000000000000")]
        public void FixedDecimals_AreCoreClrsExactRounding(double d, int decimals, string expected)
        {
            var sb = new StringBuilder();
            NumberText.AppendFixed(sb, d, decimals);
            Assert.AreEqual(expected, sb.ToString());
            if (OnCoreClr) Assert.AreEqual(d.ToString("F" + decimals, CultureInfo.InvariantCulture), expected, "CoreCLR's own F");
        }

        [Test]
        public void FixedDecimals_OfRandomDoubles_AreCoreClrsAndReadBackToTheRoundedValue()
        {
            var rng = new Random(20261226);
            var sb = new StringBuilder();
            for (int k = 0; k < 50_000; k++)
            {
                double d = k % 2 == 0 ? (rng.NextDouble() - 0.5) * Math.Pow(10, rng.Next(-12, 16)) : rng.Next(-1 << 30, 1 << 30) / Math.Pow(2, rng.Next(0, 40));
                int decimals = rng.Next(0, 16);
                sb.Clear();
                NumberText.AppendFixed(sb, d, decimals);
                string text = sb.ToString();
                if (OnCoreClr) Assert.AreEqual(d.ToString("F" + decimals, CultureInfo.InvariantCulture), text);
                // Off CoreCLR: the text is within half a unit of its last place of d (ties aside, the nearest such text).
                Assert.IsTrue(NumberText.TryParse(text, out double back), text);
                Assert.LessOrEqual(Math.Abs(back - d), 0.5 * Math.Pow(10, -decimals) * (1 + 1e-9) + Math.Abs(d) * 1e-15, text);
            }
        }

        [TestCase("elderly")]
        [TestCase("feminine")]
        public void EveryNumberOfTheShippedSets_ReadsAndWritesBackToItsText(string style)
        {
            // The CLI wrote these on CoreCLR: each number is CoreCLR's shortest text of a double or of a float.
            string path = Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", $"walk_{style}.sfset");
            int count = 0;
            foreach (Match m in Regex.Matches(File.ReadAllText(path), @"(?<=[\[,:]\s*)-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?"))
            {
                string token = m.Value;
                Assert.IsTrue(NumberText.TryParse(token, out double d), token);
                if (OnCoreClr) Assert.AreEqual(BitConverter.DoubleToInt64Bits(double.Parse(token, CultureInfo.InvariantCulture)), BitConverter.DoubleToInt64Bits(d), token);
                float f = (float)d;
                Assert.That(NumberText.Format(d) == token || NumberText.Format(f) == token, $"'{token}' is written back as {NumberText.Format(d)} or {NumberText.Format(f)}");
                count++;
            }
            Assert.Greater(count, 10_000, "the shipped sets hold over 10,000 numbers each");
        }
    }
}

using System;
using System.Globalization;
using System.Text;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    public class JsonWriterTests
    {
        static JsonValue Parse(string text) => JsonReader.Parse(text, "written.json");

        static double[] RandomDoubles(int count, int seed)
        {
            var rng = new Random(seed);
            var bytes = new byte[8];
            var values = new double[count];
            for (int i = 0; i < count; i++)
            {
                double d;
                switch (i % 6)
                {
                    case 0: // any finite bit pattern: subnormals, huge, tiny, both signs
                        do { rng.NextBytes(bytes); d = BitConverter.ToDouble(bytes, 0); } while (double.IsNaN(d) || double.IsInfinity(d));
                        break;
                    case 1: d = rng.NextDouble() * 2 - 1; break;
                    case 2: d = (rng.NextDouble() - 0.5) * Math.Pow(10, rng.Next(-320, 308)); break;
                    case 3: d = Math.Round((rng.NextDouble() - 0.5) * 1e6); break;
                    case 4: d = BitConverter.Int64BitsToDouble(rng.Next(1, 1 << 20)) * (rng.Next(2) == 0 ? 1 : -1); break;
                    default: d = (rng.NextDouble() - 0.5) * 1e300 * (rng.Next(2) == 0 ? 1 : 1e8); break;
                }
                values[i] = d;
            }
            return values;
        }

        [TestCase(false)]
        [TestCase(true)]
        public void RandomDoublesRoundTripExactly(bool indented)
        {
            var values = RandomDoubles(10_000, 20240611);
            var extremes = new[]
            {
                double.MaxValue, double.MinValue, double.Epsilon, -double.Epsilon, 2.2250738585072014E-308,
                2.2250738585072009E-308, 0.1, 0.2, 0.30000000000000004, 1.0 / 3, 9007199254740993.0,
                9007199254740992.0, 123456789012345680.0, 1e21, 1e22, 1e23, 5e-324, 1.7976931348623157e308, Math.PI,
            };
            var doc = JsonBuild.NewObject().Set("random", values).Set("extremes", extremes);
            string text = JsonWriter.Write(doc, indented);
            var back = Parse(text);
            AssertBitwiseEqual(values, back.Get("random").AsDoubleArray());
            AssertBitwiseEqual(extremes, back.Get("extremes").AsDoubleArray());
        }

        [Test]
        public void SingleArrays_ReadBackToTheSameFloat_InAtMostNineDigits()
        {
            // What compact SF sets rely on: the text of a float32 array, read as doubles and cast, gives the floats the
            // player's tables would have held from the original doubles.
            var rng = new Random(20261217);
            var values = new double[20_000];
            for (int i = 0; i < values.Length; i++) values[i] = (rng.NextDouble() - 0.5) * Math.Pow(10, rng.Next(-6, 5));
            string text = JsonWriter.Write(JsonBuild.NewObject().Set("m", new[] { values }, true), false);
            double[] back = Parse(text).Get("m").Items[0].AsDoubleArray();
            for (int i = 0; i < values.Length; i++)
                Assert.AreEqual((float)values[i], (float)back[i], 0f, $"value {i}: {values[i]:R} became {back[i]:R}");
            Assert.AreEqual("[[0.1,-8.035378,0,100]]", JsonWriter.Write(JsonBuild.NewObject().Set("m", new[] { new[] { 0.1, -8.035378924585022, 0, 100 } }, true), false).Substring(5).TrimEnd('}'));
            Assert.Less(text.Length, values.Length * 14, "at most 9 significant digits a number (plus sign, point, exponent)");
        }

        [TestCase(3.0, "3")]
        [TestCase(-12.0, "-12")]
        [TestCase(0.0, "0")]
        [TestCase(-0.0, "0")]
        [TestCase(0.5, "0.5")]
        [TestCase(1e-7, "1E-07")]
        [TestCase(1.5e300, "1.5E+300")]
        public void NumbersAreShortAndInvariant(double d, string expected)
        {
            Assert.AreEqual(expected, JsonWriter.Write(JsonBuild.From(d), false));
        }

        [Test]
        public void NumbersIgnoreTheCurrentCulture()
        {
            var saved = CultureInfo.CurrentCulture;
            var odd = (CultureInfo)CultureInfo.InvariantCulture.Clone();
            odd.NumberFormat.NumberDecimalSeparator = ",";
            odd.NumberFormat.NegativeSign = "~";
            try
            {
                CultureInfo.CurrentCulture = odd;
                string text = JsonWriter.Write(JsonBuild.NewArray().Add(1.5).Add(-2.25e-10), false);
                Assert.AreEqual("[1.5,-2.25E-10]", text);
                CollectionAssert.AreEqual(new[] { 1.5, -2.25e-10 }, Parse(text).AsDoubleArray());
            }
            finally
            {
                CultureInfo.CurrentCulture = saved;
            }
        }

        [Test]
        public void StringsRoundTripWithEscapes()
        {
            var sb = new StringBuilder();
            for (char c = '\0'; c < ' '; c++) sb.Append(c);
            string[] samples =
            {
                "", "plain", "quote \" backslash \\ slash /", sb.ToString(), "emoji 😀 and 🎉", "Grüße, 日本語",
                "\u007f\u0080\u2028\u2029\uFEFF", "lone \uD800 high", "lone \uDC00 low", "reversed \uDE00\uD83D",
                "end high \uD83D",
            };
            var array = JsonBuild.NewArray();
            foreach (string s in samples) array.Add(s);
            var obj = JsonBuild.NewObject();
            foreach (string s in samples) obj.Set(s, s);
            foreach (bool indented in new[] { false, true })
            {
                var back = Parse(JsonWriter.Write(JsonBuild.NewArray().Add(array).Add(obj), indented));
                var items = back.Items[0].Items;
                var props = back.Items[1].Properties;
                for (int i = 0; i < samples.Length; i++)
                {
                    Assert.AreEqual(samples[i], items[i].AsString());
                    Assert.AreEqual(samples[i], props[i].Key);
                    Assert.AreEqual(samples[i], props[i].Value.AsString());
                }
            }
        }

        [Test]
        public void EscapesAreTheStandardOnes()
        {
            Assert.AreEqual("\"a\\\"b\\\\c\\n\\r\\t\\b\\f\\u0001\\u001F/😀\"",
                JsonWriter.Write(JsonBuild.From("a\"b\\c\n\r\t\b\f\u0001\u001f/😀"), false));
            Assert.AreEqual("\"x\\uD800y\"", JsonWriter.Write(JsonBuild.From("x\uD800y"), false));
        }

        [Test]
        public void CompactLayout()
        {
            var doc = JsonBuild.NewObject()
                .Set("format", "sfset").Set("version", 1).Set("ok", true).Set("none", JsonBuild.Null)
                .Set("v", new[] { 1.0, -2.5 }).Set("m", new[] { new[] { 1.0 }, new[] { 2.0 } })
                .Set("e", JsonBuild.NewArray()).Set("o", JsonBuild.NewObject());
            Assert.AreEqual("{\"format\":\"sfset\",\"version\":1,\"ok\":true,\"none\":null,\"v\":[1,-2.5],\"m\":[[1],[2]],\"e\":[],\"o\":{}}",
                JsonWriter.Write(doc, false));
        }

        [Test]
        public void IndentedLayoutKeepsNumberArraysOnOneLine()
        {
            var doc = JsonBuild.NewObject()
                .Set("format", "sfset")
                .Set("version", 1)
                .Set("matrix", new[] { new[] { 1.0, 2.0, 3.0 }, new[] { 4.0, 5.0, 6.0 } })
                .Set("dofs", JsonBuild.NewArray()
                    .Add(JsonBuild.NewObject().Set("name", "hip").Set("omega", 0.25))
                    .Add(JsonBuild.NewObject()))
                .Set("mixed", JsonBuild.NewArray().Add(1.0).Add("a"))
                .Set("empty", JsonBuild.NewArray());
            string expected =
                "{\n" +
                "  \"format\": \"sfset\",\n" +
                "  \"version\": 1,\n" +
                "  \"matrix\": [\n" +
                "    [1, 2, 3],\n" +
                "    [4, 5, 6]\n" +
                "  ],\n" +
                "  \"dofs\": [\n" +
                "    {\n" +
                "      \"name\": \"hip\",\n" +
                "      \"omega\": 0.25\n" +
                "    },\n" +
                "    {}\n" +
                "  ],\n" +
                "  \"mixed\": [\n" +
                "    1,\n" +
                "    \"a\"\n" +
                "  ],\n" +
                "  \"empty\": []\n" +
                "}\n";
            Assert.AreEqual(expected, JsonWriter.Write(doc, true));
        }

        [Test]
        public void ParsedDocumentsWriteBackIdentically()
        {
            string text = "{\"b\":1,\"a\":[true,false,null,\"s\",{\"z\":[],\"y\":{}}],\"n\":-1.25E-05}";
            Assert.AreEqual(text, JsonWriter.Write(Parse(text), false));
            string indented = JsonWriter.Write(Parse(text), true);
            Assert.AreEqual(indented, JsonWriter.Write(Parse(indented), true));
        }

        [Test]
        public void WritingIsLimitedToTheDepthTheReaderAccepts()
        {
            JsonValue Nest(int depth)
            {
                var v = JsonBuild.NewArray();
                for (int i = 1; i < depth; i++) v = JsonBuild.NewArray().Add(v);
                return v;
            }
            Assert.DoesNotThrow(() => Parse(JsonWriter.Write(Nest(256), false)));
            Assert.Throws<InvalidOperationException>(() => JsonWriter.Write(Nest(257), false));
        }

        static void AssertBitwiseEqual(double[] expected, double[] actual)
        {
            Assert.AreEqual(expected.Length, actual.Length);
            for (int i = 0; i < expected.Length; i++)
            {
                long e = BitConverter.DoubleToInt64Bits(expected[i] == 0 ? 0.0 : expected[i]); // -0 is written as 0
                long a = BitConverter.DoubleToInt64Bits(actual[i]);
                if (e != a) Assert.Fail($"[{i}] wrote {expected[i]:R} and read back {actual[i]:R}");
            }
        }
    }
}

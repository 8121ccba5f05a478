using System;
using System.Text;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    public class JsonReaderTests
    {
        static JsonValue Parse(string text) => JsonReader.Parse(text, "test.json");

        static JsonException ParseError(string text) =>
            Assert.Throws<JsonException>(() => Parse(text))!;

        [Test]
        public void ParsesEveryKindOfValue()
        {
            var root = Parse(" {\"n\": null, \"t\": true, \"f\": false, \"x\": -1.5e2, \"s\": \"hi\", \"a\": [1, [2], {}], \"o\": {\"k\": []}} ");
            Assert.AreEqual(JsonKind.Object, root.Kind);
            Assert.AreEqual(JsonKind.Null, root.Get("n").Kind);
            Assert.That(root.Get("t").AsBool(), Is.True);
            Assert.That(root.Get("f").AsBool(), Is.False);
            Assert.AreEqual(-150.0, root.Get("x").AsDouble());
            Assert.AreEqual("hi", root.Get("s").AsString());
            var a = root.Get("a").Items;
            Assert.AreEqual(3, a.Count);
            Assert.AreEqual(1.0, a[0].AsDouble());
            Assert.AreEqual(2.0, a[1].Items[0].AsDouble());
            Assert.AreEqual(0, a[2].Properties.Count);
            Assert.AreEqual(0, root.Get("o").Get("k").Items.Count);
            CollectionAssert.AreEqual(new[] { "n", "t", "f", "x", "s", "a", "o" }, KeysOf(root));
        }

        [TestCase("0", 0.0)]
        [TestCase("-0.0", 0.0)]
        [TestCase("7", 7.0)]
        [TestCase("-12.25", -12.25)]
        [TestCase("1E+2", 100.0)]
        [TestCase("1e-2", 0.01)]
        [TestCase("2.5E3", 2500.0)]
        [TestCase("1e-400", 0.0)]
        [TestCase("1.7976931348623157e308", double.MaxValue)]
        [TestCase("4.9406564584124654E-324", double.Epsilon)]
        [TestCase("123456789012345678901234567890", 1.2345678901234568E+29)]
        public void ParsesNumbers(string text, double expected)
        {
            Assert.AreEqual(expected, Parse(text).AsDouble());
        }

        [Test]
        public void NegativeZeroKeepsItsSign()
        {
            Assert.That(double.IsNegative(Parse("-0").AsDouble()), Is.True);
        }

        [Test]
        public void DecodesEveryEscape()
        {
            string s = Parse("\"a\\\"b\\\\c\\/d\\be\\ff\\ng\\rh\\ti\\u00e9\\u00C9\\u0000\\ud83d\\ude00z\"").AsString();
            Assert.AreEqual("a\"b\\c/d\be\ff\ng\rh\ti\u00e9\u00c9\0\U0001F600z", s);
        }

        [Test]
        public void KeepsNonAsciiTextAsIs()
        {
            Assert.AreEqual("Grüße 😀 日本", Parse("\"Grüße 😀 日本\"").AsString());
        }

        [Test]
        public void AcceptsAllFourWhitespaceCharactersAndABom()
        {
            var v = Parse("\uFEFF \t\r\n[ \t1\r\n,\n2 ]\n");
            CollectionAssert.AreEqual(new[] { 1.0, 2.0 }, v.AsDoubleArray());
        }

        [Test]
        public void ParsesALargeNumberArray()
        {
            var rng = new Random(5);
            var expected = new double[100_000];
            var sb = new StringBuilder("[");
            for (int i = 0; i < expected.Length; i++)
            {
                expected[i] = (rng.NextDouble() - 0.5) * Math.Pow(10, rng.Next(-30, 30));
                if (i > 0) sb.Append(',');
                NumberText.Append(sb, expected[i]); // not the runtime's "R": Mono's does not always round-trip
            }
            sb.Append(']');
            CollectionAssert.AreEqual(expected, Parse(sb.ToString()).AsDoubleArray());
        }

        [Test]
        public void NumberArraysMixedWithOtherValuesKeepEveryItem()
        {
            var v = Parse("[1, 2, [3, 4, 5], 6, [[7], [8, [9, 10]]], \"s\", 11, [], -0.5]");
            var items = v.Items;
            Assert.AreEqual(9, items.Count);
            Assert.AreEqual(1.0, items[0].AsDouble());
            Assert.AreEqual(2.0, items[1].AsDouble());
            CollectionAssert.AreEqual(new[] { 3.0, 4.0, 5.0 }, items[2].AsDoubleArray());
            Assert.AreEqual(6.0, items[3].AsDouble());
            CollectionAssert.AreEqual(new[] { 7.0 }, items[4].Items[0].AsDoubleArray());
            Assert.AreEqual(8.0, items[4].Items[1].Items[0].AsDouble());
            CollectionAssert.AreEqual(new[] { 9.0, 10.0 }, items[4].Items[1].Items[1].AsDoubleArray());
            Assert.AreEqual("s", items[5].AsString());
            Assert.AreEqual(11.0, items[6].AsDouble());
            Assert.AreEqual(0, items[7].AsDoubleArray().Length);
            Assert.AreEqual(-0.5, items[8].AsDouble());
            Assert.AreEqual("$[4][1][1][1]", items[4].Items[1].Items[1].Items[1].Path);
        }

        [Test]
        public void ItemsOfNumberArraysKnowTheirPathAndPosition()
        {
            var root = Parse("{\"counts\": [1, 2,\n    2.5, 4], \"mixed\": [7, 8.5, null]}");
            var counts = root.Get("counts");
            Assert.That(counts.Items, Is.SameAs(counts.Items));
            var e = Assert.Throws<JsonException>(() => counts.Items[2].AsInt())!;
            Assert.AreEqual("test.json:2:5: $.counts[2]: expected an integer but found the number 2.5", e.Message);
            e = Assert.Throws<JsonException>(() => root.Get("mixed").Items[1].AsInt())!;
            Assert.AreEqual("test.json:2:27: $.mixed[1]: expected an integer but found the number 8.5", e.Message);
            e = Assert.Throws<JsonException>(() => root.Get("mixed").AsDoubleArray())!;
            Assert.AreEqual("test.json:2:32: $.mixed[2]: expected a number but found null", e.Message);
        }

        [Test]
        public void ManyKeysAreLookedUpAndDuplicatesFoundPastTheLinearScan()
        {
            var sb = new StringBuilder("{");
            for (int i = 0; i < 50; i++) sb.Append(i > 0 ? "," : "").Append("\"k").Append(i).Append("\":").Append(i);
            var v = Parse(sb + "}");
            Assert.AreEqual(37, v.Get("k37").AsInt());
            Assert.That(v.TryGet("k50", out _), Is.False);
            var e = ParseError(sb + ",\"k40\":1}");
            StringAssert.Contains("duplicate key 'k40'", e.Message);
        }

        // Each malformed input: the expected 1-based line and column, and a fragment of the problem.
        [TestCase("", 1, 1, "unexpected end of input: expected a value")]
        [TestCase("   \n  ", 2, 3, "unexpected end of input")]
        [TestCase("{\"a\": 1", 1, 8, "expected ',' or '}' after object member")]
        [TestCase("{\"a\": ", 1, 7, "unexpected end of input: expected a value")]
        [TestCase("{\"a\"", 1, 5, "expected ':' after key 'a'")]
        [TestCase("{", 1, 2, "expected a key in double quotes")]
        [TestCase("[1, 2", 1, 6, "expected ',' or ']' after array element")]
        [TestCase("[1 2]", 1, 4, "expected ',' or ']' after array element")]
        [TestCase("{\"a\": 1 \"b\": 2}", 1, 9, "expected ',' or '}' after object member")]
        [TestCase("{\"a\" 1}", 1, 6, "expected ':' after key 'a'")]
        [TestCase("[1, 2,]", 1, 6, "trailing comma before ']'")]
        [TestCase("[1, 2,\n  ]", 1, 6, "trailing comma before ']'")]
        [TestCase("{\"a\": 1,}", 1, 8, "trailing comma before '}'")]
        [TestCase("[,1]", 1, 2, "expected a value but found ','")]
        [TestCase("[1,,2]", 1, 4, "expected a value but found ','")]
        [TestCase("{,}", 1, 2, "expected a key in double quotes but found ','")]
        [TestCase("{'a': 1}", 1, 2, "expected a key in double quotes but found '''")]
        [TestCase("{a: 1}", 1, 2, "expected a key in double quotes but found 'a'")]
        [TestCase("['a']", 1, 2, "strings must use double quotes")]
        [TestCase("01", 1, 1, "leading zeros are not allowed")]
        [TestCase("[1, 01]", 1, 5, "leading zeros are not allowed")]
        [TestCase("[-01]", 1, 2, "leading zeros are not allowed")]
        [TestCase("[00]", 1, 2, "leading zeros are not allowed")]
        [TestCase("[1.]", 1, 4, "expected a digit after the decimal point")]
        [TestCase("[1.e5]", 1, 4, "expected a digit after the decimal point")]
        [TestCase("[1e]", 1, 4, "expected a digit in the exponent")]
        [TestCase("[1e+]", 1, 5, "expected a digit in the exponent")]
        [TestCase("[-]", 1, 3, "expected a digit after '-'")]
        [TestCase("[.5]", 1, 2, "numbers must start with a digit")]
        [TestCase("[+1]", 1, 2, "numbers must not start with '+'")]
        [TestCase("[0x10]", 1, 3, "expected ',' or ']' after array element")]
        [TestCase("{\"x\": NaN}", 1, 7, "'NaN' is not valid JSON")]
        [TestCase("[Infinity]", 1, 2, "'Infinity' is not valid JSON")]
        [TestCase("[-Infinity]", 1, 2, "'-Infinity' is not valid JSON")]
        [TestCase("[1e400]", 1, 2, "number 1e400 is too large for a double")]
        [TestCase("[-1e400]", 1, 2, "too large for a double")]
        [TestCase("\"abc", 1, 1, "unterminated string")]
        [TestCase("[\"ok\", \"abc\\\"]", 1, 8, "unterminated string")]
        [TestCase("{\n  \"a\": \"abc\n}", 2, 12, "unescaped control character U+000A in string")]
        [TestCase("[\"a\tb\"]", 1, 4, "unescaped control character U+0009")]
        [TestCase("[\"\\x\"]", 1, 3, "invalid escape '\\x'")]
        [TestCase("[\"\\u12G4\"]", 1, 3, "invalid \\u escape")]
        [TestCase("[\"\\u12\"]", 1, 3, "invalid \\u escape")]
        [TestCase("{\"x\": 1, \"x\": 2}", 1, 10, "duplicate key 'x'")]
        [TestCase("tru", 1, 1, "unexpected 'tru'")]
        [TestCase("True", 1, 1, "unexpected 'True'")]
        [TestCase("nul", 1, 1, "unexpected 'nul'")]
        [TestCase("[true false]", 1, 7, "expected ',' or ']' after array element")]
        [TestCase("truex", 1, 5, "unexpected 'x' after the JSON value")]
        [TestCase("1 2", 1, 3, "unexpected '2' after the JSON value")]
        [TestCase("{} {}", 1, 4, "after the JSON value")]
        [TestCase("// note\n1", 1, 1, "comments are not allowed")]
        [TestCase("[1]\u00A0", 1, 4, "unexpected 'U+00A0' after the JSON value")]
        [TestCase("{\n  \"a\": [1,\n    2,,3]}", 3, 7, "expected a value but found ','")]
        [TestCase("[1,\r\n2,\r\n x]", 3, 2, "unexpected 'x'")]
        [TestCase("[1,\r2,\r x]", 3, 2, "unexpected 'x'")]
        public void MalformedInputReportsLineAndColumn(string text, int line, int column, string problem)
        {
            var e = ParseError(text);
            StringAssert.Contains(problem, e.Problem);
            Assert.AreEqual(line, e.Line, "line; message: " + e.Message);
            Assert.AreEqual(column, e.Column, "column; message: " + e.Message);
            Assert.AreEqual("test.json", e.SourceName);
            StringAssert.StartsWith($"test.json:{line}:{column}: ", e.Message);
            Assert.That(e, Is.InstanceOf<FormatException>());
        }

        [Test]
        public void DuplicateKeyNamesTheObjectPath()
        {
            var e = ParseError("{\"dofs\": [{}, {\"omega\": 1,\n \"omega\": 2}]}");
            Assert.AreEqual("$.dofs[1]", e.JsonPath);
            Assert.AreEqual(2, e.Line);
            Assert.AreEqual(2, e.Column);
            Assert.AreEqual("test.json:2:2: $.dofs[1]: duplicate key 'omega'", e.Message);
        }

        [TestCase(256, true)]
        [TestCase(257, false)]
        [TestCase(300, false)]
        public void NestingIsLimitedTo256Levels(int depth, bool ok)
        {
            string arrays = new string('[', depth) + new string(']', depth);
            var sb = new StringBuilder();
            for (int i = 0; i < depth; i++) sb.Append("{\"a\":");
            sb.Append("1").Append('}', depth);
            foreach (string text in new[] { arrays, sb.ToString() })
            {
                if (ok)
                {
                    Assert.DoesNotThrow(() => Parse(text));
                    continue;
                }
                var e = ParseError(text);
                StringAssert.Contains("nesting deeper than 256 levels", e.Problem);
                Assert.AreEqual(1, e.Line);
                Assert.AreEqual(text[0] == '[' ? 257 : 256 * 5 + 1, e.Column);
            }
        }

        [Test]
        public void VeryDeepNestingIsAnErrorNotAStackOverflow()
        {
            var e = ParseError(new string('[', 1_000_000));
            StringAssert.Contains("nesting deeper", e.Problem);
        }

        [Test]
        public void ParsedValuesKnowTheirPathAndPosition()
        {
            var root = Parse("{\"a\": [0, 1,\n  {\"b\": \"x\"}]}");
            var b = root.Get("a").Items[2].Get("b");
            Assert.AreEqual("$.a[2].b", b.Path);
            var e = Assert.Throws<JsonException>(() => b.AsDouble())!;
            Assert.AreEqual("$.a[2].b", e.JsonPath);
            Assert.AreEqual(2, e.Line);
            Assert.AreEqual(9, e.Column);
            Assert.AreEqual("test.json:2:9: $.a[2].b: expected a number but found a string \"x\"", e.Message);
        }

        [Test]
        public void RejectsNullArguments()
        {
            Assert.Throws<ArgumentNullException>(() => JsonReader.Parse(null!, "x"));
            Assert.Throws<ArgumentNullException>(() => JsonReader.Parse("1", null!));
        }

        static string[] KeysOf(JsonValue obj)
        {
            var keys = new string[obj.Properties.Count];
            for (int i = 0; i < keys.Length; i++) keys[i] = obj.Properties[i].Key;
            return keys;
        }
    }
}

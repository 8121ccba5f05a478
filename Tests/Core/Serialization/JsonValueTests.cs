#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    public class JsonValueTests
    {
        static JsonValue Parse(string text) => JsonReader.Parse(text, "style.sfset.json");

        [TestCase(double.NaN)]
        [TestCase(double.PositiveInfinity)]
        [TestCase(double.NegativeInfinity)]
        public void NonFiniteNumbersAreRejected(double d)
        {
            Assert.Throws<ArgumentException>(() => JsonBuild.From(d));
            Assert.Throws<ArgumentException>(() => JsonBuild.NewObject().Set("x", d));
            Assert.Throws<ArgumentException>(() => JsonBuild.NewObject().Set("x", new[] { 1.0, d }));
            Assert.Throws<ArgumentException>(() => JsonBuild.NewArray().Add(d));
        }

        [Test]
        public void FactoriesMakeTheRightKinds()
        {
            Assert.AreEqual(JsonKind.Null, JsonBuild.Null.Kind);
            Assert.AreEqual(JsonKind.Bool, JsonBuild.From(true).Kind);
            Assert.AreEqual(JsonKind.Number, JsonBuild.From(1.5).Kind);
            Assert.AreEqual(JsonKind.String, JsonBuild.From("s").Kind);
            Assert.AreEqual(JsonKind.Array, JsonBuild.Array(new[] { JsonBuild.Null, JsonBuild.From(2.0) }).Kind);
            Assert.AreEqual(JsonKind.Object, JsonBuild.NewObject().Kind);
            Assert.That(JsonBuild.Null, Is.Not.SameAs(JsonBuild.Null));
            Assert.Throws<ArgumentNullException>(() => JsonBuild.From((string)null!));
        }

        [Test]
        public void ObjectsKeepInsertionOrderAndReplaceInPlace()
        {
            var o = JsonBuild.NewObject()
                .Set("version", 2)
                .Set("name", "walk")
                .Set("loop", true)
                .Set("rate", 30.0)
                .Set("weights", new[] { 1.0, 2.0 })
                .Set("meta", JsonBuild.NewObject());
            o.Set("name", "run");
            var keys = new List<string>();
            foreach (var p in o.Properties) keys.Add(p.Key);
            CollectionAssert.AreEqual(new[] { "version", "name", "loop", "rate", "weights", "meta" }, keys);
            Assert.AreEqual("run", o.Get("name").AsString());
            Assert.AreEqual(2, o.Get("version").AsInt());
            Assert.That(o.Get("loop").AsBool(), Is.True);
            CollectionAssert.AreEqual(new[] { 1.0, 2.0 }, o.Get("weights").AsDoubleArray());
        }

        [Test]
        public void ArraysAddInOrder()
        {
            var a = JsonBuild.NewArray().Add(1.0).Add("two").Add(JsonBuild.From(false));
            Assert.AreEqual(3, a.Items.Count);
            Assert.AreEqual("two", a.Items[1].AsString());
            Assert.AreEqual("$[2]", a.Items[2].Path);
        }

        [Test]
        public void NumberArraysCanBeExtendedAndAreCopiedOut()
        {
            var source = new[] { 1.0, 2.0 };
            var a = JsonBuild.Array(source);
            source[0] = 99;
            var copy = a.AsDoubleArray();
            copy[1] = 99;
            CollectionAssert.AreEqual(new[] { 1.0, 2.0 }, a.AsDoubleArray());
            a.Add(3.0).Add("four");
            Assert.AreEqual(4, a.Items.Count);
            Assert.AreEqual(2.0, a.Items[1].AsDouble());
            Assert.AreEqual("$[3]", a.Items[3].Path);
            Assert.AreEqual("[1,2,3,\"four\"]", JsonWriter.Write(a, false));

            var parsed = Parse("[5, 6]");
            parsed.Add(7.0);
            CollectionAssert.AreEqual(new[] { 5.0, 6.0, 7.0 }, parsed.AsDoubleArray());
        }

        [Test]
        public void UnknownKeysAreIgnoredByTryGetConsumers()
        {
            // A newer writer added fields this reader does not know; the reader takes what it needs.
            var root = Parse("{\"format\": \"sfset\", \"version\": 3, \"futureField\": {\"deep\": [1, {\"x\": null}]},"
                             + " \"dofs\": [{\"name\": \"hip\", \"omega\": 1.5, \"extra\": \"?\"}]}");
            Assert.AreEqual(3, root.Get("version").AsInt());
            double omega = 0;
            string? comment = null;
            foreach (var dof in root.Get("dofs").Items)
            {
                if (dof.TryGet("omega", out var w)) omega = w.AsDouble();
                if (dof.TryGet("comment", out var c)) comment = c.AsString();
            }
            Assert.AreEqual(1.5, omega);
            Assert.That(comment, Is.Null);
            Assert.That(root.TryGet("missing", out var none), Is.False);
            Assert.That(none, Is.Null);
        }

        [Test]
        public void WrongKindErrorsSayWhatWasExpectedFoundAndWhere()
        {
            var root = Parse("{\"a\": [0, 1, {\"b\": true}], \"s\": \"text\", \"n\": null, \"o\": {}, \"arr\": [1, 2]}");
            var b = root.Get("a").Items[2].Get("b");
            AssertError(() => b.AsDouble(), "$.a[2].b", "expected a number but found true");
            AssertError(() => b.AsString(), "$.a[2].b", "expected a string but found true");
            AssertError(() => root.Get("s").AsBool(), "$.s", "expected true or false but found a string \"text\"");
            AssertError(() => root.Get("n").AsInt(), "$.n", "expected an integer but found null");
            AssertError(() => _ = root.Get("o").Items, "$.o", "expected an array but found an object");
            AssertError(() => _ = root.Get("arr").Properties, "$.arr", "expected an object but found an array of 2 items");
            AssertError(() => root.Get("arr").TryGet("x", out _), "$.arr", "expected an object");
            AssertError(() => root.Get("arr").Get("x"), "$.arr", "expected an object");
            AssertError(() => root.Get("s").AsDoubleArray(), "$.s", "expected an array of numbers but found a string");
            AssertError(() => root.Get("o").Set("x", 1.0).Add(1.0), "$.o", "cannot add an item: this is an object, not an array");
            AssertError(() => root.Get("arr").Set("x", 1.0), "$.arr", "cannot set a member: this is an array of 2 items, not an object");
        }

        [Test]
        public void MissingKeyNamesTheKeyAndTheObjectPath()
        {
            var root = Parse("{\"dofs\": [{\"omega\": 1},\n  {\"phase\": 2}]}");
            var e = AssertError(() => root.Get("dofs").Items[1].Get("omega"), "$.dofs[1]", "missing required key 'omega'");
            Assert.AreEqual("style.sfset.json:2:3: $.dofs[1]: missing required key 'omega'", e.Message);
        }

        [TestCase("3", 3)]
        [TestCase("-0", 0)]
        [TestCase("1e3", 1000)]
        [TestCase("-2147483648", int.MinValue)]
        [TestCase("2147483647", int.MaxValue)]
        public void AsIntAcceptsWholeNumbersInRange(string text, int expected)
        {
            Assert.AreEqual(expected, Parse(text).AsInt());
        }

        [TestCase("3.5", "the number 3.5")]
        [TestCase("2147483648", "the number 2147483648")]
        [TestCase("-1e10", "the number -10000000000")]
        [TestCase("1e-300", "the number 1E-300")]
        [TestCase("\"3\"", "a string \"3\"")]
        public void AsIntRejectsEverythingElse(string text, string found)
        {
            AssertError(() => Parse(text).AsInt(), "$", "expected an integer but found " + found);
        }

        [Test]
        public void MatricesAreReadAndCheckedRectangular()
        {
            var m = Parse("{\"m\": [[1, 2, 3], [4, 5, 6]], \"ragged\": [[1, 2], [3]], \"bad\": [[1, 2], [3, \"x\"]],"
                          + " \"flat\": [1, 2], \"empty\": []}");
            var rows = m.Get("m").AsDoubleMatrix();
            Assert.AreEqual(2, rows.Length);
            CollectionAssert.AreEqual(new[] { 4.0, 5.0, 6.0 }, rows[1]);
            Assert.AreEqual(0, m.Get("empty").AsDoubleMatrix().Length);
            AssertError(() => m.Get("ragged").AsDoubleMatrix(), "$.ragged[1]", "expected 2 numbers like the first row but found 1");
            AssertError(() => m.Get("bad").AsDoubleMatrix(), "$.bad[1][1]", "expected a number but found a string \"x\"");
            AssertError(() => m.Get("flat").AsDoubleMatrix(), "$.flat[0]", "expected a row (an array of numbers) but found the number 1");
        }

        [Test]
        public void BuiltMatricesRoundTrip()
        {
            var rows = new[] { new[] { 1.0, 2.0 }, new[] { 3.0, 4.5 } };
            var o = JsonBuild.NewObject().Set("m", rows);
            var back = Parse(JsonWriter.Write(o, true)).Get("m").AsDoubleMatrix();
            Assert.AreEqual(rows, back);
        }

        [Test]
        public void PathsQuoteKeysThatAreNotIdentifiers()
        {
            var root = Parse("{\"a b\": {\"x\\\"y\": [null]}, \"_ok9\": 1, \"9no\": 2}");
            Assert.AreEqual("$[\"a b\"][\"x\\\"y\"][0]", root.Get("a b").Get("x\"y").Items[0].Path);
            Assert.AreEqual("$._ok9", root.Get("_ok9").Path);
            Assert.AreEqual("$[\"9no\"]", root.Get("9no").Path);
        }

        [Test]
        public void BuiltValuesTakeThePathOfTheirFirstContainer()
        {
            var dof = JsonBuild.NewObject().Set("omega", "fast");
            var root = JsonBuild.NewObject().Set("dofs", JsonBuild.NewArray().Add(JsonBuild.NewObject()).Add(dof));
            var e = AssertError(() => dof.Get("omega").AsDouble(), "$.dofs[1].omega", "expected a number but found a string \"fast\"");
            Assert.AreEqual(0, e.Line);
            Assert.AreEqual("$.dofs[1].omega: expected a number but found a string \"fast\"", e.Message);
            Assert.AreEqual("$.dofs[1].omega", root.Get("dofs").Items[1].Get("omega").Path);
        }

        [Test]
        public void AValueCannotContainItself()
        {
            var a = JsonBuild.NewArray();
            var inner = JsonBuild.NewObject();
            a.Add(inner);
            Assert.Throws<ArgumentException>(() => a.Add(a));
            Assert.Throws<ArgumentException>(() => inner.Set("loop", a));
            Assert.Throws<ArgumentException>(() => inner.Set("self", inner));
        }

        [Test]
        public void CreateErrorLocatesConsumerChecks()
        {
            var root = Parse("{\n\"omega\": -1}");
            var omega = root.Get("omega");
            var e = omega.CreateError("omega must be positive");
            Assert.AreEqual("style.sfset.json:2:10: $.omega: omega must be positive", e.Message);
        }

        [Test]
        public void LongStringsAreShortenedInMessages()
        {
            var e = Assert.Throws<JsonException>(() => JsonBuild.From(new string('x', 1000)).AsDouble())!;
            Assert.That(e.Message.Length, Is.LessThan(120));
            StringAssert.Contains("...", e.Message);
        }

        static JsonException AssertError(TestDelegate action, string path, string problem)
        {
            var e = Assert.Throws<JsonException>(action)!;
            Assert.AreEqual(path, e.JsonPath, e.Message);
            StringAssert.Contains(problem, e.Problem);
            StringAssert.Contains(path + ": " + problem, e.Message);
            return e;
        }
    }
}

using MotionStyle.Authoring.Files;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    /// <summary>
    /// Optional objects of the wrong type (issue 25) were read as absent: the residual dropped, and "cycle": [] turned a
    /// phase-applied gait set into a CoTW one. Every wrong kind is refused with its JSON path; absent and null stay absent.
    /// </summary>
    public class SfSetOptionalObjectTests
    {
        // Our own JSON model (the Unity-compiled tests have no System.Text.Json): the sample with one member replaced.
        static string Edited(string key, string json)
        {
            JsonValue o = JsonReader.Parse(SfSetValidationTests.FullV1SampleText(), "sample.sfset");
            o.Set(key, JsonReader.Parse(json, "edit"));
            return JsonWriter.Write(o, false);
        }

        [TestCase("settings", "5", "a number")]
        [TestCase("movementResidual", "\"x\"", "a string")]
        [TestCase("omegaCurves", "[]", "an array")]
        [TestCase("cycle", "[]", "an array")]
        [TestCase("cycle", "true", "a boolean")]
        public void WrongKind_IsRefusedWithItsJsonPath(string key, string json, string found)
        {
            var e = Assert.Throws<JsonException>(() => SfSetJson.Read(Edited(key, json), "wrong.sfset"));
            Assert.AreEqual("$." + key, e!.JsonPath);
            StringAssert.StartsWith("wrong.sfset:", e.Message);
            StringAssert.Contains("found " + found, e.Message);
        }

        [Test]
        public void NullObjects_ReadAsAbsent_AndTheShippedObjectReads()
        {
            SecondaryFeatureSet asShipped = SfSetJson.Read(SfSetValidationTests.FullV1SampleText(), "sample.sfset");
            Assert.IsNotNull(asShipped.Cycle);
            Assert.IsNull(SfSetJson.Read(Edited("movementResidual", "null"), "null.sfset").Residual);
            Assert.IsNull(SfSetJson.Read(Edited("omegaCurves", "null"), "null.sfset").Omega);
        }
    }
}

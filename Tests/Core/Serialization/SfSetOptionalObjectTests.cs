using System.Text.Json.Nodes;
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
        static string Edited(string key, JsonNode? value)
        {
            JsonObject o = JsonNode.Parse(SfSetValidationTests.FullV1SampleText())!.AsObject();
            o[key] = value;
            return o.ToJsonString();
        }

        [TestCase("settings", "5", "a number")]
        [TestCase("movementResidual", "\"x\"", "a string")]
        [TestCase("omegaCurves", "[]", "an array")]
        [TestCase("cycle", "[]", "an array")]
        [TestCase("cycle", "true", "a boolean")]
        public void WrongKind_IsRefusedWithItsJsonPath(string key, string json, string found)
        {
            var e = Assert.Throws<JsonException>(() => SfSetJson.Read(Edited(key, JsonNode.Parse(json)), "wrong.sfset"));
            Assert.AreEqual("$." + key, e!.JsonPath);
            StringAssert.StartsWith("wrong.sfset:", e.Message);
            StringAssert.Contains("found " + found, e.Message);
        }

        [Test]
        public void NullOrAbsentResidual_ReadsAsAbsent_AndTheShippedObjectReads()
        {
            SecondaryFeatureSet asShipped = SfSetJson.Read(SfSetValidationTests.FullV1SampleText(), "sample.sfset");
            Assert.IsNotNull(asShipped.Cycle);
            SecondaryFeatureSet withNull = SfSetJson.Read(Edited("movementResidual", null), "null.sfset");
            Assert.IsNull(withNull.Residual);
            JsonObject o = JsonNode.Parse(SfSetValidationTests.FullV1SampleText())!.AsObject();
            o.Remove("omegaCurves");
            Assert.IsNull(SfSetJson.Read(o.ToJsonString(), "absent.sfset").Omega);
        }
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    /// <summary>
    /// The optional <c>movementResidual</c> field (issue 12): older files without it load, a set with it round-trips
    /// exactly, and every inconsistency is a typed error naming the file and the JSON path.
    /// </summary>
    public class MovementResidualJsonTests
    {
        static string? _sample;
        // The full-size (version 1) feminine sample: per-frame data and warp kept, so a case can drop the cycle form and
        // still be a valid non-gait set; it predates the residual field.
        static string SampleText => _sample ??= SfSetValidationTests.FullV1SampleText();

        /// <summary>The shipped gait set with a residual on DOFs 3 and 7: 0.25 sin over its frames, rounded as extraction rounds.</summary>
        static SecondaryFeatureSet WithResidual()
        {
            SecondaryFeatureSet set = SfSetJson.Read(SampleText, "sample.sfset");
            var values = new double[set.Source.FrameCount][];
            for (int f = 0; f < values.Length; f++)
                values[f] = new[] { MovementResidual.Round(0.25 * Math.Sin(f * 0.7)), MovementResidual.Round(-0.125 * Math.Cos(f * 0.3)) };
            set.Residual = new MovementResidual { Dofs = new[] { 3, 7 }, Values = values };
            return set;
        }

        [Test]
        public void FileWithoutTheField_Loads_WithNoResidual()
        {
            StringAssert.DoesNotContain("movementResidual", SampleText, "the version-1 sample predates the field");
            Assert.IsNull(SfSetJson.Read(SampleText, "old.sfset").Residual);
        }

        [Test]
        public void Residual_RoundTripsExactly()
        {
            SecondaryFeatureSet set = WithResidual();
            string text = SfSetJson.Write(set);
            SecondaryFeatureSet back = SfSetJson.Read(text, "residual.sfset");
            Assert.IsNotNull(back.Residual);
            CollectionAssert.AreEqual(set.Residual!.Dofs, back.Residual!.Dofs);
            Assert.AreEqual(set.Residual.FrameCount, back.Residual.FrameCount);
            for (int f = 0; f < set.Residual.FrameCount; f++) CollectionAssert.AreEqual(set.Residual.Values[f], back.Residual.Values[f]);
            Assert.AreEqual(text, SfSetJson.Write(back), "read and written again: the same text");
        }

        [Test]
        public void Rounding_IsToTheResolution()
        {
            Assert.AreEqual(0.123, MovementResidual.Round(0.12345), 1e-12);
            Assert.AreEqual(-4.0, MovementResidual.Round(-3.9996), 1e-12);
        }

        public static IEnumerable<TestCaseData> Hostile()
        {
            TestCaseData C(string name, string path, Action<SecondaryFeatureSet> edit) => new TestCaseData(edit, path).SetName("Residual_" + name);
            yield return C("DofIndexOutOfRange", "$.movementResidual.dofs[1]", s => s.Residual!.Dofs[1] = 10000);
            yield return C("DofIndexNegative", "$.movementResidual.dofs[0]", s => s.Residual!.Dofs[0] = -1);
            yield return C("DofsNotIncreasing", "$.movementResidual.dofs[1]", s => s.Residual!.Dofs[1] = 3);
            yield return C("RowTooShort", "$.movementResidual.values[2]", s => s.Residual!.Values[2] = new[] { 0.5 });
            yield return C("ValueHuge", "$.movementResidual.values[4][1]", s => s.Residual!.Values[4][1] = 1e300);
            yield return C("OneFrame", "$.movementResidual.values", s => s.Residual!.Values = new[] { new[] { 0.0, 0.0 } });
            yield return C("WithoutCycleForm", "$.movementResidual", s =>
            {
                s.Cycle = null;
                // A set without a cycle form is applied through its warp, which must then run forward.
                for (int f = 0; f < s.Neutral.WarpPath.Length; f++) s.Neutral.WarpPath[f] = f * (s.Neutral.FrameCount - 1.0) / (s.Neutral.WarpPath.Length - 1);
            });
        }

        [TestCaseSource(nameof(Hostile))]
        public void Inconsistent_IsTypedErrorNamingFileAndJsonPath(Action<SecondaryFeatureSet> edit, string path)
        {
            SecondaryFeatureSet set = WithResidual();
            edit(set);
            string text = SfSetJson.Write(set);
            var e = Assert.Throws<JsonException>(() => SfSetJson.Read(text, "hostile.sfset"))!;
            Assert.AreEqual(path, e.JsonPath, e.Message);
            StringAssert.StartsWith("hostile.sfset:", e.Message);
            // The Unity asset's entry point (no document) names the same path.
            var c = Assert.Throws<JsonException>(() => SfSetValidation.Check(set, "Assets/Moods/Shiver.asset"))!;
            Assert.AreEqual(path, c.JsonPath, c.Message);
        }
    }
}

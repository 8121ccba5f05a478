#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    /// <summary>
    /// Every SF-set field out of its physical range is refused when the set is read, with a typed error naming the file
    /// and the field's JSON path; edge values that are valid still load.
    /// </summary>
    public class SfSetValidationTests
    {
        static string? _sample;

        /// <summary>
        /// A full-size gait set (phase-aligned, with cycle form, per-frame features, neutral signals and warp): the
        /// feminine sample as shipped before sets were written compact (format version 1), kept gzipped.
        /// </summary>
        static string SampleText => _sample ??= FullV1SampleText();

        /// <summary>The text of Tests/Core/Serialization/Data/walk_feminine_v1.sfset.json.gz.</summary>
        public static string FullV1SampleText()
        {
            string path = Path.Combine(TestData.PackageRoot, "Tests", "Core", "Serialization", "Data", "walk_feminine_v1.sfset.json.gz");
            using var gz = new System.IO.Compression.GZipStream(File.OpenRead(path), System.IO.Compression.CompressionMode.Decompress);
            using var reader = new StreamReader(gz, Encoding.UTF8);
            return reader.ReadToEnd();
        }

        static SecondaryFeatureSet Sample() => SfSetJson.Read(SampleText, "sample.sfset.json");

        /// <summary>Named hostile edits: what the fuzzing found accepted, and one of every other range.</summary>
        public static IEnumerable<TestCaseData> OutOfRange()
        {
            TestCaseData C(string name, string path, Action<SecondaryFeatureSet> edit) => new TestCaseData(edit, path).SetName("OutOfRange_" + name);
            yield return C("FpsTiny", "$.fps", s => s.Source.FrameRate = 1e-6);
            yield return C("FpsDenormal", "$.fps", s => s.Source.FrameRate = 5e-324);
            yield return C("FpsHuge", "$.fps", s => s.Source.FrameRate = 1e9);
            yield return C("TemporalHuge", "$.temporal", s => s.Temporal.Ratio = 1e300);
            yield return C("TemporalZero", "$.temporal", s => s.Temporal.Ratio = 0);
            yield return C("TemporalLengthTiny", "$.temporalLength", s => s.Temporal.LengthRatio = 1e-300);
            yield return C("TemporalCycleNegative", "$.temporalCycle", s => s.Temporal.CycleRatio = -1);
            yield return C("SpeedRatioZero", "$.speedRatio", s => s.Temporal.SpeedRatio = 0);
            yield return C("SpeedRatioNegative", "$.speedRatio", s => s.Temporal.SpeedRatio = -1);
            yield return C("SpeedRatioTiny", "$.speedRatio", s => s.Temporal.SpeedRatio = 1e-300);
            yield return C("MovementHuge", "$.movement[5][3]", s => s.Timeline.Movement[5][3] = 1e300);
            yield return C("PostureRotationOverThreeTurns", "$.posture[0][0]", s => s.Timeline.Posture[0][0] = 1100);
            yield return C("PostureAverageHuge", "$.postureAverage[2]", s => s.Timeline.PostureAverage[2] = -1e12);
            yield return C("ReferenceZero", "$.skeleton.reference[1]", s => s.Skeleton.Reference[1] = new double[] { 0, 0, 0, 0 });
            yield return C("ReferenceHuge", "$.skeleton.reference[1][0]", s => s.Skeleton.Reference[1] = new double[] { 1e300, 0, 0, 0 });
            yield return C("ReferenceNotUnit", "$.skeleton.reference[2]", s => s.Skeleton.Reference[2] = new double[] { 0.9, 0, 0, 0 });
            yield return C("DofNameDuplicated", "$.dofs[5].name", s => s.Dofs[5] = new DofFeature(s.Dofs[4].Name, s.Dofs[5].Weight, s.Dofs[5].Omega));
            yield return C("DofWeightNegative", "$.dofs[2].weight", s => s.Dofs[2] = new DofFeature(s.Dofs[2].Name, -3, s.Dofs[2].Omega));
            yield return C("DofOmegaAboveFps", "$.dofs[2].omega", s => s.Dofs[2] = new DofFeature(s.Dofs[2].Name, s.Dofs[2].Weight, 1e9));
            yield return C("RotationModeContradictsDofs", "$.dofs[0].name", s => s.Skeleton.RotationMode = RotationMode.Euler);
            yield return C("WarpFarBeforeTheNeutral", "$.warpPath[10]", s => s.Neutral.WarpPath[10] = -1e6);
            // An empty warp is the compact form of a phase-aligned set; one of the wrong length is not.
            yield return C("WarpTooShort", "$.warpPath", s => s.Neutral.WarpPath = new double[5]);
            yield return C("WarpMissingOnCotwSet", "$.warpPath", s => { s.Settings.Alignment = AlignmentMode.Cotw; s.Neutral.WarpPath = Array.Empty<double>(); });
            yield return C("MovementMissingOnCotwSet", "$.movement", s => { s.Settings.Alignment = AlignmentMode.Cotw; s.Timeline.Movement = Array.Empty<double[]>(); });
            yield return C("PostureMissingWithoutCycle", "$.posture", s => { s.Cycle = null; s.Timeline.Posture = Array.Empty<double[]>(); });
            yield return C("MovementPartlyThere", "$.movement", s => s.Timeline.Movement = new[] { s.Timeline.Movement[0] });
            yield return C("WarpBackwardsOnCotwSet", "$.warpPath[8]", s => s.Settings.Alignment = AlignmentMode.Cotw);
            yield return C("CyclePeriodZero", "$.cycle.stylePeriodSeconds", s => s.Cycle!.StylePeriodSeconds = 0);
            yield return C("CycleMovementHuge", "$.cycle.movement[3][1]", s => s.Cycle!.Movement[3][1] = 1e200);
            yield return C("SimilarityOutsideG", "$.similarity[0].score", s => s.Neutral.Similarity[0] = new NeutralScore(s.Neutral.Similarity[0].Neutral, 1e10));
            yield return C("JointDuplicated", "$.skeleton.joints[3]", s => s.Skeleton.Joints[3] = s.Skeleton.Joints[2]);
            yield return C("JointNameEndsInBrace", "$.skeleton.joints[3]", s => s.Skeleton.Joints[3] += "{");
            yield return C("ParentAfterChild", "$.skeleton.parents[2]", s => s.Skeleton.Parents[2] = 40);
            yield return C("ChannelUnknown", "$.skeleton.channels[1][0]", s => s.Skeleton.Channels[1][0] = "Wrotation");
            yield return C("OffsetHuge", "$.skeleton.offsets[1][0]", s => s.Skeleton.Offsets[1][0] = 1e200);
            yield return C("MotionRootNotAJoint", "$.skeleton.motionRoot", s => s.Skeleton.MotionRoot = "Nobody");
            yield return C("NeutralSignalHuge", "$.neutralSignals[4][0]", s => s.Neutral.Signals[4][0] = 1e300);
            yield return C("NoCycleAndNoNeutral", "$.neutralSignals", s => { s.Cycle = null; s.Neutral.Signals = Array.Empty<double[]>(); s.Neutral.FrameCount = 0; });
            yield return C("PostureSmoothingZero", "$.settings.postureSmoothing", s => s.Settings.PostureSmoothing = 0);
        }

        [TestCaseSource(nameof(OutOfRange))]
        public void FieldOutOfRange_IsTypedErrorNamingFileAndJsonPath(Action<SecondaryFeatureSet> edit, string path)
        {
            SecondaryFeatureSet set = Sample();
            edit(set);
            string text = SfSetWriter.Write(set);
            var e = Assert.Throws<JsonException>(() => SfSetJson.Read(text, "hostile.sfset.json"))!;
            Assert.AreEqual(path, e.JsonPath, e.Message);
            StringAssert.StartsWith("hostile.sfset.json:", e.Message);
            Assert.Greater(e.Line, 0, "a set read from text is located by line: " + e.Message);
            Assert.IsFalse(e.Message.Contains("\n"), "one line");
            Assert.LessOrEqual(e.Message.Length, ErrorText.MaxMessageLength);
        }

        [TestCaseSource(nameof(OutOfRange))]
        public void FieldOutOfRange_InASetBuiltInCode_NamesTheSameJsonPath(Action<SecondaryFeatureSet> edit, string path)
        {
            // The entry point the Unity asset and importer use: no document, the same path.
            SecondaryFeatureSet set = Sample();
            edit(set);
            var e = Assert.Throws<JsonException>(() => SfSetValidation.Check(set, "Assets/Moods/Sad.asset"))!;
            Assert.AreEqual(path, e.JsonPath);
            StringAssert.StartsWith("Assets/Moods/Sad.asset: " + path, e.Message);
        }

        public static IEnumerable<TestCaseData> Missing()
        {
            TestCaseData C(string name, string path, Action<SecondaryFeatureSet> edit) => new TestCaseData(edit, path).SetName("Missing_" + name);
            yield return C("Dof", "$.dofs", s => s.Dofs[3] = null!);
            yield return C("MovementRow", "$.movement[2]", s => s.Timeline.Movement[2] = null!);
            yield return C("Skeleton", "$.skeleton", s => s.Skeleton = null!);
            yield return C("ChannelName", "$.skeleton.channels[1][0]", s => s.Skeleton.Channels[1][0] = null!);
            yield return C("ReferenceRow", "$.skeleton.reference[0]", s => s.Skeleton.Reference[0] = null!);
            yield return C("CycleMovement", "$.cycle.movement", s => s.Cycle!.Movement = null!);
        }

        [TestCaseSource(nameof(Missing))]
        public void NullInASetBuiltInCode_IsNamedNotCrashed(Action<SecondaryFeatureSet> edit, string path)
        {
            SecondaryFeatureSet set = Sample();
            edit(set);
            var e = Assert.Throws<JsonException>(() => SfSetValidation.Check(set, "Assets/Moods/Sad.asset"))!;
            Assert.AreEqual(path, e.JsonPath, e.Message);
        }

        [Test]
        public void CompactGaitSet_WithoutPerFrameData_LoadsAsVersion2()
        {
            SecondaryFeatureSet full = Sample();
            Assert.AreEqual(1, full.Version, "the fixture is a version-1 file");
            string text = SfSetWriter.Write(full, SfSetWriteOptions.Compact);
            StringAssert.Contains("\"version\": 2,", text);
            foreach (string key in new[] { "\"movement\"", "\"posture\"", "\"warpPath\"", "\"neutralSignals\"", "\"omegaCurves\"" })
                Assert.AreEqual(-1, text.IndexOf("\n  " + key, StringComparison.Ordinal), key + " is left out at the top level");
            SecondaryFeatureSet back = SfSetJson.Read(text, "compact.sfset");
            Assert.AreEqual(2, back.Version);
            Assert.AreEqual(0, back.Timeline.Movement.Length + back.Timeline.Posture.Length + back.Neutral.WarpPath.Length + back.Neutral.Signals.Length);
            Assert.IsNull(back.Omega);
            Assert.AreEqual(full.Source.FrameCount, back.Source.FrameCount);
            Assert.AreEqual(full.Temporal.Ratio, back.Temporal.Ratio, 0.0, "scalars keep double precision");
            Assert.AreEqual(full.Temporal.SpeedRatio!.Value, back.Temporal.SpeedRatio!.Value, 0.0);
            // Float32 matrices: each value within half a float spacing (2^-24 relative) of the double.
            Assert.AreEqual((float)full.Cycle!.Posture[3][2], (float)back.Cycle!.Posture[3][2], 0f);
            Assert.AreEqual(full.Cycle.Movement[17][5], back.Cycle.Movement[17][5], Math.Abs(full.Cycle.Movement[17][5]) * 6e-8);
            Assert.AreEqual(text, SfSetWriter.Write(back, SfSetWriteOptions.Compact), "compact text is stable: write(read(x)) == x");
            Assert.AreEqual(text, SfSetWriter.Write(back), "and a full write of a compact set writes the same fields and digits");
        }

        [Test]
        public void EveryDofAtWeightZero_StillLoads()
        {
            SecondaryFeatureSet set = Sample();
            for (int d = 0; d < set.DofCount; d++) set.Dofs[d] = new DofFeature(set.Dofs[d].Name, 0, set.Dofs[d].Omega);
            SecondaryFeatureSet back = SfSetJson.Read(SfSetWriter.Write(set), "weightless.sfset.json");
            Assert.AreEqual(0.0, back.Dofs[7].Weight, 0.0);
        }

        [TestCase(1.0, TestName = "EdgeValues_RatiosAtOne")]
        [TestCase(SfSetValidation.MaxSpeedRatio, TestName = "EdgeValues_RatiosAtTheLimit")]
        [TestCase(1 / SfSetValidation.MaxSpeedRatio, TestName = "EdgeValues_RatiosAtTheLowerLimit")]
        public void RatiosInsideTheRange_Load(double ratio)
        {
            SecondaryFeatureSet set = Sample();
            set.Temporal.Ratio = ratio; set.Temporal.CycleRatio = ratio; set.Temporal.SpeedRatio = ratio;
            Assert.AreEqual(ratio, SfSetJson.Read(SfSetWriter.Write(set), "ratio.sfset.json").Temporal.SpeedRatio!.Value, 0.0);
        }

        [Test]
        public void Utf16FileWithByteOrderMark_Loads()
        {
            string path = Path.Combine(Path.GetTempPath(), "ms-utf16-" + Guid.NewGuid().ToString("N") + ".sfset.json");
            try
            {
                File.WriteAllText(path, SampleText, new UnicodeEncoding(false, true));
                Assert.AreEqual(Sample().DofCount, SfSetJson.ReadFile(path).DofCount);
            }
            finally { File.Delete(path); }
        }

        [Test]
        public void UnknownFields_AreTolerated()
        {
            string text = SampleText.Replace("\"fps\":", "\"futureField\": {\"x\": [1e300]}, \"fps\":");
            Assert.AreEqual(60.0, SfSetJson.Read(text, "future.sfset.json").Source.FrameRate, 0.0);
        }

        [Test]
        public void Folder_IsRefusedNamingIt()
        {
            string dir = Path.GetTempPath();
            var e = Assert.Throws<JsonException>(() => SfSetJson.ReadFile(dir))!;
            StringAssert.Contains("is a folder", e.Message);
            StringAssert.StartsWith(dir, e.Message);
        }
    }
}

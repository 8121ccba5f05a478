#nullable enable
using System;
using System.IO;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    /// <summary>
    /// The set's modes are enums in code and the words older files hold on disk: every value has its word, the words are
    /// the ones sets were written with before the enums existed, and a word no mode has is refused naming its JSON path.
    /// </summary>
    public class ModeWordsTests
    {
        static void AssertWords<T>(ModeWords<T> words, params (T Value, string Word)[] legacy) where T : struct, Enum
        {
            Assert.AreEqual(Enum.GetValues(typeof(T)).Length, words.Words.Length, $"every {typeof(T).Name} value has one word");
            foreach (var (value, word) in legacy)
            {
                Assert.AreEqual(word, words.Word(value), $"{typeof(T).Name}.{value} is written as older files hold it");
                Assert.IsTrue(words.TryParse(word, StringComparison.Ordinal, out T back));
                Assert.AreEqual(value, back);
            }
        }

        [Test]
        public void EveryMode_HasTheWordSetsWereWrittenWith()
        {
            AssertWords(SetModeWords.Omega, (OmegaMode.PerDof, "perDof"), (OmegaMode.Sequence, "sequence"));
            AssertWords(SetModeWords.CueFit, (CueFit.LeastSquares, "leastSquares"), (CueFit.Interpolating, "interpolating"));
            AssertWords(SetModeWords.NeutralSearch, (NeutralSearch.Screened, "screened"), (NeutralSearch.Exhaustive, "exhaustive"));
            AssertWords(SetModeWords.Alignment, (AlignmentMode.Auto, "auto"), (AlignmentMode.Phase, "phase"), (AlignmentMode.Cotw, "cotw"));
            AssertWords(SetModeWords.Temporal, (TemporalRatio.Cycle, "cycle"), (TemporalRatio.Length, "length"));
            AssertWords(SetModeWords.Rotation, (RotationMode.LogMap, "logMap"), (RotationMode.Euler, "euler"));
        }

        [Test]
        public void AFileMatchesExactly_ACommandLineInAnyCase()
        {
            Assert.IsFalse(SetModeWords.Omega.TryParse("perdof", StringComparison.Ordinal, out _), "files hold the exact word");
            Assert.IsTrue(SetModeWords.Omega.TryParse("PERDOF", StringComparison.OrdinalIgnoreCase, out OmegaMode mode));
            Assert.AreEqual(OmegaMode.PerDof, mode);
            Assert.AreEqual(AlignmentMode.Phase, SetModeWords.Alignment.ParseOr("Phase?", AlignmentMode.Phase), "an asset's unknown word reads as the default");
            Assert.AreEqual(AlignmentMode.Cotw, SetModeWords.Alignment.ParseOr("cotw", AlignmentMode.Phase));
        }

        [Test]
        public void TheVersion1Sample_ReadsItsWordsAsModes()
        {
            SecondaryFeatureSet set = SfSetJson.Read(SfSetValidationTests.FullV1SampleText(), "walk_feminine_v1.sfset.json");
            Assert.AreEqual(OmegaMode.PerDof, set.Settings.OmegaMode);
            Assert.AreEqual(CueFit.LeastSquares, set.Settings.CueFit);
            Assert.AreEqual(NeutralSearch.Screened, set.Settings.NeutralSearch);
            Assert.AreEqual(AlignmentMode.Phase, set.Settings.Alignment);
            Assert.AreEqual(TemporalRatio.Cycle, set.Temporal.RatioSource);
            Assert.AreEqual(RotationMode.LogMap, set.Skeleton.RotationMode);
        }

        [TestCase("elderly")]
        [TestCase("feminine")]
        public void TheShippedSets_AreWrittenBackByteForByte(string style)
        {
            string path = Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", $"walk_{style}.sfset");
            string text = File.ReadAllText(path);
            Assert.AreEqual(text, SfSetJson.Write(SfSetJson.Read(text, path), SfSetWriteOptions.Compact));
        }

        [Test]
        public void SettingsWrittenBeforeAFieldExisted_ReadAsThatTimesDefault()
        {
            string text = SfSetValidationTests.FullV1SampleText();
            string withoutSearch = text.Replace(",\n    \"neutralSearch\": \"screened\"", "");
            Assert.AreNotEqual(text, withoutSearch, "the sample's settings end with neutralSearch");
            Assert.AreEqual(NeutralSearch.Exhaustive, SfSetJson.Read(withoutSearch, "old.sfset").Settings.NeutralSearch,
                "sets written before the screened search existed searched exhaustively");
        }

        [TestCase("\"alignment\": \"phase\"", "\"alignment\": \"Phase\"", "$.settings.alignment", "alignment 'Phase' is not 'auto', 'phase' or 'cotw'")]
        [TestCase("\"omegaMode\": \"perDof\"", "\"omegaMode\": \"perdof\"", "$.settings.omegaMode", "omegaMode 'perdof' is not 'perDof' or 'sequence'")]
        [TestCase("\"temporalSource\": \"cycle\"", "\"temporalSource\": \"cycles\"", "$.temporalSource", "temporalSource 'cycles' is not 'cycle' or 'length'")]
        [TestCase("\"rotationMode\": \"logMap\"", "\"rotationMode\": \"quat\"", "$.skeleton.rotationMode", "rotationMode 'quat' is not 'logMap' or 'euler'")]
        public void AWordNoModeHas_IsRefusedNamingItsPath(string word, string replacement, string path, string message)
        {
            string text = SfSetValidationTests.FullV1SampleText();
            Assert.That(text, Does.Contain(word));
            var e = Assert.Throws<JsonException>(() => SfSetJson.Read(text.Replace(word, replacement), "bad.sfset"));
            Assert.AreEqual(path, e!.JsonPath);
            StringAssert.Contains(message, e.Message);
            StringAssert.Contains("bad.sfset", e.Message);
        }
    }
}

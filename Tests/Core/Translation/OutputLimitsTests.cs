using System;
using System.IO;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Translation
{
    /// <summary>
    /// The output bound of a translation (<see cref="OutputLimits"/>): ratio^weight outside 1/20..20 is refused before
    /// anything is played, an output past the frame limit too, and a set analysed at 1000 Hz costs what its output does.
    /// </summary>
    public class OutputLimitsTests
    {
        static SecondaryFeatureSet Elderly() =>
            SfSetJson.ReadFile(Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly.sfset"));

        static MotionClip Target() => BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_003.bvh"));

        // Speed ratio 0.25 (valid: inside 1/20..20) at weight 3 is 1/64: before the bound, a 17,857-frame result (64x the
        // 279-frame target, 210 MB); at weight 5, 1/1024, 285,697 frames and 3.5 GB, past 4e6 an int overflow.
        [TestCase(3.0)]
        [TestCase(5.0)]
        [TestCase(10.0)]
        public void SlowSetAtHighWeight_IsRefusedBeforePlaying_NamingTheClip(double weight)
        {
            SecondaryFeatureSet set = Elderly();
            set.Temporal.SpeedRatio = 0.25;
            var e = Assert.Throws<MotionDataException>(() => StyleTranslator.Apply(set, Target(), new TranslationOptions { Weight = weight }));
            StringAssert.Contains("dataset-2_walk_normal_003", e!.Message);
            StringAssert.Contains("1/20..20", e.Message);
            Assert.Throws<MotionDataException>(() => StyleTranslator.ApplyRuntime(new[] { new WeightedFeatureSet(set, 1) }, Target(), new TranslationOptions { Weight = weight }, 60));
        }

        [Test]
        public void SlowSetInsideTheRange_StillApplies_AtItsFullLength()
        {
            // 0.25^2 = 1/16: inside the range, 16 times the target's 279 frames (+ 1).
            SecondaryFeatureSet set = Elderly();
            set.Temporal.SpeedRatio = 0.25;
            TranslationResult r = StyleTranslator.Apply(set, Target(), new TranslationOptions { Weight = 2, FootCorrection = false });
            Assert.AreEqual(16.0, r.TimeScale, 1e-9);
            Assert.AreEqual(279 * 16 + 1, r.Clip.FrameCount);
        }

        [Test]
        public void OutputPastTheFrameLimit_IsRefused_AndTheCountDoesNotOverflow()
        {
            // A timeline model over 200,000 target frames at 30 Hz stretched 2x: 400,000 output frames at 30 Hz, over 250,000.
            StyleApplication model = StyleApplication.ForTimeline(2.0, new[] { 0.0, 199_999.0 }, 200_000, 30);
            var e = Assert.Throws<MotionDataException>(() => OutputLimits.Frames(model, new[] { 1f }, 1, 30, "long"));
            StringAssert.Contains("399999 frames", e!.Message.Replace(",", ""));
            StringAssert.Contains("at most 250000", e.Message);
            // At 1000 Hz (the highest output rate) the count is 1.3e7, past nothing an int holds badly, and refused the same way.
            Assert.Throws<MotionDataException>(() => OutputLimits.Frames(model, new[] { 1f }, 1, 1000, "long"));
            // Inside: 1.5x over 100,000 frames is 149,999.5 -> 150,000 + 1.
            StyleApplication shorter = StyleApplication.ForTimeline(1.5, new[] { 0.0, 99_999.0 }, 100_000, 30);
            Assert.AreEqual(150_000, OutputLimits.Frames(shorter, new[] { 1f }, 1, 30, "shorter"));
        }

        [Test]
        public void SetAnalysedAt1000Hz_AllocatesAboutWhatTheSameSetAt60HzDoes()
        {
            // The same set claiming 1000 Hz (valid: 1..1000) on a 30 Hz target, 9 times slower (2,526 output frames): before,
            // the model was stepped and decoded at 1000 Hz and resampled to 30 (236 MB peak RSS against 71 MB at 60 Hz); now
            // it is stepped at the output rate. The bind still samples the 279-frame target at the set's rate (its CoTW map
            // needs it), a cost of the target's length, not the output's: hence 1.5x rather than 1x.
            SecondaryFeatureSet at60 = Elderly(), at1000 = Elderly();
            at60.Temporal.SpeedRatio = at1000.Temporal.SpeedRatio = 0.1105;
            at1000.Source.FrameRate = 1000;
            MotionClip target = Target();
            var options = new TranslationOptions { FootCorrection = false };
            StyleTranslator.Apply(at60, target, options); // warm
            long a60 = Allocated(() => StyleTranslator.Apply(at60, target, options));
            long a1000 = Allocated(() => StyleTranslator.Apply(at1000, target, options));
            TestContext.WriteLine($"allocated: 60 Hz set {a60 / 1048576.0:F1} MiB, 1000 Hz set {a1000 / 1048576.0:F1} MiB");
            Assert.Less(a1000, 1.5 * a60);
        }

        static long Allocated(Action action)
        {
            long before = GC.GetAllocatedBytesForCurrentThread();
            action();
            return GC.GetAllocatedBytesForCurrentThread() - before;
        }
    }
}

using System;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// Extraction's memory grows with the clip (about 9 KB per analysis frame at its peak): a valid 10^5-frame clip took
    /// 2 GB (issue 25). Clips over <see cref="FeatureExtractor.MaxAnalysisFrames"/> at the analysis rate are refused,
    /// naming the clip, before anything is encoded.
    /// </summary>
    public class ExtractionLengthTests
    {
        static DofMatrix Walk(int frames, double rate) =>
            new DofMatrix(new[] { "Hips.rx", "Hips.ry" }, new[] { 1.0, 1.0 }, rate,
                new[] { Enumerable.Range(0, frames).Select(f => 10 * Math.Sin(f / 7.0)).ToArray(), Enumerable.Range(0, frames).Select(f => 5 * Math.Cos(f / 5.0)).ToArray() });

        [TestCase(30.0, 18_001)]   // 600 s at 30 Hz: 36,001 frames at 60 Hz
        [TestCase(60.0, 36_002)]
        public void ClipOverTheLimit_IsRefusedNamingIt(double rate, int frames)
        {
            var e = Assert.Throws<MotionDataException>(() =>
                FeatureExtractor.Extract(Walk(frames, rate), new[] { Walk(100, rate) }, new ExtractionOptions(), "long take", new[] { "neutral" }));
            StringAssert.Contains("Clip 'long take'", e!.Message);
            StringAssert.Contains("at most 36000", e.Message);
            var n = Assert.Throws<MotionDataException>(() =>
                FeatureExtractor.Extract(Walk(100, rate), new[] { Walk(frames, rate) }, new ExtractionOptions(), "style", new[] { "long neutral" }));
            StringAssert.Contains("Clip 'long neutral'", n!.Message);
        }

        [Test]
        public void TheLimit_FollowsTheAnalysisRate()
        {
            // 300 s: 18,001 frames at 60 Hz (inside), 36,001 at 120 Hz (over).
            Assert.DoesNotThrow(() => FeatureExtractor.CheckLength("take", 300, 60));
            Assert.Throws<MotionDataException>(() => FeatureExtractor.CheckLength("take", 300, 120));
            Assert.DoesNotThrow(() => FeatureExtractor.CheckLength("take", 599.99, 60));
        }
    }
}

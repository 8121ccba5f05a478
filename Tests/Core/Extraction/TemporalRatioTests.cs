using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// Eq. 14 (the take-length ratio) against the cycle-period ratio, on a real neutral walk stretched by a known factor and
    /// then cut short, so the two ratios differ by a known amount.
    /// </summary>
    public class TemporalRatioTests
    {
        const double Stretch = 1.25;
        // Resampled to rate x Stretch and relabelled at the original rate: every step takes exactly Stretch times as long.
        // Cut to 70 % of its frames, the take is shorter than Stretch x the neutral, and the cadence is unchanged.
        const double KeptShare = 0.7;
        // The cycle ratio of a stretched clip is found from detected swing peaks (frame-quantised, 30 fps): 2 % covers it.
        const double CycleTolerance = 0.02 * Stretch;

        static (MotionClip style, MotionClip neutral) Build()
        {
            MotionClip neutral = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh"));
            MotionClip slow = ClipResampling.Resample(neutral, neutral.FrameRate * Stretch);
            int kept = (int)Math.Round(slow.FrameCount * KeptShare);
            var values = new double[kept * slow.ChannelCount];
            Array.Copy(slow.Values, values, values.Length);
            return (new MotionClip("stretched", slow.Skeleton, neutral.FrameRate, kept, values), neutral);
        }

        [Test]
        public void LengthMode_IsEq14_TheTakeLengthRatio()
        {
            var (style, neutral) = Build();
            double expected = style.DurationSeconds / neutral.DurationSeconds; // (m_Y - 1) / (m_N - 1), same rate
            SecondaryFeatureSet set = FeatureExtractor.Extract(style, new[] { neutral }, new ExtractionOptions { Temporal = TemporalRatio.Length }).Set;
            Assert.AreEqual(expected, set.Temporal.Ratio, 1e-12, "Eq. 14, exactly");
            Assert.AreEqual(TemporalRatio.Length, set.Temporal.RatioSource);
            Assert.That(set.Temporal.CycleRatio, Is.Not.Null, "both are gaits: the cycle ratio is still measured");
            Assert.AreEqual(Stretch, set.Temporal.CycleRatio!.Value, CycleTolerance, "the cadence ratio is the stretch");
            Assert.That(Math.Abs(set.Temporal.Ratio - set.Temporal.CycleRatio.Value), Is.GreaterThan(0.2), "the cut take's Eq. 14 differs from its cadence ratio");
        }

        [Test]
        public void CycleMode_IsTheCadenceRatio_AndTheDefault()
        {
            var (style, neutral) = Build();
            SecondaryFeatureSet set = FeatureExtractor.Extract(style, new[] { neutral }).Set;
            Assert.AreEqual(TemporalRatio.Cycle, set.Temporal.RatioSource);
            Assert.AreEqual(Stretch, set.Temporal.Ratio, CycleTolerance);
            Assert.AreEqual(style.DurationSeconds / neutral.DurationSeconds, set.Temporal.LengthRatio, 1e-12, "Eq. 14 is kept beside");
        }
    }
}

using System;
using System.Linq;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Translation
{
    /// <summary>
    /// The translator's CoTW path (the paper's translation: the style's timeline mapped through its warp and a CoTW of
    /// the target onto the set's neutral) on a known answer, in the paper's Euler DOFs.
    /// </summary>
    public class CotwTranslationTests
    {
        const string Channel = "UpperArm_L.Zrotation";
        const double OffsetDeg = 10;

        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        // Euler mode writes unwrapped angles: a channel may come back a whole turn from the input, the same rotation.
        static double Wrapped(double degrees) => degrees - 360 * Math.Round(degrees / 360);

        [Test]
        public void CotwPath_AddsAKnownChannelOffset_AndKeepsTheTiming()
        {
            // The style is neutral take 001 with +10 degrees on one shoulder channel; extracted by CoTW against takes 001
            // and 002 and applied back onto take 001 by CoTW, the output is take 001 with that channel raised by the
            // offset: same frame count (temporal 1), every other channel as it was.
            MotionClip neutral = Clip("normal_001");
            int c = Enumerable.Range(0, neutral.ChannelCount).First(i => neutral.Skeleton.ChannelName(i) == Channel);
            var values = (double[])neutral.Values.Clone();
            for (int f = 0; f < neutral.FrameCount; f++) values[f * neutral.ChannelCount + c] += OffsetDeg;
            var style = new MotionClip("offset", neutral.Skeleton, neutral.FrameRate, neutral.FrameCount, values);
            var extraction = new ExtractionOptions { RotationMode = RotationMode.Euler, Alignment = AlignmentMode.Cotw };
            SecondaryFeatureSet set = FeatureExtractor.Extract(style, new[] { neutral, Clip("normal_002") }, extraction).Set;

            TranslationResult r = StyleTranslator.Apply(set, neutral,
                new TranslationOptions { Alignment = AlignmentMode.Cotw, FootCorrection = false });

            Assert.AreEqual(AlignmentMode.Cotw, r.Alignment);
            Assert.AreEqual(neutral.FrameCount, r.Clip.FrameCount, "temporal ratio 1: the timeline keeps its length");
            double meanOffset = 0, worstOther = 0, sumOther = 0; int countOther = 0; string worstName = "";
            for (int f = 0; f < neutral.FrameCount; f++)
            {
                meanOffset += Wrapped(r.Clip[f, c] - neutral[f, c]);
                for (int ch = 0; ch < neutral.ChannelCount; ch++)
                {
                    if (ch == c || neutral.Skeleton.ChannelName(ch).EndsWith("position", StringComparison.Ordinal)) continue;
                    { double d = Math.Abs(Wrapped(r.Clip[f, ch] - neutral[f, ch])); sumOther += d; countOther++; if (d > worstOther) { worstOther = d; worstName = neutral.Skeleton.ChannelName(ch) + " frame " + f; } }
                }
            }
            meanOffset /= neutral.FrameCount;
            TestContext.WriteLine($"mean offset on {Channel}: {meanOffset:F3} deg; mean change elsewhere {sumOther / countOther:F4} deg, largest {worstOther:F3} deg ({worstName})");
            // 0.3 degrees: the spline's residual of the walk on that channel. The other channels keep the neutral's values
            // but for timing: the target-to-style map is a CoTW on a one-frame grid, so fast joints (a swinging foot turns
            // up to ~6 degrees a frame) differ by up to a frame's motion; on average by 0.13 degrees here.
            Assert.AreEqual(OffsetDeg, meanOffset, 0.3);
            Assert.Less(sumOther / countOther, 0.25, "other channels keep the neutral's values, on average");
            Assert.Less(worstOther, 8.0, "at most about one frame of a swinging foot's motion");
        }
    }
}

using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Sampling;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Sampling
{
    public class ExtractionInputsTests
    {
        static DofMatrix Matrix(string[] names, int frames, double rate, Func<int, int, double> value)
        {
            var w = new double[names.Length];
            var s = new double[names.Length][];
            for (int d = 0; d < names.Length; d++)
            {
                w[d] = 1;
                s[d] = new double[frames];
                for (int f = 0; f < frames; f++) s[d][f] = value(d, f);
            }
            return new DofMatrix(names, w, rate, s);
        }

        [Test]
        public void Neutrals_AreReorderedToTheStylesDofs_AndMissingDofsDropped()
        {
            DofMatrix style = Matrix(new[] { "a", "b", "c" }, 10, 60, (d, f) => d * 100 + f);
            DofMatrix neutral = Matrix(new[] { "c", "a" }, 12, 60, (d, f) => d == 0 ? -f : f);
            ExtractionInputs inputs = ExtractionInputs.Prepare(style, new[] { neutral });
            CollectionAssert.AreEqual(new[] { "a", "c" }, inputs.Style.Names);
            CollectionAssert.AreEqual(new[] { "a", "c" }, inputs.Neutrals[0].Names);
            CollectionAssert.AreEqual(new[] { "b" }, inputs.DroppedDofs);
            Assert.AreEqual(5.0, inputs.Neutrals[0].Signals[0][5], 0.0, "neutral 'a' is its second signal");
            Assert.AreEqual(-5.0, inputs.Neutrals[0].Signals[1][5], 0.0, "neutral 'c' is its first signal");
        }

        [Test]
        public void DofsConstantInTheStyle_GetWeightZero_InEveryClip()
        {
            DofMatrix style = Matrix(new[] { "moves", "flat" }, 10, 60, (d, f) => d == 0 ? Math.Sin(f) : 0.25);
            DofMatrix neutral = Matrix(new[] { "moves", "flat" }, 10, 60, (d, f) => Math.Cos(f));
            ExtractionInputs inputs = ExtractionInputs.Prepare(style, new[] { neutral });
            CollectionAssert.AreEqual(new[] { "flat" }, inputs.ConstantDofs);
            CollectionAssert.AreEqual(new[] { 1.0, 0.0 }, inputs.Style.Weights);
            CollectionAssert.AreEqual(new[] { 1.0, 0.0 }, inputs.Neutrals[0].Weights);
        }

        [Test]
        public void NoSharedDof_IsExplained()
        {
            var e = Assert.Throws<ArgumentException>(() => ExtractionInputs.Prepare(
                Matrix(new[] { "Left Arm Down-Up" }, 5, 60, (d, f) => f), new[] { Matrix(new[] { "Hips.rx" }, 5, 60, (d, f) => f) }));
            StringAssert.Contains("share no DOF", e!.Message);
        }

        [Test]
        public void TooShortClip_IsNamed()
        {
            var e = Assert.Throws<MotionDataException>(() => ExtractionInputs.CheckDuration(Matrix(new[] { "a" }, 7, 60, (d, f) => f), "Hop"));
            StringAssert.StartsWith("Clip 'Hop' lasts 0.1 s (7 frames at 60 Hz)", e!.Message);
            Assert.AreEqual("Hop", e.Clip);
            Assert.DoesNotThrow(() => ExtractionInputs.CheckDuration(Matrix(new[] { "a" }, 16, 60, (d, f) => f), "Walk"));
        }

        [Test]
        public void SampledClips_Extract_WithTheLengthRatioAsTemporal()
        {
            // Two "humanoid" clips of the same motion, the style 1.5 times as long: Eq. 14 gives 1.5 (no gait phase: length ratio).
            string[] names = { "Left Upper Leg Front-Back", "Right Upper Leg Front-Back", "Spine Front-Back", "RootT.y" };
            DofMatrix neutral = Matrix(names, 121, 60, (d, f) => 0.3 * Math.Sin(2 * Math.PI * f / 60.0 + d) + 0.01 * d);
            DofMatrix style = Matrix(names, 181, 60, (d, f) => 0.3 * Math.Sin(2 * Math.PI * f / 90.0 + d) + 0.01 * d + (d == 2 ? 0.1 : 0));
            ExtractionInputs inputs = ExtractionInputs.Prepare(style, new[] { neutral });
            ExtractionResult r = FeatureExtractor.Extract(inputs.Style, inputs.Neutrals, new ExtractionOptions(), "Styled", new[] { "Neutral" });
            Assert.AreEqual(1.5, r.Set.Temporal.Ratio, 1e-9);
            Assert.AreEqual(TemporalRatio.Length, r.Set.Temporal.RatioSource);
            Assert.AreEqual("Neutral", r.Set.Neutral.Name);
            Assert.AreEqual(names.Length, r.Set.DofCount);
        }
    }
}

using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Signal;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Alignment
{
    public class CotwTests
    {
        // Scores are sums of a few thousand products: equal to rounding.
        const double ScoreRounding = 1e-12;
        // The brief's accuracy for recovering a known warp: one frame at every reference frame. The path is linear
        // within a segment, so a kink of the true warp inside a segment costs about slope change x segment length / 4,
        // the same time at any rate: above 60 Hz the tolerance is one 60 Hz frame (1/60 s).
        const double WarpToleranceSeconds = 1.0 / 60;

        // A recovered warp still interpolates the sample linearly between frames and approximates the kinks, which
        // costs about 2e-3 of G at 30 Hz (measured 0.9982), less at higher rates.
        const double MinScoreOfARecoveredWarp = 0.995;

        // 10 DOFs pad to 12: the SIMD kernel then runs both its two-block loop and its one-block remainder.
        const int Dofs = 10;

        // Reference frame r of the style shows sample (neutral) frame g(r): the neutral is 540 frames, the style 600,
        // and g wanders up to 5 frames from the uniform map r * 539 / 599 with kinks inside segments.
        static readonly double[] KnotsReference = { 0, 140, 310, 430, 599 };
        static readonly double[] KnotsSample = { 0, 140 * 0.9 + 4, 310 * 0.9 - 3, 430 * 0.9 + 2, 539 };

        /// <summary>Per-DOF weights cycling through the given values.</summary>
        static double[] Weights(params double[] cycle)
        {
            var w = new double[Dofs];
            for (int d = 0; d < Dofs; d++) w[d] = cycle[d % cycle.Length];
            return w;
        }

        static (double[][] reference, double[][] sample, Func<double, double> g) WarpedPair(double frameRate, int seed = 11)
        {
            double scale = frameRate / 60;
            int mR = (int)Math.Round(599 * scale) + 1, mS = (int)Math.Round(539 * scale) + 1;
            Func<double, double> g60 = SyntheticMotion.PiecewiseLinear(KnotsReference, KnotsSample);
            Func<double, double> g = r => g60(r / scale) * scale;
            double[][] sample = SyntheticMotion.Signals(Dofs, mS, frameRate, seed);
            double[][] reference = SyntheticMotion.Signals(Dofs, mR, frameRate, g, seed);
            return (reference, sample, g);
        }

        static IEnumerable<TestCaseData> WarpCases()
        {
            yield return new TestCaseData(60.0, 30, 6).SetName("Recovers a known warp, 60 Hz, 30-frame segments, slack 6");
            yield return new TestCaseData(60.0, null, null).SetName("Recovers a known warp, 60 Hz, grid search");
            yield return new TestCaseData(30.0, 15, 3).SetName("Recovers a known warp, 30 Hz, 15-frame segments, slack 3");
            yield return new TestCaseData(30.0, null, null).SetName("Recovers a known warp, 30 Hz, grid search");
            yield return new TestCaseData(120.0, null, null).SetName("Recovers a known warp, 120 Hz, grid search");
        }

        [TestCaseSource(nameof(WarpCases))]
        public void RecoversAKnownPiecewiseLinearWarp(double frameRate, int? segment, int? slack)
        {
            var (reference, sample, g) = WarpedPair(frameRate);
            var result = Cotw.Align(reference, sample, SyntheticMotion.Ones(Dofs), frameRate,
                new CotwOptions { SegmentLengthFrames = segment, SlackFrames = slack });
            double[] path = result.SampleFrameOfReferenceFrame;
            double worst = 0;
            for (int r = 0; r < path.Length; r++) worst = Math.Max(worst, Math.Abs(path[r] - g(r)));
            TestContext.WriteLine($"{frameRate} Hz: segments {result.SegmentLengthFrames} frames, slack {result.SlackFrames}: max path error {worst:0.000} frames, score {result.Score:0.000000}");
            Assert.That(worst, Is.LessThanOrEqualTo(Math.Max(1, WarpToleranceSeconds * frameRate)));
            Assert.That(result.Score, Is.GreaterThan(MinScoreOfARecoveredWarp));
        }

        [TestCase(30, 6)]
        [TestCase(null, null)]
        public void IdenticalSignalsGiveTheIdentityWarpAndScoreOne(int? segment, int? slack)
        {
            double[][] y = SyntheticMotion.Signals(Dofs, 400, 60, 3);
            var result = Cotw.Align(y, y, SyntheticMotion.Ones(Dofs), 60, new CotwOptions { SegmentLengthFrames = segment, SlackFrames = slack });
            for (int r = 0; r < y[0].Length; r++) Assert.AreEqual(r, result.SampleFrameOfReferenceFrame[r], ScoreRounding, $"frame {r}");
            Assert.That(result.SampleBoundaries, Is.EqualTo(result.ReferenceBoundaries));
            Assert.AreEqual(1, result.Score, ScoreRounding);
            for (int d = 0; d < Dofs; d++) Assert.That(result.Warped[d], Is.EqualTo(y[d]).Within(ScoreRounding));
        }

        [Test]
        public void GridSearchScoresAtLeastAsHighAsEveryFixedConfigurationOfItsGrid()
        {
            var (reference, sample, _) = WarpedPair(60, seed: 5);
            double[] w = Weights(2, 1, 1, 0.5, 1, 2);
            var searched = Cotw.Align(reference, sample, w, 60);
            int fixedCount = 0;
            foreach (int l in CotwOptions.GridSegmentLengthsAt30Hz)
                foreach (int s in CotwOptions.GridSlacksAt30Hz)
                {
                    var fixedResult = Cotw.Align(reference, sample, w, 60, new CotwOptions { SegmentLengthFrames = 2 * l, SlackFrames = 2 * s });
                    Assert.That(searched.Score, Is.GreaterThanOrEqualTo(fixedResult.Score - ScoreRounding), $"segment {2 * l}, slack {2 * s}");
                    fixedCount++;
                }
            Assert.AreEqual(20, fixedCount);
            var same = Cotw.Align(reference, sample, w, 60, new CotwOptions { SegmentLengthFrames = searched.SegmentLengthFrames, SlackFrames = searched.SlackFrames });
            Assert.AreEqual(searched.Score, same.Score, ScoreRounding, "the reported configuration reproduces the searched result");
        }

        [Test]
        public void AWeightZeroDofDoesNotInfluenceThePathButIsWarped()
        {
            var (reference, sample, _) = WarpedPair(60);
            var noise = new Random(9);
            double[] Noise(int n) { var x = new double[n]; for (int i = 0; i < n; i++) x[i] = 50 * noise.NextDouble(); return x; }
            var reference2 = new List<double[]>(reference) { Noise(reference[0].Length) }.ToArray();
            var sample2 = new List<double[]>(sample) { Noise(sample[0].Length) }.ToArray();
            var w = SyntheticMotion.Ones(Dofs + 1);
            w[Dofs] = 0;

            var without = Cotw.Align(reference, sample, SyntheticMotion.Ones(Dofs), 60);
            var with = Cotw.Align(reference2, sample2, w, 60);
            Assert.That(with.SampleFrameOfReferenceFrame, Is.EqualTo(without.SampleFrameOfReferenceFrame));
            Assert.AreEqual(without.Score, with.Score, ScoreRounding);
            Assert.AreEqual(Dofs + 1, with.Warped.Length);
            var expected = new double[reference[0].Length];
            LinearInterpolation.AtFrames(sample2[Dofs], with.SampleFrameOfReferenceFrame, expected);
            Assert.That(with.Warped[Dofs], Is.EqualTo(expected));
        }

        [Test]
        public void ResultIsConsistent()
        {
            var (reference, sample, _) = WarpedPair(60);
            double[] w = Weights(1, 2, 0, 1, 1, 0.5);
            var result = Cotw.Align(reference, sample, w, 60);
            double[] path = result.SampleFrameOfReferenceFrame;
            Assert.AreEqual(reference[0].Length, path.Length);
            Assert.AreEqual(0, path[0], 0);
            Assert.AreEqual(sample[0].Length - 1, path[path.Length - 1], 0);
            for (int r = 1; r < path.Length; r++) Assert.That(path[r], Is.GreaterThanOrEqualTo(path[r - 1]), $"frame {r}");
            Assert.AreEqual(result.SegmentCount + 1, result.SampleBoundaries.Length);
            for (int i = 0; i < result.ReferenceBoundaries.Length; i++)
                Assert.AreEqual(result.SampleBoundaries[i], path[result.ReferenceBoundaries[i]], 0, $"boundary {i}");
            foreach (double[] d in result.Warped) Assert.AreEqual(reference[0].Length, d.Length);
            Assert.AreEqual(Similarity.Weighted(reference, result.Warped, w), result.Score, ScoreRounding);
            Assert.That(result.Score, Is.InRange(-1.0, 1.0));
        }

        [Test]
        public void BoundariesStayWithinSlackOfNominalAndSegmentsWithinSlackOfTheirLength()
        {
            var (reference, sample, _) = WarpedPair(60);
            var result = Cotw.Align(reference, sample, SyntheticMotion.Ones(Dofs), 60, new CotwOptions { SegmentLengthFrames = 40, SlackFrames = 4 });
            int n = result.SegmentCount, mS = sample[0].Length;
            for (int i = 0; i <= n; i++)
            {
                int nominal = (int)Math.Round(i * (mS - 1.0) / n, MidpointRounding.AwayFromZero);
                Assert.That(Math.Abs(result.SampleBoundaries[i] - nominal), Is.LessThanOrEqualTo(4), $"boundary {i}");
                if (i > 0)
                {
                    int previous = (int)Math.Round((i - 1) * (mS - 1.0) / n, MidpointRounding.AwayFromZero);
                    int change = result.SampleBoundaries[i] - result.SampleBoundaries[i - 1] - (nominal - previous);
                    Assert.That(Math.Abs(change), Is.LessThanOrEqualTo(4), $"segment {i}");
                }
            }
        }

        [Test]
        public void ConstantSignalsGiveTheUniformWarpAndScoreZero()
        {
            var reference = new[] { new double[120], new double[120] };
            var sample = new[] { new double[100], new double[100] };
            for (int i = 0; i < 100; i++) sample[1][i] = 3;
            var result = Cotw.Align(reference, sample, new[] { 1.0, 1 }, 30);
            Assert.AreEqual(0, result.Score, 0);
            int n = result.SegmentCount;
            for (int i = 0; i <= n; i++)
                Assert.AreEqual((int)Math.Round(i * 99.0 / n, MidpointRounding.AwayFromZero), result.SampleBoundaries[i], $"boundary {i} is nominal");
        }

        [Test]
        public void ShortClipsFallBackToOneSegmentAndInfeasibleFixedSettingsThrow()
        {
            double[][] y = SyntheticMotion.Signals(2, 12, 60, 1);
            double[][] n = SyntheticMotion.Signals(2, 10, 60, 1);
            var result = Cotw.Align(y, n, new[] { 1.0, 1 }, 60);
            Assert.AreEqual(1, result.SegmentCount);
            Assert.AreEqual(0, result.SlackFrames);
            Assert.AreEqual(9, result.SampleFrameOfReferenceFrame[11], 0);

            double[][] y2 = SyntheticMotion.Signals(2, 60, 60, 1);
            Assert.Throws<ArgumentException>(() => Cotw.Align(y2, y2, new[] { 1.0, 1 }, 60, new CotwOptions { SegmentLengthFrames = 10, SlackFrames = 8 }));
        }

        [Test]
        public void BadInputsThrow()
        {
            double[][] y = SyntheticMotion.Signals(2, 50, 60, 1);
            Assert.Throws<ArgumentException>(() => Cotw.Align(y, new[] { y[0] }, new[] { 1.0, 1 }, 60));
            Assert.Throws<ArgumentException>(() => Cotw.Align(y, y, new[] { 1.0, -1 }, 60));
            Assert.Throws<ArgumentException>(() => Cotw.Align(y, new[] { new double[1], new double[1] }, new[] { 1.0, 1 }, 60));
            Assert.Throws<ArgumentOutOfRangeException>(() => Cotw.Align(y, y, new[] { 1.0, 1 }, 60, new CotwOptions { SlackFrames = -1 }));
        }
    }
}

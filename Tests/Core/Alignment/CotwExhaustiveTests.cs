using System;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Signal;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Alignment
{
    /// <summary>The dynamic programme against brute force over every feasible set of boundaries, scored naively.</summary>
    public class CotwExhaustiveTests
    {
        // Objectives are sums of a few correlations computed two ways (single-pass kernel, two-pass Pearson).
        const double ObjectiveRounding = 1e-9;

        [TestCase(1, 90, 80, 30, 3)]
        [TestCase(2, 120, 131, 30, 3)]
        [TestCase(3, 100, 90, 20, 4)]
        public void AtThirtyHertzTheProgrammeFindsTheExhaustiveOptimum(int seed, int mR, int mS, int segment, int slack)
        {
            var (reference, sample, weights) = Pair(seed, mR, mS);
            var result = Cotw.Align(reference, sample, weights, 30, new CotwOptions { SegmentLengthFrames = segment, SlackFrames = slack });
            var (best, bestBoundaries) = Exhaustive(reference, sample, weights, result.ReferenceBoundaries, slack);
            double found = Objective(reference, sample, weights, result.ReferenceBoundaries, result.SampleBoundaries);
            Assert.AreEqual(best, found, ObjectiveRounding);
            Assert.That(result.SampleBoundaries, Is.EqualTo(bestBoundaries));
        }

        [TestCase(4, 180, 160, 40, 6)]
        [TestCase(5, 240, 262, 60, 8)]
        public void AboveFortyFiveHertzCoarseToFineComesCloseToTheExhaustiveOptimum(int seed, int mR, int mS, int segment, int slack)
        {
            // The coarse pass sees every other frame, so it can miss the optimum; report how close it gets.
            var (reference, sample, weights) = Pair(seed, mR, mS);
            var result = Cotw.Align(reference, sample, weights, 60, new CotwOptions { SegmentLengthFrames = segment, SlackFrames = slack });
            var (best, _) = Exhaustive(reference, sample, weights, result.ReferenceBoundaries, slack);
            double found = Objective(reference, sample, weights, result.ReferenceBoundaries, result.SampleBoundaries);
            int n = result.SegmentCount;
            TestContext.WriteLine($"objective {found:0.000000} of exhaustive {best:0.000000} over {n} segments");
            Assert.That(found, Is.LessThanOrEqualTo(best + ObjectiveRounding));
            // Within 1e-3 per segment of the optimum (a segment's score is a weighted correlation in [-1, 1]).
            Assert.That(found, Is.GreaterThan(best - 1e-3 * n));
        }

        static (double[][] reference, double[][] sample, double[] weights) Pair(int seed, int mR, int mS)
        {
            // Unrelated-looking but correlated signals: the same sinusoids, time-scaled and wobbled, plus noise.
            var rng = new Random(seed);
            double[][] sample = SyntheticMotion.Signals(3, mS, 30, seed);
            double[][] reference = SyntheticMotion.Signals(3, mR, 30, r => r * (mS - 1.0) / (mR - 1) + 3 * Math.Sin(r / 9.0), seed);
            foreach (double[] d in reference)
                for (int i = 0; i < d.Length; i++) d[i] += 0.2 * (rng.NextDouble() - 0.5);
            return (reference, sample, new[] { 1.0, 2, 0.5 });
        }

        static (double best, int[] boundaries) Exhaustive(double[][] reference, double[][] sample, double[] weights, int[] referenceBoundaries, int slack)
        {
            int n = referenceBoundaries.Length - 1, mS = sample[0].Length;
            var nominal = new int[n + 1];
            for (int i = 0; i <= n; i++) nominal[i] = (int)Math.Round(i * (mS - 1.0) / n, MidpointRounding.AwayFromZero);
            var current = new int[n + 1];
            current[n] = mS - 1;
            double best = double.NegativeInfinity;
            int[] bestBoundaries = (int[])nominal.Clone();

            void Visit(int i)
            {
                if (i == n)
                {
                    if (Math.Abs(current[n] - current[n - 1] - (nominal[n] - nominal[n - 1])) > slack) return;
                    double v = Objective(reference, sample, weights, referenceBoundaries, current);
                    if (v > best) { best = v; bestBoundaries = (int[])current.Clone(); }
                    return;
                }
                for (int x = nominal[i] - slack; x <= nominal[i] + slack; x++)
                {
                    if (Math.Abs(x - current[i - 1] - (nominal[i] - nominal[i - 1])) > slack) continue;
                    current[i] = x;
                    Visit(i + 1);
                }
            }

            current[0] = 0;
            Visit(1);
            return (best, bestBoundaries);
        }

        /// <summary>COW's objective: the sum over segments of G between the reference segment and the sample segment interpolated onto it.</summary>
        static double Objective(double[][] reference, double[][] sample, double[] weights, int[] r, int[] x)
        {
            double total = 0;
            for (int i = 1; i < r.Length; i++)
            {
                int len = r[i] - r[i - 1];
                var refSegment = new double[reference.Length][];
                var warped = new double[reference.Length][];
                for (int d = 0; d < reference.Length; d++)
                {
                    refSegment[d] = new double[len + 1];
                    warped[d] = new double[len + 1];
                    for (int k = 0; k <= len; k++)
                    {
                        refSegment[d][k] = reference[d][r[i - 1] + k];
                        warped[d][k] = LinearInterpolation.At(sample[d], x[i - 1] + (double)k * (x[i] - x[i - 1]) / len);
                    }
                }
                total += Similarity.Weighted(refSegment, warped, weights);
            }
            return total;
        }
    }
}

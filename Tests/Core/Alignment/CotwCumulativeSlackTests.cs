using System;
using MotionStyle.Authoring.Alignment;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Alignment
{
    /// <summary>
    /// Nielsen's cumulative slack against the bounded-per-boundary form, on a known warp that leaves the uniform map by
    /// 30 frames mid-clip (the code review's probe: 600-frame reference, 540-frame sample, 60 Hz).
    /// </summary>
    public class CotwCumulativeSlackTests
    {
        const double Rate = 60;
        const int Dofs = 10; // pads to 12: both of the SIMD kernel's loops run
        const int ReferenceFrames = 600, SampleFrames = 540;
        const double BulgeFrames = 30;
        // The bulge: B sin^2 over reference frames 100..500, so its slope (at most B pi / 400 = 0.24 frames per frame)
        // changes a 20-frame segment's length by at most 4.7 frames: within slack 6 for every segment.
        const int Segment = 20, Slack = 6;
        // The piecewise-linear path misses the smooth bulge by at most f'' L^2 / 8 = 0.18 frames inside a segment, plus
        // whole-frame boundaries: one frame is the accuracy asked of a recovered warp (CotwTests).
        const double MaxPathErrorFrames = 1.0;
        // Measured 0.9996-0.9999 (linear interpolation of the sample between frames costs the rest).
        const double MinScore = 0.999;

        static double TrueWarp(double r)
        {
            double uniform = r * (SampleFrames - 1.0) / (ReferenceFrames - 1.0);
            if (r <= 100 || r >= 500) return uniform;
            double s = Math.Sin(Math.PI * (r - 100) / 400);
            return uniform + BulgeFrames * s * s;
        }

        static (double[][] reference, double[][] sample) Pair()
        {
            double[][] sample = SyntheticMotion.Signals(Dofs, SampleFrames, Rate, 21);
            double[][] reference = SyntheticMotion.Signals(Dofs, ReferenceFrames, Rate, TrueWarp, 21);
            return (reference, sample);
        }

        static double MaxPathError(CotwResult result)
        {
            double worst = 0;
            double[] path = result.SampleFrameOfReferenceFrame;
            for (int r = 0; r < path.Length; r++) worst = Math.Max(worst, Math.Abs(path[r] - TrueWarp(r)));
            return worst;
        }

        [TestCase(CotwKernelPath.Auto)]
        [TestCase(CotwKernelPath.Scalar)]
        public void Cumulative_FollowsAThirtyFrameBulge(CotwKernelPath kernel)
        {
            var (reference, sample) = Pair();
            CotwResult result = Cotw.Align(reference, sample, SyntheticMotion.Ones(Dofs), Rate,
                new CotwOptions { SegmentLengthFrames = Segment, SlackFrames = Slack, SlackMode = CotwSlackMode.Cumulative, Kernel = kernel });
            double error = MaxPathError(result);
            TestContext.WriteLine($"{kernel}: max path error {error:0.000} frames, G {result.Score:0.000000}");
            Assert.That(error, Is.LessThanOrEqualTo(MaxPathErrorFrames));
            Assert.That(result.Score, Is.GreaterThan(MinScore));
        }

        [Test]
        public void Cumulative_FollowsTheBulge_WithTheGridSearched()
        {
            var (reference, sample) = Pair();
            CotwResult result = Cotw.Align(reference, sample, SyntheticMotion.Ones(Dofs), Rate, new CotwOptions { SlackMode = CotwSlackMode.Cumulative });
            double error = MaxPathError(result);
            TestContext.WriteLine($"grid: segments {result.SegmentLengthFrames}, slack {result.SlackFrames}: max path error {error:0.000} frames, G {result.Score:0.000000}");
            Assert.That(error, Is.LessThanOrEqualTo(MaxPathErrorFrames));
            Assert.That(result.Score, Is.GreaterThan(MinScore));
        }

        [Test]
        public void PerBoundary_CannotLeaveTheUniformMapBeyondOneSlack()
        {
            // The default form keeps every boundary within slack of nominal, so mid-clip it misses the bulge by at least
            // 30 - 6 frames: the cumulative test above is not passing by accident of the data.
            var (reference, sample) = Pair();
            CotwResult result = Cotw.Align(reference, sample, SyntheticMotion.Ones(Dofs), Rate,
                new CotwOptions { SegmentLengthFrames = Segment, SlackFrames = Slack });
            double error = MaxPathError(result);
            TestContext.WriteLine($"per boundary: max path error {error:0.000} frames, G {result.Score:0.000000}");
            Assert.That(error, Is.GreaterThanOrEqualTo(BulgeFrames - Slack - 1));
        }

        [Test]
        public void ScalarAndAutoKernels_AgreeToRounding()
        {
            var (reference, sample) = Pair();
            var auto = Cotw.Align(reference, sample, SyntheticMotion.Ones(Dofs), Rate, new CotwOptions { SlackMode = CotwSlackMode.Cumulative });
            var scalar = Cotw.Align(reference, sample, SyntheticMotion.Ones(Dofs), Rate, new CotwOptions { SlackMode = CotwSlackMode.Cumulative, Kernel = CotwKernelPath.Scalar });
            Assert.That(scalar.SampleBoundaries, Is.EqualTo(auto.SampleBoundaries));
            Assert.AreEqual(auto.Score, scalar.Score, 1e-12, "sums in a different order");
        }
    }
}

using System;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Features;
using MotionStyle.Core.Signal;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Numerics
{
    /// <summary>The inner loops of extraction (cue fits per DOF and omega, correlations, smoothing) allocate nothing.</summary>
    public class InnerLoopAllocationTests
    {
        const int Frames = 600;

        static double[] Signal(int seed)
        {
            var s = new double[Frames];
            for (int i = 0; i < Frames; i++) s[i] = 10 * Math.Sin(i * 0.09 + seed) + Math.Cos(i * 0.8 * seed);
            return s;
        }

        static long AllocatedBy(Action body, int iterations) =>
            SteadyStateAllocation.OfBatch(() => { for (int i = 0; i < iterations; i++) body(); });

        [TestCase(CueFit.LeastSquares)]
        [TestCase(CueFit.Interpolating)]
        public void CueFitAndCorrelation_AllocateNothing(CueFit fit)
        {
            double[] y = Signal(1), n = Signal(2), approx = new double[Frames];
            var fitter = new CueSplineFitter(Frames, CueSpline.CueFrames(40, Frames), fit);
            double sink = 0;
            long allocated = AllocatedBy(() => { fitter.Fit(y, approx); sink += Correlation.Pearson(approx, n); }, 2000);
            Assert.AreEqual(0, allocated, $"bytes allocated over 2000 fits and correlations (checksum {sink:F3})");
        }

        [Test]
        public void Smoothing_AllocatesNothing()
        {
            double[] y = Signal(3), result = new double[Frames];
            Action body = () => SmoothingSpline.Smooth(y, 0.01, result);
            Assert.AreEqual(0, AllocatedBy(body, 500));
        }

        [Test]
        public void Resampling_AllocatesNothing()
        {
            double[] y = Signal(3), frames = new double[2 * Frames];
            for (int i = 0; i < frames.Length; i++) frames[i] = i * 0.5;
            var spline = new UniformCubicSpline(Frames);
            var resampled = new double[frames.Length];
            Action body = () => spline.Evaluate(y, frames, resampled);
            Assert.AreEqual(0, AllocatedBy(body, 500));
        }
    }
}

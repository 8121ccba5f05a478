using System;
using MathNet.Numerics.Interpolation;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Signal;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Signal
{
    public class UniformCubicSplineTests
    {
        const double AgreesWithMathNet = 1e-9; // same curve, different arithmetic order

        [TestCase(3)]
        [TestCase(4)]
        [TestCase(17)]
        [TestCase(300)]
        public void Evaluate_EqualsMathNetsNaturalSpline(int n)
        {
            var random = new Random(n);
            var y = new double[n];
            var x = new double[n];
            for (int i = 0; i < n; i++) { x[i] = i; y[i] = 50 * Math.Sin(i * 0.3) + random.NextDouble() * 10; }
            IInterpolation reference = CubicSpline.InterpolateNaturalSorted(x, y);
            var frames = new double[4 * n];
            for (int i = 0; i < frames.Length; i++) frames[i] = i * (n - 1) / (double)(frames.Length - 1);
            var result = new double[frames.Length];
            new UniformCubicSpline(n).Evaluate(y, frames, result);
            for (int i = 0; i < frames.Length; i++)
                Assert.AreEqual(reference.Interpolate(frames[i]), result[i], AgreesWithMathNet, $"at frame {frames[i]}");
        }

        /// <summary>
        /// Resampling a matrix runs Vector&lt;double&gt;.Count DOFs at a time where the runtime accelerates it (and one at a
        /// time where it does not, e.g. with DOTNET_EnableHWIntrinsic=0 as CI's second run sets); every DOF must come out
        /// with the bits of resampling it alone (the one-signal path), or extraction's outputs would change with the runtime.
        /// 11 DOFs: whole lane blocks and a remainder for a Count of 2, 4 or 8; 30 -> 60 Hz as the analysis rate does.
        /// </summary>
        [TestCase(3)]
        [TestCase(5)]
        [TestCase(414)]
        public void Resample_EveryDofHasTheBitsOfResamplingItAlone(int frames)
        {
            var random = new Random(frames);
            var signals = new double[11][];
            for (int d = 0; d < signals.Length; d++)
            {
                signals[d] = new double[frames];
                for (int f = 0; f < frames; f++) signals[d][f] = 40 * Math.Sin(f * 0.2 + d) + random.NextDouble() * 5 - 100 * (d % 3);
            }
            var names = new string[signals.Length];
            for (int d = 0; d < names.Length; d++) names[d] = "dof" + d;
            var matrix = new DofMatrix(names, new double[signals.Length], 30, signals);
            DofMatrix resampled = matrix.Resample(60);
            for (int d = 0; d < signals.Length; d++)
            {
                double[] alone = DofMatrix.ResampleSignal(signals[d], 30, 60, resampled.FrameCount);
                for (int f = 0; f < alone.Length; f++)
                    Assert.AreEqual(BitConverter.DoubleToInt64Bits(alone[f]), BitConverter.DoubleToInt64Bits(resampled.Signals[d][f]), $"DOF {d}, frame {f}");
            }
        }

        /// <summary>
        /// MathNet's own natural-spline example (CubicSplineTest: knots -2..2, y = 1, 2, -1, 0, 1, here at frames 0..4).
        /// The references are exact rationals: the tridiagonal system solved in fractions gives M = (0, -57/7, 60/7,
        /// -15/7, 0) and, e.g., S(1.1) = 25069/14000 (MathNet's row for x = -0.9 has the same 1.7906428571428571429).
        /// Within 2e-15: a few ulps of values near 1 (the sweep, then the evaluation, each round a handful of times).
        /// </summary>
        [TestCase(1.1, 25069.0 / 14000)]
        [TestCase(1.5, 53.0 / 112)]
        [TestCase(1.9, -11339.0 / 14000)]
        [TestCase(2.4, -36.0 / 35)]
        [TestCase(3.2, 53.0 / 175)]
        [TestCase(0.25, 1405.0 / 896)]
        [TestCase(3.75, 747.0 / 896)]
        public void BothForms_GiveTheExactNaturalSpline_OfMathNetsExample(double frame, double exact)
        {
            double[] y = { 1, 2, -1, 0, 1 };
            var result = new double[1];
            new UniformCubicSpline(5).Evaluate(y, new[] { frame }, result);
            Assert.AreEqual(exact, result[0], 2e-15, "Evaluate");
            Assert.AreEqual(exact, new CubicSignals(new[] { y }).At(0, frame), 2e-15, "CubicSignals.At");
        }

        /// <summary>
        /// A spline built backwards from chosen second derivatives (integers, 0 at both ends, so the natural conditions
        /// hold) over 60 knots: y follows from y[i+1] = 2 y[i] - y[i-1] + (M[i-1] + 4 M[i] + M[i+1]) / 6 with every M a
        /// multiple of 6, so y is integer and exact. The solve must give those M back and the curve at each midpoint is
        /// (y[k] + y[k+1]) / 2 - (M[k] + M[k+1]) / 16. Tolerances: 1e-12 relative to the data's size (|y| reaches about
        /// 2e5 over the sweep's 58 steps, each rounding once); a wrong end condition or elimination misses by whole units.
        /// </summary>
        [Test]
        public void SecondDerivatives_RecoverAConstructedSpline_AndItsMidpoints()
        {
            const int n = 60;
            var m = new double[n];
            for (int i = 1; i < n - 1; i++) m[i] = 6 * ((i * 7) % 11 - 5);
            var y = new double[n];
            y[0] = 3;
            y[1] = -2;
            for (int i = 1; i < n - 1; i++) y[i + 1] = 2 * y[i] - y[i - 1] + (m[i - 1] + 4 * m[i] + m[i + 1]) / 6;
            double size = 0;
            foreach (double v in y) size = Math.Max(size, Math.Abs(v));
            var spline = new UniformCubicSpline(n);
            var solved = new double[n];
            spline.SecondDerivatives(y, solved);
            for (int i = 0; i < n; i++) Assert.AreEqual(m[i], solved[i], 1e-12 * size, $"M[{i}]");
            var frames = new double[n - 1];
            for (int k = 0; k < n - 1; k++) frames[k] = k + 0.5;
            var result = new double[n - 1];
            spline.Evaluate(y, frames, result);
            for (int k = 0; k < n - 1; k++)
                Assert.AreEqual((y[k] + y[k + 1]) / 2 - (m[k] + m[k + 1]) / 16, result[k], 1e-12 * size, $"midpoint {k}");
        }

        /// <summary>
        /// The translation's per-instant reads (<see cref="CubicSignals"/>) and resampling are one implementation: the same
        /// bits at every frame, for 1, 2, 3 and many samples, including a NaN frame (read as frame 0) and frames outside.
        /// </summary>
        [TestCase(1)]
        [TestCase(2)]
        [TestCase(3)]
        [TestCase(273)]
        public void CubicSignals_HaveTheBitsOfEvaluate(int n)
        {
            var random = new Random(n);
            var signals = new double[3][];
            for (int d = 0; d < signals.Length; d++)
            {
                signals[d] = new double[n];
                for (int f = 0; f < n; f++) signals[d][f] = 30 * Math.Sin(f * 0.17 + d) + random.NextDouble() - 80 * d;
            }
            var frames = new double[3 * n + 3];
            for (int i = 0; i < 3 * n; i++) frames[i] = random.NextDouble() * (n - 1);
            frames[3 * n] = -2.5;
            frames[3 * n + 1] = n + 4;
            frames[3 * n + 2] = double.NaN;
            var prepared = new CubicSignals(signals);
            var spline = new UniformCubicSpline(n);
            var result = new double[frames.Length];
            for (int d = 0; d < signals.Length; d++)
            {
                spline.Evaluate(signals[d], frames, result);
                for (int i = 0; i < frames.Length; i++)
                    Assert.AreEqual(BitConverter.DoubleToInt64Bits(result[i]), BitConverter.DoubleToInt64Bits(prepared.At(d, frames[i])), $"signal {d}, frame {frames[i]}");
            }
            Assert.AreEqual(signals[0][0], prepared.At(0, double.NaN), "NaN reads frame 0");
        }

        [Test]
        public void Evaluate_PassesThroughTheSamples_AndClampsOutside()
        {
            double[] y = { 1, 4, 2, 8, 5 };
            var result = new double[7];
            new UniformCubicSpline(5).Evaluate(y, new[] { 0.0, 1, 2, 3, 4, -3, 9 }, result);
            CollectionAssert.AreEqual(new[] { 1.0, 4, 2, 8, 5, 1, 5 }, result);
        }
    }
}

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

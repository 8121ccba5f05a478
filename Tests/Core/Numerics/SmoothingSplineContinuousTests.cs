using System;
using MathNet.Numerics.LinearAlgebra;
using MotionStyle.Authoring.Numerics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Numerics
{
    /// <summary>
    /// Eq. 13 against an independent reference: the continuous cubic smoothing spline (Reinsch 1967; de Boor's
    /// <c>csaps(x, y, p)</c>, scipy's <c>make_smoothing_spline(x, y, lam = (1 - p) / p)</c>) on x = frame index,
    /// which minimises p |y - f|^2 + (1 - p) integral f''^2. With unit knot spacing its normal equations are
    /// (p I + (1 - p) Q R^-1 Q^T) f = p y, Q^T the second difference and R the tridiagonal (1/6, 2/3, 1/6) Gram matrix
    /// of the hat functions; the discrete form in <see cref="SmoothingSpline"/> replaces R by I.
    /// </summary>
    public class SmoothingSplineContinuousTests
    {
        // The discrete and continuous forms agree within 0.2 % of the signal's range on Eq. 12 step signals (the code
        // review's check against scipy 1.x make_smoothing_spline(lam = 99): 0.004-0.014 on ranges of 4-8, m = 120-600);
        // 0.3 % leaves room for the other step layouts below, and is far below a wrong r (r = 0.02 moves f by ~3 %).
        const double RelativeAgreement = 0.003;

        static double[] ContinuousReference(double[] y, double p)
        {
            int m = y.Length;
            var q = Matrix<double>.Build.Dense(m, m - 2);
            var r = Matrix<double>.Build.Dense(m - 2, m - 2);
            for (int j = 0; j < m - 2; j++)
            {
                q[j, j] = 1; q[j + 1, j] = -2; q[j + 2, j] = 1;
                r[j, j] = 2.0 / 3;
                if (j > 0) { r[j, j - 1] = 1.0 / 6; r[j - 1, j] = 1.0 / 6; }
            }
            Matrix<double> penalty = q * r.Solve(q.Transpose());
            var a = p * Matrix<double>.Build.DenseIdentity(m) + (1 - p) * penalty;
            return a.Solve(p * Vector<double>.Build.Dense(y)).ToArray();
        }

        /// <summary>Piecewise-constant posture offsets as Eq. 12 produces them: <paramref name="segments"/> steps.</summary>
        static double[] Steps(int m, int segments, int seed)
        {
            var random = new Random(seed);
            var y = new double[m];
            double level = 0;
            for (int i = 0; i < m; i++)
            {
                if (i % (m / segments) == 0) level = 8 * random.NextDouble() - 4;
                y[i] = level;
            }
            return y;
        }

        [TestCase(120, 6, 1)]
        [TestCase(300, 10, 2)]
        [TestCase(600, 24, 3)]
        [TestCase(600, 8, 4)]
        public void DiscreteEq13_MatchesTheContinuousSmoothingSpline(int m, int segments, int seed)
        {
            double[] y = Steps(m, segments, seed);
            double[] expected = ContinuousReference(y, SmoothingSpline.DefaultR);
            double[] f = SmoothingSpline.Smooth(y, SmoothingSpline.DefaultR);
            double range = 0, worst = 0;
            foreach (double v in y) range = Math.Max(range, Math.Abs(v));
            for (int i = 0; i < m; i++) worst = Math.Max(worst, Math.Abs(f[i] - expected[i]));
            TestContext.WriteLine($"m {m}, {segments} steps: largest difference {worst:F4} on a range of +-{range:F2}");
            Assert.LessOrEqual(worst, RelativeAgreement * 2 * range);
        }

        [Test]
        public void ADifferentR_IsFarFromTheReference()
        {
            // Guards the test itself: doubling r must be visible against the tolerance above.
            double[] y = Steps(300, 10, 2);
            double[] expected = ContinuousReference(y, SmoothingSpline.DefaultR);
            double[] f = SmoothingSpline.Smooth(y, 2 * SmoothingSpline.DefaultR);
            double worst = 0;
            for (int i = 0; i < y.Length; i++) worst = Math.Max(worst, Math.Abs(f[i] - expected[i]));
            Assert.Greater(worst, 3 * RelativeAgreement * 8);
        }
    }
}

using System;
using MathNet.Numerics.LinearAlgebra;
using MotionStyle.Authoring.Numerics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Numerics
{
    public class SmoothingSplineTests
    {
        // Banded and dense solves of the same SPD system (condition ~ 16 / r = 1600 at r = 0.01).
        const double DenseAgreement = 1e-9;

        [TestCase(200, 0.01)]
        [TestCase(57, 0.5)]
        [TestCase(3, 0.01)]
        [TestCase(4, 0.2)]
        [TestCase(5, 0.9)]
        public void EqualsADenseReferenceSolve(int m, double r)
        {
            double[] y = Steps(m);
            var d2 = Matrix<double>.Build.Dense(m - 2, m);
            for (int k = 0; k < m - 2; k++) { d2[k, k] = 1; d2[k, k + 1] = -2; d2[k, k + 2] = 1; }
            var a = r * Matrix<double>.Build.DenseIdentity(m) + (1 - r) * d2.TransposeThisAndMultiply(d2);
            var expected = a.Solve(r * Vector<double>.Build.Dense(y));
            double[] f = SmoothingSpline.Smooth(y, r);
            for (int i = 0; i < m; i++) Assert.AreEqual(expected[i], f[i], DenseAgreement, $"sample {i}");
        }

        [Test]
        public void RIsOneReturnsTheDataAndNearOneStaysClose()
        {
            double[] y = Steps(80);
            Assert.That(SmoothingSpline.Smooth(y, 1), Is.EqualTo(y));
            // f = y - (1 - r) / r * D2^T D2 f: within 16 * 1e-9 * max|y| of y.
            double[] f = SmoothingSpline.Smooth(y, 1 - 1e-9);
            for (int i = 0; i < y.Length; i++) Assert.AreEqual(y[i], f[i], 1e-7, $"sample {i}");
        }

        [Test]
        public void TinyRTendsToTheLeastSquaresLine()
        {
            const int m = 40;
            double[] y = Steps(m);
            double[] line = Line(y);
            double[] at0 = SmoothingSpline.Smooth(y, 0);
            for (int i = 0; i < m; i++) Assert.AreEqual(line[i], at0[i], 1e-12, $"r = 0, sample {i}");
            // Away from the line f moves by about r / lambda_1 of the residual, lambda_1 ~ (4.73 / m)^4 ~ 2e-4
            // the smallest non-zero eigenvalue of D2^T D2: about 5e-6 of O(1) residuals here.
            double[] tiny = SmoothingSpline.Smooth(y, 1e-9);
            for (int i = 0; i < m; i++) Assert.AreEqual(line[i], tiny[i], 1e-4, $"r = 1e-9, sample {i}");
        }

        [Test]
        public void StraightLinesAreLeftAloneAtAnyR()
        {
            var y = new double[30];
            for (int i = 0; i < y.Length; i++) y[i] = 100 + 0.5 * i;
            foreach (double r in new[] { 1e-6, 0.01, 0.7 })
            {
                double[] f = SmoothingSpline.Smooth(y, r);
                for (int i = 0; i < y.Length; i++) Assert.AreEqual(y[i], f[i], 1e-9, $"r = {r}, sample {i}");
            }
        }

        [Test]
        public void ShortSignalsAreReturnedUnchanged()
        {
            Assert.That(SmoothingSpline.Smooth(new double[] { 3, -1 }, 0.01), Is.EqualTo(new double[] { 3, -1 }));
            Assert.That(SmoothingSpline.Smooth(new double[0]), Is.Empty);
        }

        [TestCase(-0.1)]
        [TestCase(1.5)]
        [TestCase(double.NaN)]
        public void ROutsideTheUnitIntervalThrows(double r)
        {
            var e = Assert.Throws<ArgumentOutOfRangeException>(() => SmoothingSpline.Smooth(new double[] { 1, 2, 3 }, r));
            Assert.AreEqual("r", e!.ParamName);
        }

        [Test]
        public void ResultLengthMustMatch()
        {
            Assert.Throws<ArgumentException>(() => SmoothingSpline.Smooth(new double[] { 1, 2, 3 }, 0.01, new double[2]));
        }

        /// <summary>Piecewise-constant "posture segments" with a trend, like Eq. 12's output.</summary>
        static double[] Steps(int m)
        {
            var y = new double[m];
            for (int i = 0; i < m; i++) y[i] = 0.02 * i + ((i / 7) % 3 == 0 ? 1.0 : -0.5) + 0.3 * Math.Sin(i);
            return y;
        }

        static double[] Line(double[] y)
        {
            int m = y.Length;
            double mx = (m - 1) / 2.0, my = 0;
            foreach (double v in y) my += v;
            my /= m;
            double sxy = 0, sxx = 0;
            for (int i = 0; i < m; i++) { sxy += (i - mx) * (y[i] - my); sxx += (i - mx) * (i - mx); }
            var line = new double[m];
            for (int i = 0; i < m; i++) line[i] = my + sxy / sxx * (i - mx);
            return line;
        }
    }
}

using System;
using MathNet.Numerics.Interpolation;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Numerics
{
    public class CueSplineTests
    {
        // The fitter solves the same natural spline equations as MathNet by another elimination order:
        // agreement to a few hundred roundings of O(1) values.
        const double SplineAgreement = 1e-10;
        // Least-squares fits go through a Cholesky solve of normal equations (condition ~1e3 here).
        const double LeastSquaresExactness = 1e-9;

        [TestCase(3.0, 600, 60.0, 30)]
        [TestCase(2.25, 600, 60.0, 23)]  // 22.5 cues: half away from zero
        [TestCase(0.1, 600, 60.0, 4)]    // 1 cue: at least 4
        [TestCase(15.0, 600, 60.0, 150)] // exactly m / 4
        [TestCase(20.0, 600, 60.0, 150)] // capped at m / 4
        [TestCase(3.0, 10, 60.0, 4)]     // m / 4 = 2 < 4: the minimum wins
        [TestCase(3.0, 3, 60.0, 3)]      // never more cues than frames
        [TestCase(3.0, 2, 60.0, 2)]
        public void CueCountRoundsAndClamps(double omega, int m, double fs, int expected)
        {
            Assert.AreEqual(expected, CueSpline.CueCount(omega, m, fs));
        }

        [Test]
        public void CueFramesAreRoundedLinspaceWithBothEnds()
        {
            // linspace(0, 599, 30) has step 599 / 29 = 20.655...
            int[] cues = CueSpline.CueFrames(3.0, 600, 60);
            Assert.AreEqual(30, cues.Length);
            Assert.That(new[] { cues[0], cues[1], cues[2], cues[3], cues[28], cues[29] }, Is.EqualTo(new[] { 0, 21, 41, 62, 578, 599 }));
            for (int i = 1; i < cues.Length; i++) Assert.That(cues[i], Is.GreaterThan(cues[i - 1]));
            // linspace(0, 9, 5) = 0, 2.25, 4.5, 6.75, 9: 4.5 rounds up.
            Assert.That(CueSpline.CueFrames(5, 10), Is.EqualTo(new[] { 0, 2, 5, 7, 9 }));
            Assert.AreEqual(3.0, CueSpline.Omega(30, 600, 60), 1e-15);
        }

        [Test]
        public void InterpolatingSplinePassesThroughTheCuesAndEqualsMathNet()
        {
            double[] y = Signal(300, 60, wiggle: 0.3);
            int[] cues = CueSpline.CueFrames(4.0, y.Length, 60);
            var approx = new double[y.Length];
            new CueSplineFitter(y.Length, cues, CueFit.Interpolating).Fit(y, approx);
            foreach (int c in cues) Assert.AreEqual(y[c], approx[c], SplineAgreement, $"cue {c}");

            var spline = CubicSpline.InterpolateNaturalSorted(Array.ConvertAll(cues, c => (double)c), Array.ConvertAll(cues, c => y[c]));
            for (int f = 0; f < y.Length; f++) Assert.AreEqual(spline.Interpolate(f), approx[f], SplineAgreement, $"frame {f}");
        }

        [Test]
        public void LeastSquaresEqualsTheUnitVectorBasisSolution()
        {
            // The brief's construction: the natural spline is linear in its knot values, so its m x n basis comes from
            // interpolating unit vectors; the least-squares knot values solve the normal equations of that basis.
            double[] y = Signal(240, 60, wiggle: 0.4);
            int[] cues = CueSpline.CueFrames(3.0, y.Length, 60);
            int m = y.Length, n = cues.Length;
            var basis = MathNet.Numerics.LinearAlgebra.Matrix<double>.Build.Dense(m, n);
            var x = Array.ConvertAll(cues, c => (double)c);
            for (int j = 0; j < n; j++)
            {
                var unit = new double[n];
                unit[j] = 1;
                var s = CubicSpline.InterpolateNaturalSorted(x, unit);
                for (int f = 0; f < m; f++) basis[f, j] = s.Interpolate(f);
            }
            var knots = basis.TransposeThisAndMultiply(basis).Cholesky().Solve(basis.TransposeThisAndMultiply(MathNet.Numerics.LinearAlgebra.Vector<double>.Build.Dense(y)));
            var expected = basis * knots;

            var approx = new double[m];
            new CueSplineFitter(m, cues, CueFit.LeastSquares).Fit(y, approx);
            for (int f = 0; f < m; f++) Assert.AreEqual(expected[f], approx[f], LeastSquaresExactness, $"frame {f}");
        }

        [Test]
        public void LeastSquaresReproducesEveryNaturalSplineOnItsKnotsAndEveryLine()
        {
            // The natural cubic spline space: lines and splines with S'' = 0 at both ends. A general cubic polynomial
            // is not in it (its second derivative does not vanish at the ends), so it is not reproduced exactly.
            const int m = 200;
            int[] cues = CueSpline.CueFrames(11, m);
            var fitter = new CueSplineFitter(m, cues, CueFit.LeastSquares);
            var rng = new Random(7);
            var knotValues = new double[cues.Length];
            for (int i = 0; i < knotValues.Length; i++) knotValues[i] = rng.NextDouble() * 4 - 2;
            var spline = CubicSpline.InterpolateNaturalSorted(Array.ConvertAll(cues, c => (double)c), knotValues);
            var y = new double[m];
            for (int f = 0; f < m; f++) y[f] = spline.Interpolate(f);
            var approx = new double[m];
            fitter.Fit(y, approx);
            for (int f = 0; f < m; f++) Assert.AreEqual(y[f], approx[f], LeastSquaresExactness, $"spline, frame {f}");

            for (int f = 0; f < m; f++) y[f] = 5 - 0.03 * f;
            fitter.Fit(y, y); // in place
            for (int f = 0; f < m; f++) Assert.AreEqual(5 - 0.03 * f, y[f], LeastSquaresExactness, $"line, frame {f}");
        }

        [TestCase(2)]
        [TestCase(3)]
        [TestCase(4)]
        public void FewCuesStillFit(int cueCount)
        {
            const int m = 40;
            var y = new double[m];
            for (int f = 0; f < m; f++) y[f] = 1 + 0.25 * f;
            foreach (CueFit fit in new[] { CueFit.Interpolating, CueFit.LeastSquares })
            {
                var approx = new double[m];
                new CueSplineFitter(m, CueSpline.CueFrames(cueCount, m), fit).Fit(y, approx);
                for (int f = 0; f < m; f++) Assert.AreEqual(y[f], approx[f], LeastSquaresExactness, $"{fit}, frame {f}");
            }
        }

        [Test]
        public void LeastSquaresSeparatesAn8HzWiggleBetterThanInterpolation()
        {
            // A 10 s walk-like signal (0.9 Hz and its harmonic) plus an 8 Hz wiggle at fs = 60. Interpolation keeps
            // whatever the wiggle is at each cue, aliasing it into Y_approx; least squares averages it out.
            const int m = 600;
            const double fs = 60;
            double[] low = Signal(m, fs, wiggle: 0);
            double[] y = Signal(m, fs, wiggle: 0.3);
            var approx = new double[m];
            double bestInterpolating = -1, bestLeastSquares = -1;
            // The conventions' omega grid, 0.5..15 Hz in steps of 0.25.
            for (int step = 0; step <= 58; step++)
            {
                double omega = 0.5 + 0.25 * step;
                int[] cues = CueSpline.CueFrames(omega, m, fs);
                new CueSplineFitter(m, cues, CueFit.Interpolating).Fit(y, approx);
                double interpolating = Correlation.Pearson(approx, low);
                new CueSplineFitter(m, cues, CueFit.LeastSquares).Fit(y, approx);
                double leastSquares = Correlation.Pearson(approx, low);
                TestContext.WriteLine($"omega {omega} Hz: rho(Y_approx, low) interpolating {interpolating:0.0000}, least squares {leastSquares:0.0000}");
                Assert.That(leastSquares, Is.GreaterThan(interpolating), $"omega {omega} Hz");
                bestInterpolating = Math.Max(bestInterpolating, interpolating);
                bestLeastSquares = Math.Max(bestLeastSquares, leastSquares);
            }
            TestContext.WriteLine($"best over the grid: interpolating {bestInterpolating:0.0000}, least squares {bestLeastSquares:0.0000}");
            // Once the cues resolve the low part, least squares is nearly the low part itself; interpolation is not.
            Assert.That(bestLeastSquares, Is.GreaterThan(0.999));
            Assert.That(bestInterpolating, Is.LessThan(0.99));
        }

        [Test]
        public void BadCuesAndLengthsThrow()
        {
            Assert.Throws<ArgumentException>(() => new CueSplineFitter(10, new[] { 1, 5, 9 }, CueFit.Interpolating));
            Assert.Throws<ArgumentException>(() => new CueSplineFitter(10, new[] { 0, 5, 5, 9 }, CueFit.LeastSquares));
            Assert.Throws<ArgumentException>(() => new CueSplineFitter(10, new[] { 0, 8 }, CueFit.LeastSquares));
            var fitter = new CueSplineFitter(10, new[] { 0, 4, 9 }, CueFit.Interpolating);
            Assert.Throws<ArgumentException>(() => fitter.Fit(new double[9], new double[10]));
            Assert.Throws<ArgumentOutOfRangeException>(() => CueSpline.CueFrames(11, 10));
            Assert.Throws<ArgumentOutOfRangeException>(() => CueSpline.CueCount(0, 100, 60));
        }

        /// <summary>A walk-like DOF: 0.9 Hz and its harmonic, plus an optional 8 Hz wiggle of the given amplitude.</summary>
        internal static double[] Signal(int m, double fs, double wiggle)
        {
            var y = new double[m];
            for (int f = 0; f < m; f++)
            {
                double t = f / fs;
                y[f] = Math.Sin(2 * Math.PI * 0.9 * t) + 0.5 * Math.Sin(2 * Math.PI * 1.8 * t + 1) + wiggle * Math.Sin(2 * Math.PI * 8 * t + 0.3);
            }
            return y;
        }
    }
}

using System;

namespace MotionStyle.Authoring.Signal
{
    /// <summary>Pearson correlation (Eq. 2 of Etemad and Arya).</summary>
    public static class Correlation
    {
        /// <summary>Signals whose variance is below this (in squared signal units) count as constant.</summary>
        public const double ConstantVariance = 1e-12;

        /// <summary>
        /// Pearson's correlation of two equal-length signals, in [-1, 1]. Returns 0 (never NaN) when either
        /// signal is constant or shorter than 2 samples. Allocation-free.
        /// </summary>
        /// <exception cref="ArgumentException">The lengths differ.</exception>
        public static double Pearson(ReadOnlySpan<double> x, ReadOnlySpan<double> y)
        {
            if (x.Length != y.Length)
                throw new ArgumentException($"Signals must have the same length ({x.Length} vs {y.Length}).", nameof(y));
            int n = x.Length;
            if (n < 2) return 0;
            double mx = 0, my = 0;
            for (int i = 0; i < n; i++) { mx += x[i]; my += y[i]; }
            mx /= n; my /= n;
            double sxy = 0, sxx = 0, syy = 0;
            for (int i = 0; i < n; i++)
            {
                double dx = x[i] - mx, dy = y[i] - my;
                sxy += dx * dy; sxx += dx * dx; syy += dy * dy;
            }
            if (sxx <= ConstantVariance * n || syy <= ConstantVariance * n) return 0;
            double r = sxy / Math.Sqrt(sxx * syy);
            return r > 1 ? 1 : r < -1 ? -1 : r;
        }
    }
}

using System;
using System.Numerics;

namespace MotionStyle.Authoring.Numerics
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

        /// <summary>
        /// <see cref="Pearson"/> of <c>Vector&lt;double&gt;.Count</c> pairs at once (lane l of every element is pair l) into
        /// <paramref name="r"/> (at least Vector&lt;double&gt;.Count long): lane by lane the same operations in the same order, so the same bits.
        /// </summary>
        public static void PearsonLanes(ReadOnlySpan<Vector<double>> x, ReadOnlySpan<Vector<double>> y, Span<double> r) =>
            PearsonLanes(x, new CentredLanes(y), r);

        /// <summary>
        /// <see cref="PearsonLanes(ReadOnlySpan{Vector{double}}, ReadOnlySpan{Vector{double}}, Span{double})"/> with y's
        /// side (its deviations from its mean and their sum of squares, which do not depend on x) computed once, for
        /// many x correlated with one y (the omega search: every omega's fit against the aligned neutral). The same bits.
        /// </summary>
        internal static void PearsonLanes(ReadOnlySpan<Vector<double>> x, CentredLanes y, Span<double> r)
        {
            if (x.Length != y.Length)
                throw new ArgumentException($"Signals must have the same length ({x.Length} vs {y.Length}).", nameof(y));
            int n = x.Length, lanes = Vector<double>.Count;
            if (r.Length < lanes) throw new ArgumentException($"Room for {lanes} correlations is needed, {r.Length} given.", nameof(r));
            if (n < 2) { r.Slice(0, lanes).Clear(); return; }
            Vector<double> mx = Vector<double>.Zero;
            for (int i = 0; i < n; i++) mx += x[i];
            mx /= new Vector<double>(n);
            ReadOnlySpan<Vector<double>> dy = y.Deviations;
            Vector<double> sxy = Vector<double>.Zero, sxx = Vector<double>.Zero, syy = y.SumSquares;
            for (int i = 0; i < n; i++)
            {
                Vector<double> dx = x[i] - mx;
                sxy += dx * dy[i]; sxx += dx * dx;
            }
            for (int l = 0; l < lanes; l++)
            {
                double xx = sxx[l], yy = syy[l];
                if (xx <= ConstantVariance * n || yy <= ConstantVariance * n) { r[l] = 0; continue; }
                double c = sxy[l] / Math.Sqrt(xx * yy);
                r[l] = c > 1 ? 1 : c < -1 ? -1 : c;
            }
        }
    }
}


using System;
using System.Buffers;

namespace MotionStyle.Authoring.Numerics
{
    /// <summary>
    /// The cubic smoothing spline of Eq. 13 in discrete form over frame indices (beta = gamma = 1):
    /// f minimises r |f - y|^2 + (1 - r) |D2 f|^2, i.e. solves (r I + (1 - r) D2^T D2) f = r y with D2 the
    /// (m - 2) x m second difference. Used to smooth the per-segment posture offsets (Eq. 12).
    /// </summary>
    public static class SmoothingSpline
    {
        /// <summary>The paper's smoothing parameter r (0.01, with frame index as the abscissa).</summary>
        public const double DefaultR = 0.01;

        /// <summary>
        /// The smoothed signal. r = 1 returns y; r = 0 returns the least-squares straight line through y (the limit
        /// r -> 0); fewer than 3 samples are returned unchanged. Units are those of y.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="r"/> is not in [0, 1].</exception>
        public static double[] Smooth(ReadOnlySpan<double> y, double r = DefaultR)
        {
            var result = new double[y.Length];
            Smooth(y, r, result);
            return result;
        }

        /// <summary>
        /// Writes the smoothed signal into <paramref name="result"/> (may not overlap <paramref name="y"/>). O(m):
        /// an LDL^T solve of the pentadiagonal system; the workspace comes from the shared array pool.
        /// See <see cref="Smooth(ReadOnlySpan{double}, double)"/> for the edge cases.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="r"/> is not in [0, 1].</exception>
        /// <exception cref="ArgumentException">The result length differs from the input's.</exception>
        public static void Smooth(ReadOnlySpan<double> y, double r, Span<double> result)
        {
            if (!(r >= 0 && r <= 1)) throw new ArgumentOutOfRangeException(nameof(r), r, "Smoothing parameter r must be in [0, 1].");
            if (result.Length != y.Length)
                throw new ArgumentException($"Result has {result.Length} samples, input {y.Length}.", nameof(result));
            int m = y.Length;
            if (m < 3 || r == 1)
            {
                y.CopyTo(result);
                return;
            }

            // D2 annihilates straight lines, so f = line(y) + g with (r I + (1 - r) D2^T D2) g = r (y - line(y)).
            // Splitting the line off keeps the solve accurate for tiny r, where the matrix's smallest eigenvalues
            // (those of straight lines) are r itself.
            FitLine(y, out double mean, out double slope, out double centre);
            for (int i = 0; i < m; i++) result[i] = y[i] - (mean + slope * (i - centre));
            if (r > 0)
            {
                double[] work = ArrayPool<double>.Shared.Rent(3 * m);
                try
                {
                    if (!SolvePentadiagonal(result, r, work))
                        result.Clear(); // only for r so small the matrix is numerically singular: the r -> 0 limit
                }
                finally
                {
                    ArrayPool<double>.Shared.Return(work);
                }
            }
            else
            {
                result.Clear();
            }
            for (int i = 0; i < m; i++) result[i] += mean + slope * (i - centre);
        }

        /// <summary>
        /// Replaces x (holding the residual e) by the solution g of (r I + (1 - r) D2^T D2) g = r e, by LDL^T of the
        /// symmetric pentadiagonal matrix: no square roots, O(m). False if a pivot is not positive.
        /// </summary>
        static bool SolvePentadiagonal(Span<double> x, double r, double[] work)
        {
            int m = x.Length;
            double c = 1 - r;
            Span<double> d = work.AsSpan(0, m), e = work.AsSpan(m, m), f = work.AsSpan(2 * m, m);
            for (int i = 0; i < m; i++)
            {
                // Row i of D2^T D2: D2 rows k = i-2..i (within 0..m-3) hold 1, -2, 1 at columns k..k+2.
                double a = r + c * (Covers(i - 2, m) + 4 * Covers(i - 1, m) + Covers(i, m));
                double b = i + 1 < m ? c * (-2 * Covers(i - 1, m) - 2 * Covers(i, m)) : 0;
                double cc = i + 2 < m ? c * Covers(i, m) : 0;
                double di = a;
                if (i >= 1) di -= e[i - 1] * e[i - 1] * d[i - 1];
                if (i >= 2) di -= f[i - 2] * f[i - 2] * d[i - 2];
                if (!(di > 0)) return false;
                double bi = b;
                if (i >= 1) bi -= f[i - 1] * e[i - 1] * d[i - 1];
                double inverse = 1 / di;
                d[i] = di;
                e[i] = bi * inverse;
                f[i] = cc * inverse;
            }
            for (int i = 0; i < m; i++)
            {
                double z = r * x[i];
                if (i >= 1) z -= e[i - 1] * x[i - 1];
                if (i >= 2) z -= f[i - 2] * x[i - 2];
                x[i] = z;
            }
            for (int i = 0; i < m; i++) x[i] /= d[i];
            for (int i = m - 1; i >= 0; i--)
            {
                double z = x[i];
                if (i + 1 < m) z -= e[i] * x[i + 1];
                if (i + 2 < m) z -= f[i] * x[i + 2];
                x[i] = z;
            }
            return true;
        }

        /// <summary>1 if row k of D2 exists (0 &lt;= k &lt;= m - 3), else 0.</summary>
        static double Covers(int k, int m) => k >= 0 && k <= m - 3 ? 1 : 0;

        static void FitLine(ReadOnlySpan<double> y, out double mean, out double slope, out double centre)
        {
            int m = y.Length;
            centre = (m - 1) / 2.0;
            mean = 0;
            for (int i = 0; i < m; i++) mean += y[i];
            mean /= m;
            double sxy = 0, sxx = 0;
            for (int i = 0; i < m; i++)
            {
                double dx = i - centre;
                sxy += dx * (y[i] - mean);
                sxx += dx * dx;
            }
            slope = sxx > 0 ? sxy / sxx : 0;
        }
    }
}

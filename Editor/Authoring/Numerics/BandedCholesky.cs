using System;
using System.Numerics;

namespace MotionStyle.Authoring.Numerics
{
    /// <summary>
    /// In-place Cholesky factorisation and solve of a symmetric positive definite band matrix. Storage: row i's lower
    /// band at <c>band[i * (p + 1) + k] = A[i, i - k]</c>, k = 0..p (p the half bandwidth); entries with i - k &lt; 0
    /// are ignored. O(n p^2) to factor, O(n p) to solve, no allocation.
    /// </summary>
    internal static class BandedCholesky
    {
        /// <summary>Replaces the band of A by that of L (A = L L^T). False when a pivot is not positive (A not numerically SPD).</summary>
        public static bool Factor(Span<double> band, int n, int p)
        {
            int w = p + 1;
            for (int i = 0; i < n; i++)
            {
                int j0 = Math.Max(0, i - p);
                for (int j = j0; j <= i; j++)
                {
                    double sum = band[i * w + (i - j)];
                    // Columns k below both rows' band starts are zero in L.
                    for (int k = Math.Max(j0, j - p); k < j; k++)
                        sum -= band[i * w + (i - k)] * band[j * w + (j - k)];
                    if (j == i)
                    {
                        if (!(sum > 0)) return false;
                        band[i * w] = Math.Sqrt(sum);
                    }
                    else
                    {
                        band[i * w + (i - j)] = sum / band[j * w];
                    }
                }
            }
            return true;
        }

        /// <summary>Solves L L^T x = b in place (<paramref name="x"/> holds b on entry) using a band factored by <see cref="Factor"/>.</summary>
        public static void Solve(ReadOnlySpan<double> band, int n, int p, Span<double> x)
        {
            int w = p + 1;
            for (int i = 0; i < n; i++)
            {
                double sum = x[i];
                for (int k = Math.Max(0, i - p); k < i; k++) sum -= band[i * w + (i - k)] * x[k];
                x[i] = sum / band[i * w];
            }
            for (int i = n - 1; i >= 0; i--)
            {
                double sum = x[i];
                int kEnd = Math.Min(n - 1, i + p);
                for (int k = i + 1; k <= kEnd; k++) sum -= band[k * w + (k - i)] * x[k];
                x[i] = sum / band[i * w];
            }
        }

        /// <summary>
        /// <see cref="Solve"/> of <c>Vector&lt;double&gt;.Count</c> right-hand sides at once (lane l of every x[i] is one):
        /// lane by lane the same operations in the same order, so the same bits. The solve is a chain of dependent
        /// multiply-subtract-divide steps, so lanes run in the time of about one.
        /// </summary>
        public static void SolveLanes(ReadOnlySpan<double> band, int n, int p, Span<Vector<double>> x)
        {
            int w = p + 1;
            for (int i = 0; i < n; i++)
            {
                Vector<double> sum = x[i];
                for (int k = Math.Max(0, i - p); k < i; k++) sum -= new Vector<double>(band[i * w + (i - k)]) * x[k];
                x[i] = sum / new Vector<double>(band[i * w]);
            }
            for (int i = n - 1; i >= 0; i--)
            {
                Vector<double> sum = x[i];
                int kEnd = Math.Min(n - 1, i + p);
                for (int k = i + 1; k <= kEnd; k++) sum -= new Vector<double>(band[k * w + (k - i)]) * x[k];
                x[i] = sum / new Vector<double>(band[i * w]);
            }
        }
    }
}

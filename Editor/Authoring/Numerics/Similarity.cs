using System;

namespace MotionStyle.Authoring.Numerics
{
    /// <summary>The weighted similarity index G of Eq. 3 (Etemad and Arya), normalised by the weight sum.</summary>
    public static class Similarity
    {
        /// <summary>
        /// G = sum(u_i rho_i) / sum(u_i) over DOFs, rho the Pearson correlation of DOF i of <paramref name="a"/> and
        /// <paramref name="b"/> (Eq. 2; 0 for a constant signal). In [-1, 1]; 0 when the weights sum to 0.
        /// DOFs of weight 0 are not read.
        /// </summary>
        /// <param name="a">Signals, DOF-major (<c>a[dof][frame]</c>).</param>
        /// <param name="b">Signals of the same shape as <paramref name="a"/>.</param>
        /// <param name="weights">Per-DOF weights u, finite and non-negative.</param>
        /// <exception cref="ArgumentException">DOF counts or signal lengths differ, or a weight is negative or not finite.</exception>
        public static double Weighted(double[][] a, double[][] b, double[] weights)
        {
            Validate(a, b, weights);
            return Sum(a, b, weights, 0, -1);
        }

        /// <summary>
        /// G over the frame range [<paramref name="start"/>, start + <paramref name="length"/>) of both inputs, which
        /// may differ in length as long as both hold the range. Same conventions as
        /// <see cref="Weighted(double[][], double[][], double[])"/>.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">The range is not inside every signal.</exception>
        /// <exception cref="ArgumentException">DOF counts differ, or a weight is negative or not finite.</exception>
        public static double Weighted(double[][] a, double[][] b, double[] weights, int start, int length)
        {
            Validate(a, b, weights);
            if (start < 0) throw new ArgumentOutOfRangeException(nameof(start), start, "Start frame cannot be negative.");
            if (length < 0) throw new ArgumentOutOfRangeException(nameof(length), length, "Length cannot be negative.");
            return Sum(a, b, weights, start, length);
        }

        static double Sum(double[][] a, double[][] b, double[] weights, int start, int length)
        {
            double num = 0, den = 0;
            for (int d = 0; d < a.Length; d++)
            {
                double u = weights[d];
                if (u == 0) continue;
                ReadOnlySpan<double> x = a[d], y = b[d];
                if (length >= 0)
                {
                    if (start + length > x.Length || start + length > y.Length)
                        throw new ArgumentOutOfRangeException(nameof(length), length,
                            $"Frames {start}..{start + length - 1} are outside DOF {d} ({x.Length} and {y.Length} frames).");
                    x = x.Slice(start, length);
                    y = y.Slice(start, length);
                }
                num += u * Correlation.Pearson(x, y);
                den += u;
            }
            return den > 0 ? num / den : 0;
        }

        static void Validate(double[][] a, double[][] b, double[] weights)
        {
            if (a == null) throw new ArgumentNullException(nameof(a));
            if (b == null) throw new ArgumentNullException(nameof(b));
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            if (a.Length != b.Length || weights.Length != a.Length)
                throw new ArgumentException($"DOF counts differ: {a.Length} and {b.Length} signals, {weights.Length} weights.", nameof(b));
            for (int d = 0; d < weights.Length; d++)
                if (!(weights[d] >= 0) || double.IsInfinity(weights[d]))
                    throw new ArgumentException($"Weight {d} is {weights[d]}; weights must be finite and non-negative.", nameof(weights));
        }
    }
}

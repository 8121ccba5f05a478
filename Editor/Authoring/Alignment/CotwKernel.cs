using System;
using System.Numerics;
using System.Runtime.InteropServices;
using MotionStyle.Authoring.Numerics;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// The inner loop of CoTW: the weighted sum of correlations between centred reference points and sample values
    /// interpolated at given positions, for every DOF at once. Data are frame-major with a DOF stride that is a multiple
    /// of <see cref="Lanes"/>, so one frame of a block of DOFs is one contiguous run: SIMD where the runtime accelerates
    /// <see cref="Vector{T}"/> (.NET), unrolled scalar code otherwise (Unity's Mono and IL2CPP). The two paths agree
    /// to rounding (they sum in different orders); <see cref="CotwKernelPath.Scalar"/> runs the scalar one on .NET too
    /// (CotwCumulativeSlackTests runs both), or run the tests with DOTNET_EnableHWIntrinsic=0.
    /// </summary>
    internal static class CotwKernel
    {
        static readonly bool Simd = Vector.IsHardwareAccelerated && Vector<double>.Count >= 2 && Vector<double>.Count <= 8;

        /// <summary>DOF stride multiple: 4 (the scalar unroll), or the SIMD width when that is larger.</summary>
        public static readonly int Lanes = Simd ? Math.Max(4, Vector<double>.Count) : 4;

        /// <summary>
        /// Sum over DOFs d of scale[d] * S_xy / sqrt(S_ss): x the centred reference <paramref name="y"/> (rows of
        /// <paramref name="stride"/> from <paramref name="yBase"/>), s the sample at point t interpolated between
        /// frame-major offsets index[t] and index[t] + stride with fraction[t]. A DOF whose interpolated values are
        /// constant contributes 0, as in <see cref="Correlation.Pearson"/>. <paramref name="scalarOnly"/> forces the scalar code.
        /// </summary>
        public static double WeightedCorrelation(double[] sample, int stride, int[] index, double[] fraction, int count,
            double[] y, int yBase, double[] scale, int scaleBase, bool scalarOnly = false)
        {
            double threshold = Correlation.ConstantVariance * count, invCount = 1.0 / count;
            // The stride is a multiple of 4 on either path, so the scalar code can always run (CotwKernelPath.Scalar).
            if (Simd && !scalarOnly)
                return Vectorised(sample, stride, index, fraction, count, y, yBase, scale, scaleBase, invCount, threshold);
            double total = 0;
            for (int d = 0; d < stride; d += 4)
            {
                if (scale[scaleBase + d] == 0 && scale[scaleBase + d + 1] == 0 && scale[scaleBase + d + 2] == 0 && scale[scaleBase + d + 3] == 0)
                    continue; // constant reference segments or padding only
                total += Scalar4(sample, stride, index, fraction, count, y, yBase + d, scale, scaleBase + d, d, invCount, threshold);
            }
            return total;
        }

        static double Vectorised(double[] sample, int stride, int[] index, double[] fraction, int count, double[] y, int yBase,
            double[] scale, int scaleBase, double invCount, double threshold)
        {
            // Offsets are multiples of the vector width (the stride is a multiple of Lanes), so the arrays can be
            // read as vectors directly.
            int width = Vector<double>.Count, strideV = stride / width;
            ReadOnlySpan<Vector<double>> s = MemoryMarshal.Cast<double, Vector<double>>(sample);
            ReadOnlySpan<Vector<double>> yv = MemoryMarshal.Cast<double, Vector<double>>(y);
            ReadOnlySpan<Vector<double>> w = MemoryMarshal.Cast<double, Vector<double>>(scale);
            var limit = new Vector<double>(threshold);
            Vector<double> total = Vector<double>.Zero;
            int d = 0;
            // Two DOF blocks per pass share the index and fraction loads and give six independent add chains.
            for (; d + 1 < strideV; d += 2)
            {
                Vector<double> sum = Vector<double>.Zero, squares = Vector<double>.Zero, cross = Vector<double>.Zero;
                Vector<double> sum2 = Vector<double>.Zero, squares2 = Vector<double>.Zero, cross2 = Vector<double>.Zero;
                int yo = yBase / width + d;
                for (int t = 0; t < count; t++, yo += strideV)
                {
                    int a = index[t] / width + d;
                    var f = new Vector<double>(fraction[t]);
                    Vector<double> lo = s[a], lo2 = s[a + 1];
                    var v = lo + (s[a + strideV] - lo) * f;
                    var v2 = lo2 + (s[a + strideV + 1] - lo2) * f;
                    sum += v;
                    squares += v * v;
                    cross += yv[yo] * v;
                    sum2 += v2;
                    squares2 += v2 * v2;
                    cross2 += yv[yo + 1] * v2;
                }
                total += Terms(sum, squares, cross, w[scaleBase / width + d], invCount, limit)
                       + Terms(sum2, squares2, cross2, w[scaleBase / width + d + 1], invCount, limit);
            }
            if (d < strideV)
            {
                Vector<double> sum = Vector<double>.Zero, squares = Vector<double>.Zero, cross = Vector<double>.Zero;
                int yo = yBase / width + d;
                for (int t = 0; t < count; t++, yo += strideV)
                {
                    int a = index[t] / width + d;
                    Vector<double> lo = s[a];
                    var v = lo + (s[a + strideV] - lo) * fraction[t];
                    sum += v;
                    squares += v * v;
                    cross += yv[yo] * v;
                }
                total += Terms(sum, squares, cross, w[scaleBase / width + d], invCount, limit);
            }
            return Vector.Dot(total, Vector<double>.One);
        }

        /// <summary>scale * S_xy / sqrt(S_ss) per lane, 0 where the interpolated values are constant (or padding).</summary>
        static Vector<double> Terms(Vector<double> sum, Vector<double> squares, Vector<double> cross, Vector<double> scale, double invCount, Vector<double> limit)
        {
            var sss = squares - sum * sum * invCount;
            var valid = Vector.GreaterThan(sss, limit);
            return Vector.ConditionalSelect(valid, scale * cross / Vector.SquareRoot(Vector.ConditionalSelect(valid, sss, Vector<double>.One)), Vector<double>.Zero);
        }

        static double Scalar4(double[] s, int stride, int[] index, double[] fraction, int count, double[] y, int yo,
            double[] scale, int so, int d, double invCount, double threshold)
        {
            double s0 = 0, s1 = 0, s2 = 0, s3 = 0, q0 = 0, q1 = 0, q2 = 0, q3 = 0, c0 = 0, c1 = 0, c2 = 0, c3 = 0;
            for (int t = 0; t < count; t++, yo += stride)
            {
                int a = index[t] + d, b = a + stride;
                double f = fraction[t];
                double v0 = s[a] + (s[b] - s[a]) * f;
                double v1 = s[a + 1] + (s[b + 1] - s[a + 1]) * f;
                double v2 = s[a + 2] + (s[b + 2] - s[a + 2]) * f;
                double v3 = s[a + 3] + (s[b + 3] - s[a + 3]) * f;
                s0 += v0; s1 += v1; s2 += v2; s3 += v3;
                q0 += v0 * v0; q1 += v1 * v1; q2 += v2 * v2; q3 += v3 * v3;
                c0 += y[yo] * v0; c1 += y[yo + 1] * v1; c2 += y[yo + 2] * v2; c3 += y[yo + 3] * v3;
            }
            return Term(scale[so], s0, q0, c0, invCount, threshold) + Term(scale[so + 1], s1, q1, c1, invCount, threshold)
                 + Term(scale[so + 2], s2, q2, c2, invCount, threshold) + Term(scale[so + 3], s3, q3, c3, invCount, threshold);
        }

        static double Term(double scale, double sum, double sumSquares, double cross, double invCount, double threshold)
        {
            if (scale == 0) return 0;
            double sss = sumSquares - sum * sum * invCount;
            return sss > threshold ? scale * cross / Math.Sqrt(sss) : 0;
        }
    }
}

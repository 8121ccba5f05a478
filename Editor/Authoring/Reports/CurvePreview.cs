using System;
using System.Collections.Generic;

namespace MotionStyle.Authoring.Reports
{
    /// <summary>A signal reduced for drawing: x (seconds, Hz or frames) and y per point, plus the y range.</summary>
    public sealed class PreviewSeries
    {
        internal PreviewSeries(double[] x, double[] y)
        {
            X = x; Y = y;
            double min = y.Length > 0 ? double.MaxValue : 0, max = y.Length > 0 ? double.MinValue : 0;
            foreach (double v in y) { if (v < min) min = v; if (v > max) max = v; }
            MinY = min; MaxY = max;
        }

        /// <summary>Abscissae, ascending.</summary>
        public double[] X { get; }
        /// <summary>Values.</summary>
        public double[] Y { get; }
        /// <summary>Smallest value (0 when empty).</summary>
        public double MinY { get; }
        /// <summary>Largest value (0 when empty).</summary>
        public double MaxY { get; }
        /// <summary>Number of points.</summary>
        public int Count => Y.Length;
    }

    /// <summary>
    /// Small curve previews (inspector, window): signals decimated to a few hundred points by keeping each bucket's
    /// minimum and maximum, so peaks survive, and columns of the SF set's frame-major matrices.
    /// </summary>
    public static class CurvePreview
    {
        /// <summary>Default point budget of a preview.</summary>
        public const int DefaultMaxPoints = 256;

        /// <summary>
        /// <paramref name="values"/> at x = x0 + i * dx, reduced to at most <paramref name="maxPoints"/> points (min-max
        /// decimation: both ends and every bucket's extremes kept, in x order). Non-finite values are skipped.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="maxPoints"/> is below 4.</exception>
        public static PreviewSeries Decimate(IReadOnlyList<double> values, double x0, double dx, int maxPoints = DefaultMaxPoints)
        {
            if (values == null) throw new ArgumentNullException(nameof(values));
            if (maxPoints < 4) throw new ArgumentOutOfRangeException(nameof(maxPoints), maxPoints, "A preview needs at least 4 points.");
            var xs = new List<double>();
            var ys = new List<double>();
            int n = values.Count;
            void Add(int i)
            {
                double v = values[i];
                if (double.IsNaN(v) || double.IsInfinity(v)) return;
                xs.Add(x0 + i * dx);
                ys.Add(v);
            }
            if (n <= maxPoints)
            {
                for (int i = 0; i < n; i++) Add(i);
                return new PreviewSeries(xs.ToArray(), ys.ToArray());
            }
            Add(0);
            int buckets = (maxPoints - 2) / 2;
            for (int b = 0; b < buckets; b++)
            {
                int start = 1 + (int)((long)b * (n - 2) / buckets);
                int end = 1 + (int)((long)(b + 1) * (n - 2) / buckets);
                int lo = -1, hi = -1;
                for (int i = start; i < end; i++)
                {
                    double v = values[i];
                    if (double.IsNaN(v) || double.IsInfinity(v)) continue;
                    if (lo < 0 || v < values[lo]) lo = i;
                    if (hi < 0 || v > values[hi]) hi = i;
                }
                if (lo < 0) continue;
                if (lo == hi) Add(lo);
                else if (lo < hi) { Add(lo); Add(hi); }
                else { Add(hi); Add(lo); }
            }
            Add(n - 1);
            return new PreviewSeries(xs.ToArray(), ys.ToArray());
        }

        /// <summary>One DOF of a frame-major matrix (<c>[frame][dof]</c>, as the SF set stores movement and posture).</summary>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="dof"/> is outside some row.</exception>
        public static double[] Column(double[][] frameMajor, int dof)
        {
            if (frameMajor == null) throw new ArgumentNullException(nameof(frameMajor));
            var c = new double[frameMajor.Length];
            for (int f = 0; f < c.Length; f++)
            {
                double[] row = frameMajor[f];
                if (row == null || dof < 0 || dof >= row.Length) throw new ArgumentOutOfRangeException(nameof(dof), dof, $"Frame {f} has {row?.Length ?? 0} DOFs.");
                c[f] = row[dof];
            }
            return c;
        }
    }
}

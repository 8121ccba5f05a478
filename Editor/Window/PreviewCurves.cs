using MotionStyle.Authoring.Reports;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>A preview curve and the range to draw it in.</summary>
    sealed class PreviewCurve
    {
        public PreviewCurve(AnimationCurve curve, double minX, double maxX, double minY, double maxY)
        {
            Curve = curve; MinX = minX; MaxX = maxX; MinY = minY; MaxY = maxY;
        }

        public AnimationCurve Curve { get; }
        public double MinX { get; }
        public double MaxX { get; }
        public double MinY { get; }
        public double MaxY { get; }

        /// <summary>The CurveField range: x extent and y extent (padded when flat).</summary>
        public Rect Range(double minY, double maxY)
        {
            double height = maxY - minY;
            if (!(height > 1e-9)) { minY -= 0.5; height = 1; }
            double width = MaxX - MinX;
            if (!(width > 1e-9)) width = 1;
            return new Rect((float)MinX, (float)(minY - 0.05 * height), (float)width, (float)(1.1 * height));
        }

        public Rect Range() => Range(MinY, MaxY);

        /// <summary>A piecewise-linear curve through <paramref name="values"/> at x0 + i * dx, decimated for drawing.</summary>
        public static PreviewCurve Uniform(double[] values, double x0, double dx) => FromSeries(CurvePreview.Decimate(values, x0, dx));

        /// <summary>A piecewise-linear curve through points (x ascending).</summary>
        public static PreviewCurve Points(double[] x, double[] y) => FromXY(x, y);

        static PreviewCurve FromSeries(PreviewSeries s) => FromXY(s.X, s.Y);

        static PreviewCurve FromXY(double[] x, double[] y)
        {
            int n = System.Math.Min(x.Length, y.Length);
            var keys = new Keyframe[n];
            double min = n > 0 ? double.MaxValue : 0, max = n > 0 ? double.MinValue : 0;
            for (int i = 0; i < n; i++)
            {
                double inSlope = i > 0 ? (y[i] - y[i - 1]) / (x[i] - x[i - 1]) : 0;
                double outSlope = i < n - 1 ? (y[i + 1] - y[i]) / (x[i + 1] - x[i]) : 0;
                if (i == 0) inSlope = outSlope;
                if (i == n - 1) outSlope = inSlope;
                keys[i] = new Keyframe((float)x[i], (float)y[i], (float)inSlope, (float)outSlope);
                if (y[i] < min) min = y[i];
                if (y[i] > max) max = y[i];
            }
            return new PreviewCurve(new AnimationCurve(keys), n > 0 ? x[0] : 0, n > 0 ? x[n - 1] : 1, min, max);
        }
    }
}

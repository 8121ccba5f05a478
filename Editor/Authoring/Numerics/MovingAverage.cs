using System;

namespace MotionStyle.Authoring.Numerics
{
    /// <summary>
    /// Centred moving averages of a uniformly sampled signal. The two differ only at the ends, where a full window does
    /// not fit: <see cref="Truncated"/> averages what the window still covers (so an end sample leans inward), while
    /// <see cref="Shrinking"/> narrows the window symmetrically (so the ends stay centred and the first and last samples
    /// are kept as they are).
    /// </summary>
    public static class MovingAverage
    {
        /// <summary>
        /// y[i] = mean of x[max(0, i - radius) .. min(n - 1, i + radius)]. Radius 0 copies the signal.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">The radius is negative.</exception>
        public static double[] Truncated(ReadOnlySpan<double> x, int radius)
        {
            if (radius < 0) throw new ArgumentOutOfRangeException(nameof(radius), radius, "The radius cannot be negative.");
            var y = new double[x.Length];
            for (int i = 0; i < x.Length; i++)
            {
                int lo = Math.Max(0, i - radius), hi = Math.Min(x.Length - 1, i + radius);
                double sum = 0;
                for (int k = lo; k <= hi; k++) sum += x[k];
                y[i] = sum / (hi - lo + 1);
            }
            return y;
        }

        /// <summary>
        /// y[i] = mean of x[i - r .. i + r] with r = min(<paramref name="window"/> / 2, i, n - 1 - i): a window of
        /// <paramref name="window"/> frames (radius window / 2, so an even window acts as the odd one above it) that
        /// narrows symmetrically at the ends. Window 1 copies the signal. By prefix sums, so any window costs O(n).
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">The window is below 1.</exception>
        public static double[] Shrinking(ReadOnlySpan<double> x, int window)
        {
            if (window < 1) throw new ArgumentOutOfRangeException(nameof(window), window, "The window must be at least 1 frame.");
            int n = x.Length, radius = window / 2;
            var prefix = new double[n + 1];
            for (int i = 0; i < n; i++) prefix[i + 1] = prefix[i] + x[i];
            var y = new double[n];
            for (int i = 0; i < n; i++)
            {
                int r = Math.Min(radius, Math.Min(i, n - 1 - i));
                y[i] = (prefix[i + r + 1] - prefix[i - r]) / (2 * r + 1);
            }
            return y;
        }
    }
}

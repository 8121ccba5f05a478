using System;

namespace MotionStyle.Core.Signal
{
    /// <summary>Linear interpolation of a uniformly sampled signal at fractional frame positions.</summary>
    public static class LinearInterpolation
    {
        /// <summary>
        /// The signal's value at fractional frame <paramref name="frame"/>, linear between neighbouring frames and held
        /// constant beyond either end. A one-sample signal is constant.
        /// </summary>
        /// <exception cref="ArgumentException">The signal is empty.</exception>
        public static double At(ReadOnlySpan<double> signal, double frame)
        {
            int m = signal.Length;
            if (m == 0) throw new ArgumentException("Cannot interpolate an empty signal.", nameof(signal));
            if (!(frame > 0)) return signal[0]; // also NaN: a defined value beats propagating NaN into a warp
            if (frame >= m - 1) return signal[m - 1];
            int k = (int)frame;
            double f = frame - k;
            return signal[k] + f * (signal[k + 1] - signal[k]);
        }

        /// <summary>
        /// Samples <paramref name="signal"/> at every position in <paramref name="frames"/> (fractional frames, e.g. a
        /// warp path) into <paramref name="result"/>. Allocation-free.
        /// </summary>
        /// <exception cref="ArgumentException">The signal is empty, or the result length differs from the positions'.</exception>
        public static void AtFrames(ReadOnlySpan<double> signal, ReadOnlySpan<double> frames, Span<double> result)
        {
            if (result.Length != frames.Length)
                throw new ArgumentException($"Result has {result.Length} samples, positions {frames.Length}.", nameof(result));
            for (int i = 0; i < frames.Length; i++) result[i] = At(signal, frames[i]);
        }

        /// <summary>
        /// The inverse of <see cref="At"/> on a non-decreasing signal, and the only one in the package: the fractional
        /// frame at which it reaches <paramref name="value"/>, by binary search and linear interpolation; clamped to the
        /// ends (below the first sample: frame 0; at or above the last: the last frame; NaN: frame 0).
        /// <para>Convention for a held stretch (equal neighbouring samples): a value equal to the held one maps to the
        /// stretch's <em>last</em> frame, wherever the stretch lies, as "the last frame at which the signal is at or below
        /// the value". A sampled inverse cannot carry a held stretch (it becomes a jump between two samples), so a caller
        /// that needs the map itself keeps the forward map rather than inverting it twice (see
        /// <c>StyleApplication.ForTimelineOfClip</c>). The gait phase of a frame and the frame of a phase are this pair.</para>
        /// </summary>
        /// <exception cref="ArgumentException">The signal is empty.</exception>
        public static double FrameOf(ReadOnlySpan<double> nonDecreasing, double value)
        {
            ReadOnlySpan<double> p = nonDecreasing;
            if (p.Length == 0) throw new ArgumentException("Cannot invert an empty signal.", nameof(nonDecreasing));
            if (!(value >= p[0])) return 0;
            if (value >= p[p.Length - 1]) return p.Length - 1;
            int lo = 0, hi = p.Length - 1;
            while (hi - lo > 1)
            {
                int mid = (lo + hi) >> 1;
                if (p[mid] <= value) lo = mid; else hi = mid;
            }
            double span = p[hi] - p[lo];
            return span > 0 ? lo + (value - p[lo]) / span : lo;
        }
    }
}

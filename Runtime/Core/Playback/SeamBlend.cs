using System;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Makes an open table (samples at k / (n - 1), both ends included) loop without a jump: the mismatch between
    /// the last and the first sample is shared half and half by the two ends, faded in with a smoothstep over a
    /// window on each side of the seam, so the looped signal is continuous and the interior is untouched.
    /// </summary>
    /// <remarks>
    /// Features on a clip's own timeline (non-cyclic sets) end where they end: played on a looped neutral, the last
    /// frame's offset would snap to the first's. Cyclic sets do not need this (their cycle form is periodic).
    /// </remarks>
    internal static class SeamBlend
    {
        /// <summary>Default seam window, as a fraction of the table's samples on each side of the seam.</summary>
        public const double DefaultWindowFraction = 0.1;

        /// <summary>
        /// A periodic table of <c>samples - 1</c> samples (sample k at k / (samples - 1)) from an open table of
        /// <paramref name="samples"/> samples, <paramref name="channels"/> values each, sample-major.
        /// </summary>
        /// <param name="values">The open table, <c>samples * channels</c> values; not modified.</param>
        /// <param name="samples">Samples in the open table, at least 2.</param>
        /// <param name="channels">Values per sample.</param>
        /// <param name="windowSamples">Samples on each side of the seam over which the mismatch fades (at least 1; capped at half the table).</param>
        /// <exception cref="ArgumentException">The sizes do not match or there are fewer than 2 samples.</exception>
        public static float[] MakePeriodic(float[] values, int samples, int channels, int windowSamples)
        {
            if (values == null) throw new ArgumentNullException(nameof(values));
            if (samples < 2) throw new ArgumentException($"An open table needs at least 2 samples to loop, got {samples}.", nameof(samples));
            if (channels < 0 || values.Length != samples * channels)
                throw new ArgumentException($"Expected {samples} x {channels} values, got {values.Length}.", nameof(values));
            int n = samples - 1, last = samples - 1;
            int window = Math.Max(1, Math.Min(windowSamples, Math.Max(1, n / 2)));
            var result = new float[n * channels];
            Array.Copy(values, result, result.Length);
            for (int c = 0; c < channels; c++)
            {
                double half = 0.5 * (values[last * channels + c] - values[c]);
                // Start side: sample 0 rises by half the mismatch, fading to nothing `window` samples in.
                for (int k = 0; k < window && k < n; k++)
                    result[k * channels + c] += (float)(half * Smooth(1.0 - (double)k / window));
                // End side: the sample before the seam falls by the other half, so the wrap meets the start's value.
                for (int j = 1; j <= window && last - j >= 0; j++)
                {
                    int k = last - j;
                    if (k < window) break; // very short tables: the start side already holds these samples
                    result[k * channels + c] -= (float)(half * Smooth(1.0 - (double)j / window));
                }
            }
            return result;
        }

        // Smoothstep: the correction fades in with zero slope, so no kink appears where it starts.
        static double Smooth(double t) => t <= 0 ? 0 : t >= 1 ? 1 : t * t * (3 - 2 * t);
    }
}

using System;

namespace MotionStyle.Authoring.Sampling
{
    /// <summary>
    /// Shapes what measuring a neutral clip finds into what playback reads: the player keys a neutral's gait phase
    /// by evenly spaced normalised times k / (n - 1), while a clip is sampled at i / rate with the last sample clamped
    /// to its length (<see cref="SamplingGrid"/>), so the last interval is usually shorter.
    /// </summary>
    public static class BindingSamples
    {
        /// <summary>
        /// <paramref name="phasePerFrame"/> (cycles, one per <see cref="SamplingGrid"/> sample of a
        /// <paramref name="lengthSeconds"/> clip at <paramref name="frameRate"/> Hz) re-sampled, linearly, at the same
        /// number of evenly spaced normalised times k / (n - 1) of the whole clip (the last sample extrapolated linearly
        /// when the grid stopped short of the clip's end).
        /// </summary>
        /// <exception cref="ArgumentException">The length or rate is not positive and finite.</exception>
        public static double[] PhaseAtEvenTimes(double[] phasePerFrame, double lengthSeconds, double frameRate)
        {
            if (phasePerFrame == null) throw new ArgumentNullException(nameof(phasePerFrame));
            if (!(lengthSeconds > 0) || double.IsInfinity(lengthSeconds)) throw new ArgumentException($"The clip length must be positive, got {lengthSeconds}.", nameof(lengthSeconds));
            if (!(frameRate > 0) || double.IsInfinity(frameRate)) throw new ArgumentException($"The frame rate must be positive, got {frameRate}.", nameof(frameRate));
            int n = phasePerFrame.Length;
            var result = new double[n];
            if (n < 2)
            {
                Array.Copy(phasePerFrame, result, n);
                return result;
            }
            for (int k = 0; k < n; k++)
            {
                double seconds = lengthSeconds * k / (n - 1);
                // Sample i is at min(i / rate, length): invert that, clamping into the samples.
                double at = seconds * frameRate;
                if (at > n - 2)
                {
                    // The last sample is at min((n - 1) / rate, length): between it and the one before, interpolate by
                    // time (extrapolating linearly when rounding left the clip's very end unsampled).
                    double lastStart = (n - 2) / frameRate, lastSpan = Math.Min((n - 1) / frameRate, lengthSeconds) - lastStart;
                    at = lastSpan > 0 ? n - 2 + (seconds - lastStart) / lastSpan : n - 1;
                }
                int i = Math.Min((int)at, n - 2);
                result[k] = phasePerFrame[i] + (phasePerFrame[i + 1] - phasePerFrame[i]) * (at - i);
            }
            return result;
        }
    }
}

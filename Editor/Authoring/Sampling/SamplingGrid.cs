using System;

namespace MotionStyle.Authoring.Sampling
{
    /// <summary>
    /// The instants a clip is sampled at: uniform at the analysis rate from 0 to the clip's length, the last sample
    /// clamped to the length (so a 1 s clip at 60 Hz gives 61 samples, 0 .. 1 s).
    /// </summary>
    public static class SamplingGrid
    {
        /// <summary>Largest number of samples taken from one clip (10 minutes at 60 Hz).</summary>
        public const int MaxFrames = 36000;

        /// <summary>Samples covering <paramref name="lengthSeconds"/> at <paramref name="frameRate"/> Hz: round(length * rate) + 1, at least 1.</summary>
        /// <exception cref="ArgumentOutOfRangeException">A negative or non-finite length, a rate outside (0, 10000] Hz, or more than <see cref="MaxFrames"/> samples.</exception>
        public static int FrameCount(double lengthSeconds, double frameRate)
        {
            if (!(lengthSeconds >= 0) || double.IsInfinity(lengthSeconds))
                throw new ArgumentOutOfRangeException(nameof(lengthSeconds), lengthSeconds, "The clip length must be finite and non-negative.");
            if (!(frameRate > 0 && frameRate <= 10000))
                throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "The sampling rate must be in (0, 10000] Hz.");
            double frames = Math.Round(lengthSeconds * frameRate) + 1;
            if (frames > MaxFrames)
                throw new ArgumentOutOfRangeException(nameof(lengthSeconds), lengthSeconds, $"The clip would give {frames} samples at {frameRate} Hz; at most {MaxFrames} are taken.");
            return (int)frames;
        }

        /// <summary>The sample instants, seconds.</summary>
        public static double[] Times(double lengthSeconds, double frameRate)
        {
            int n = FrameCount(lengthSeconds, frameRate);
            var t = new double[n];
            for (int i = 0; i < n; i++) t[i] = Math.Min(i / frameRate, lengthSeconds);
            return t;
        }
    }
}

using System;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Numerics
{
    /// <summary>
    /// Uniformly spaced temporal cues (Eq. 9) and the cubic spline through them that approximates the neutral component
    /// of a stylistic signal (Eqs. 4-8). Rounding is half away from zero throughout (as MATLAB's round).
    /// </summary>
    public static class CueSpline
    {
        /// <summary>Fewest cues <see cref="CueCount"/> returns (where the clip has at least that many frames).</summary>
        public const int MinCueCount = 4;

        /// <summary>
        /// n_cues = round(omega * m / fs) for a cue rate of <paramref name="omegaHz"/>, clamped to at most m / 4
        /// (rounded down) and then to at least <see cref="MinCueCount"/>; finally to [2, m], so it is always valid
        /// for <see cref="CueFrames(int, int)"/>.
        /// </summary>
        /// <param name="omegaHz">Cue rate omega, Hz (cues per second of the clip).</param>
        /// <param name="frameCount">Frames in the signal, m &gt;= 2.</param>
        /// <param name="frameRate">Sampling rate fs, Hz.</param>
        /// <exception cref="ArgumentOutOfRangeException">omega or fs not positive and finite, or m &lt; 2.</exception>
        public static int CueCount(double omegaHz, int frameCount, double frameRate)
        {
            if (!(omegaHz > 0) || double.IsInfinity(omegaHz))
                throw new ArgumentOutOfRangeException(nameof(omegaHz), omegaHz, "Cue rate must be positive and finite.");
            CheckClip(frameCount, frameRate);
            double raw = Math.Round(omegaHz * frameCount / frameRate, MidpointRounding.AwayFromZero);
            int n = raw > frameCount ? frameCount : (int)raw;
            n = Math.Min(n, frameCount / 4);
            n = Math.Max(n, MinCueCount);
            return Math.Max(2, Math.Min(n, frameCount));
        }

        /// <summary>omega = n_cues * fs / m (Eq. 9), Hz.</summary>
        /// <exception cref="ArgumentOutOfRangeException">fs not positive and finite, m &lt; 2, or fewer than 2 cues.</exception>
        public static double Omega(int cueCount, int frameCount, double frameRate)
        {
            CheckClip(frameCount, frameRate);
            if (cueCount < 2) throw new ArgumentOutOfRangeException(nameof(cueCount), cueCount, "At least 2 cues are needed.");
            return cueCount * frameRate / frameCount;
        }

        /// <summary>
        /// Cue frames round(linspace(0, m - 1, n_cues)), strictly increasing, both ends included (duplicates, which
        /// cannot arise for n_cues &lt;= m, would be dropped).
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">The cue count is not in [2, m].</exception>
        public static int[] CueFrames(int cueCount, int frameCount)
        {
            if (frameCount < 2) throw new ArgumentOutOfRangeException(nameof(frameCount), frameCount, "At least 2 frames are needed.");
            if (cueCount < 2 || cueCount > frameCount)
                throw new ArgumentOutOfRangeException(nameof(cueCount), cueCount, $"Cue count must be in [2, {frameCount}].");
            var frames = new int[cueCount];
            int count = 0;
            double step = (frameCount - 1) / (double)(cueCount - 1);
            for (int i = 0; i < cueCount; i++)
            {
                int f = i == cueCount - 1 ? frameCount - 1 : (int)Math.Round(i * step, MidpointRounding.AwayFromZero);
                if (count == 0 || f > frames[count - 1]) frames[count++] = f;
            }
            if (count < cueCount) Array.Resize(ref frames, count);
            return frames;
        }

        /// <summary>The cue frames for cue rate <paramref name="omegaHz"/>: <see cref="CueFrames(int, int)"/> of <see cref="CueCount"/>.</summary>
        public static int[] CueFrames(double omegaHz, int frameCount, double frameRate) =>
            CueFrames(CueCount(omegaHz, frameCount, frameRate), frameCount);

        /// <summary>
        /// Y_approx for one signal at cue rate <paramref name="omegaHz"/> (allocating convenience; to fit many DOFs at one
        /// rate, build a <see cref="CueSplineFitter"/> once and reuse it).
        /// </summary>
        public static double[] Approximate(double[] signal, double omegaHz, double frameRate, CueFit fit = CueFit.Interpolating)
        {
            if (signal == null) throw new ArgumentNullException(nameof(signal));
            var fitter = new CueSplineFitter(signal.Length, CueFrames(omegaHz, signal.Length, frameRate), fit);
            var result = new double[signal.Length];
            fitter.Fit(signal, result);
            return result;
        }

        static void CheckClip(int frameCount, double frameRate)
        {
            if (frameCount < 2) throw new ArgumentOutOfRangeException(nameof(frameCount), frameCount, "At least 2 frames are needed.");
            if (!(frameRate > 0) || double.IsInfinity(frameRate))
                throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "Frame rate must be positive and finite.");
        }
    }
}

using System;

namespace MotionStyle.Authoring.AssetWriting
{
    /// <summary>
    /// Keyframe tangents for curves written from uniform samples (baked clips, previews): the slope at each sample, in
    /// value units per second, by central differences (one-sided at the ends), so the curve passes through every sample
    /// without the flat-tangent wobble of zero slopes.
    /// </summary>
    public static class CurveKeys
    {
        /// <summary>Slopes of <paramref name="values"/> sampled at <paramref name="frameRate"/> Hz; 0 for fewer than 2 samples.</summary>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="frameRate"/> is not positive.</exception>
        public static double[] Slopes(double[] values, double frameRate)
        {
            if (values == null) throw new ArgumentNullException(nameof(values));
            if (!(frameRate > 0) || double.IsInfinity(frameRate)) throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "The frame rate must be positive.");
            int n = values.Length;
            var s = new double[n];
            if (n < 2) return s;
            s[0] = (values[1] - values[0]) * frameRate;
            s[n - 1] = (values[n - 1] - values[n - 2]) * frameRate;
            for (int i = 1; i < n - 1; i++) s[i] = 0.5 * (values[i + 1] - values[i - 1]) * frameRate;
            return s;
        }
    }
}

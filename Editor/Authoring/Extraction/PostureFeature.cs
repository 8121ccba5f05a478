using System;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>The posture feature: Eqs. 11 and 12 (smoothing, Eq. 13, is <see cref="Numerics.SmoothingSpline"/>).</summary>
    public static class PostureFeature
    {
        /// <summary>Eq. 11: the mean of Y_approx - N~ over every frame.</summary>
        public static double Average(double[] approx, double[] warpedNeutral)
        {
            double sum = 0;
            for (int i = 0; i < approx.Length; i++) sum += approx[i] - warpedNeutral[i];
            return approx.Length > 0 ? sum / approx.Length : 0;
        }

        /// <summary>
        /// Eq. 12: the mean of Y_approx - N~ over each segment between consecutive cues, as a piecewise-constant signal
        /// over every frame (segment p covers cue p up to, not including, cue p + 1; the last segment includes the end).
        /// </summary>
        public static double[] Segments(double[] approx, double[] warpedNeutral, int[] cueFrames)
        {
            int m = approx.Length;
            var result = new double[m];
            if (cueFrames.Length < 2)
            {
                double avg = Average(approx, warpedNeutral);
                for (int i = 0; i < m; i++) result[i] = avg;
                return result;
            }
            for (int p = 0; p < cueFrames.Length - 1; p++)
            {
                int start = cueFrames[p], end = p == cueFrames.Length - 2 ? m : cueFrames[p + 1];
                double sum = 0;
                for (int i = start; i < end; i++) sum += approx[i] - warpedNeutral[i];
                double mean = end > start ? sum / (end - start) : 0;
                for (int i = start; i < end; i++) result[i] = mean;
            }
            return result;
        }
    }
}

using System;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>Aligns a neutral onto a style by gait phase rather than by warping whole clips.</summary>
    /// <remarks>CoTW with bounded slack cannot map 13 elderly cycles onto 8.5 neutral ones; phase can: each style frame
    /// takes the neutral frame of the same position in the cycle, from the neutral cycle nearest in relative time.</remarks>
    public static class PhaseAlignment
    {
        /// <summary>
        /// For every style frame (phase <paramref name="stylePhase"/>, unwrapped cycles), the neutral's fractional frame at the
        /// same phase within the cycle. Among the neutral's cycles, the one at the same relative position in the clip is used.
        /// </summary>
        public static double[] NeutralFramesForPhases(double[] stylePhase, double[] neutralPhase)
        {
            int m = stylePhase.Length, k = neutralPhase.Length;
            var frames = new double[m];
            double n0 = neutralPhase[0], n1 = neutralPhase[k - 1];
            double s0 = stylePhase[0], s1 = stylePhase[m - 1];
            for (int i = 0; i < m; i++)
            {
                double relative = s1 > s0 ? (stylePhase[i] - s0) / (s1 - s0) : 0;
                double aim = n0 + relative * (n1 - n0);
                // Same fractional phase, nearest to the aimed position, kept inside the neutral's phase range.
                double candidate = stylePhase[i] + Math.Round(aim - stylePhase[i]);
                if (candidate < n0) candidate += Math.Ceiling(n0 - candidate);
                if (candidate > n1) candidate -= Math.Ceiling(candidate - n1);
                if (candidate < n0) candidate = n0; // the neutral spans less than a cycle
                frames[i] = LinearInterpolation.FrameOf(neutralPhase, candidate);
            }
            return frames;
        }
    }
}

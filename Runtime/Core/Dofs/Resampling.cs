using System;
using MotionStyle.Core.Signal;

namespace MotionStyle.Core.Dofs
{
    /// <summary>Sampling signals at fractional frame positions.</summary>
    public static class Resampling
    {
        /// <summary>
        /// <paramref name="signal"/> evaluated at fractional frames <paramref name="frames"/> by a natural cubic spline
        /// through its samples (linear below 3 samples); positions are clamped to [0, length - 1].
        /// </summary>
        public static double[] AtFrames(double[] signal, double[] frames)
        {
            var result = new double[frames.Length];
            if (signal.Length == 0) return result;
            new UniformCubicSpline(signal.Length).Evaluate(signal, frames, result);
            return result;
        }
    }
}

#nullable enable
using System;
using MotionStyle.Core.Alignment;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Binds a non-cyclic SF set to a neutral clip it was not extracted from, once, at bind time: the clip is
    /// aligned to the set's reference neutral by CoTW (as <c>StyleTranslator</c> does offline), and the result is
    /// turned around into "which style frame belongs to each clip frame", which is what playback reads.
    /// </summary>
    public static class ClipAlignment
    {
        /// <summary>
        /// For every frame of <paramref name="clipSignals"/> (the bound neutral, DOF-major <c>[dof][frame]</c>, the
        /// set's DOFs at the set's frame rate), the set's fractional frame aligned to it.
        /// </summary>
        /// <exception cref="ArgumentException">The set holds no neutral signals, or the DOF counts differ.</exception>
        public static double[] StyleFramesOfClipFrames(SecondaryFeatureSet set, double[][] clipSignals, CotwOptions? options = null)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (clipSignals == null) throw new ArgumentNullException(nameof(clipSignals));
            if (set.NeutralSignals.Length < 2)
                throw new ArgumentException("The SF set holds no neutral signals to align the clip to.", nameof(set));
            if (clipSignals.Length != set.DofCount)
                throw new ArgumentException($"The clip has {clipSignals.Length} DOFs, the SF set {set.DofCount}.", nameof(clipSignals));
            double[][] neutral = FeatureExtractor.Transpose(set.NeutralSignals);
            var weights = new double[set.DofCount];
            for (int d = 0; d < weights.Length; d++) weights[d] = set.Dofs[d].Weight;
            CotwResult warp = Cotw.Align(neutral, clipSignals, weights, set.FrameRate, options);
            double[] clipFrameOfNeutralFrame = warp.SampleFrameOfReferenceFrame;
            // Style frame y -> neutral frame WarpPath[y] -> clip frame; then invert the monotone result.
            var clipFrameOfStyleFrame = new double[set.FrameCount];
            for (int y = 0; y < clipFrameOfStyleFrame.Length; y++)
            {
                double g = y < set.WarpPath.Length ? set.WarpPath[y] : y * (set.NeutralFrameCount - 1) / (double)Math.Max(1, set.FrameCount - 1);
                clipFrameOfStyleFrame[y] = Interpolate(clipFrameOfNeutralFrame, g);
            }
            return Invert(clipFrameOfStyleFrame, clipSignals[0].Length);
        }

        /// <summary>
        /// Inverts a non-decreasing map <c>x -&gt; f(x)</c> given at x = 0..n-1: for each integer value
        /// v = 0..<paramref name="valueCount"/>-1, the x where f first reaches v, interpolated linearly; values below
        /// f(0) map to 0 and above f(n-1) to n-1. A flat stretch of f maps to its start.
        /// </summary>
        public static double[] Invert(double[] values, int valueCount)
        {
            if (values == null) throw new ArgumentNullException(nameof(values));
            var result = new double[Math.Max(0, valueCount)];
            int n = values.Length;
            if (n == 0) return result;
            int i = 0;
            for (int v = 0; v < result.Length; v++)
            {
                while (i < n - 1 && values[i + 1] < v) i++;
                if (v <= values[0]) result[v] = 0;
                else if (v >= values[n - 1]) result[v] = n - 1;
                else
                {
                    double a = values[i], b = values[i + 1];
                    result[v] = b > a ? i + (v - a) / (b - a) : i;
                }
            }
            return result;
        }

        static double Interpolate(double[] values, double at)
        {
            if (values.Length == 1 || at <= 0) return values[0];
            if (at >= values.Length - 1) return values[values.Length - 1];
            int k = (int)at;
            return values[k] + (values[k + 1] - values[k]) * (at - k);
        }
    }
}

using System;
using MotionStyle.Authoring.Numerics;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// The reference's side of CoTW, which does not depend on the sample: the weighted DOFs, their normalised weights,
    /// and the reference frame-major, mean-removed, padded to <see cref="CotwKernel.Lanes"/> DOFs, with each DOF's
    /// weight / sqrt(S_yy). Prepared once when several samples are warped onto one reference (the neutral selection's
    /// candidates). DOFs of weight 0 are left out here and so cannot influence the path.
    /// </summary>
    internal sealed class CotwReference
    {
        /// <summary>Prepares <paramref name="reference"/> (<c>[dof][frame]</c>, checked by the caller) with <paramref name="weights"/>.</summary>
        public CotwReference(double[][] reference, double[] weights)
        {
            Signals = reference;
            Weights = weights;
            Frames = reference[0].Length;

            int active = 0;
            double total = 0;
            foreach (double w in weights)
                if (w > 0) { active++; total += w; }
            Active = new int[active];
            for (int d = 0, k = 0; d < weights.Length; d++)
                if (weights[d] > 0) Active[k++] = d;
            int lanes = CotwKernel.Lanes;
            Padded = Math.Max(lanes, (active + lanes - 1) / lanes * lanes);
            NormalisedWeight = new double[Padded];
            for (int k = 0; k < active; k++) NormalisedWeight[k] = weights[Active[k]] / total;

            Centred = FrameMajorCentred(reference, Active, Padded, out double[] syy);
            Scale = new double[Padded];
            for (int k = 0; k < active; k++)
                Scale[k] = syy[k] > Correlation.ConstantVariance * Frames ? NormalisedWeight[k] / Math.Sqrt(syy[k]) : 0;
        }

        public double[][] Signals { get; }
        public double[] Weights { get; }
        public int Frames { get; }
        /// <summary>Indices of the DOFs with positive weight.</summary>
        public int[] Active { get; }
        /// <summary>Active DOF count rounded up to a multiple of <see cref="CotwKernel.Lanes"/>: the frame-major stride.</summary>
        public int Padded { get; }
        /// <summary>Weights of the active DOFs divided by their sum (zeros in the padding).</summary>
        public double[] NormalisedWeight { get; }
        /// <summary><c>[frame * Padded + activeDof]</c>, each DOF's mean removed.</summary>
        public double[] Centred { get; }
        /// <summary>Per active DOF: normalised weight / sqrt(S_yy) over the whole length, 0 where constant.</summary>
        public double[] Scale { get; }

        /// <summary>The active DOFs minus their means, frame-major with the given stride; also each DOF's sum of squares.</summary>
        /// <remarks>
        /// Removing each DOF's mean keeps the single-pass variances free of cancellation for signals far from zero (root
        /// height in cm, say).
        /// </remarks>
        internal static double[] FrameMajorCentred(double[][] signals, int[] active, int stride, out double[] sumSquares)
        {
            int frames = signals[0].Length;
            var mean = new double[active.Length];
            for (int k = 0; k < active.Length; k++)
            {
                double[] x = signals[active[k]];
                double m = 0;
                for (int f = 0; f < frames; f++) m += x[f];
                mean[k] = m / frames;
            }
            var target = new double[frames * stride];
            sumSquares = new double[active.Length];
            // Frame-outer so the writes are sequential; each source is still read in order.
            for (int f = 0; f < frames; f++)
            {
                int o = f * stride;
                for (int k = 0; k < active.Length; k++)
                {
                    double v = signals[active[k]][f] - mean[k];
                    target[o + k] = v;
                    sumSquares[k] += v * v;
                }
            }
            return target;
        }
    }
}

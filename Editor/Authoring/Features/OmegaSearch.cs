using System;
using System.Collections.Generic;
using MotionStyle.Core.Motion;
using MotionStyle.Authoring.Signal;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Features
{
    /// <summary>
    /// Eq. 9's cue rate: for every omega of the grid, the cue spline Y_approx of each DOF and J = rho(Y_approx, N~);
    /// the per-DOF argmax of J, or the argmax of J_seq = sum u_i rho_i / sum u_i for the sequence.
    /// J is computed for every DOF, weight 0 included: the paper's per-DOF J = rho(Y_approx, N~) does not involve the
    /// weights u, which enter only J_seq (and G). A weight-0 DOF (toes, fingers) skipped here would keep an all-zero J
    /// row and the grid's lowest omega, turning nearly all its motion into "movement" added on top of the target's.
    /// </summary>
    public static class OmegaSearch
    {
        /// <summary>The search's outcome.</summary>
        public sealed class Result
        {
            internal Result(double[] omegaHz, int[][] cueFrames, double[][] approximation, OmegaCurves curves)
            {
                OmegaHz = omegaHz; CueFrames = cueFrames; Approximation = approximation; Curves = curves;
            }

            /// <summary>Chosen omega per DOF, Hz.</summary>
            public double[] OmegaHz { get; }
            /// <summary>Cue frames per DOF at its omega.</summary>
            public int[][] CueFrames { get; }
            /// <summary>Y_approx per DOF (DOF-major).</summary>
            public double[][] Approximation { get; }
            /// <summary>J(omega) per DOF and J_seq.</summary>
            public OmegaCurves Curves { get; }
        }

        /// <summary>Runs the search of <paramref name="style"/> against the aligned neutral <paramref name="warpedNeutral"/> (DOF-major, same length).</summary>
        public static Result Run(DofMatrix style, double[][] warpedNeutral, ExtractionOptions options)
        {
            int m = style.FrameCount, dofs = style.DofCount;
            double fs = style.FrameRate;
            // The grid, as distinct cue counts (several omegas can round to one count on short clips).
            var counts = new List<int>();
            var omegas = new List<double>();
            int steps = (int)Math.Floor((options.OmegaMaxHz - options.OmegaMinHz) / options.OmegaStepHz + 1e-9);
            for (int s = 0; s <= steps; s++)
            {
                int n = CueSpline.CueCount(options.OmegaMinHz + s * options.OmegaStepHz, m, fs);
                if (counts.Count > 0 && counts[counts.Count - 1] == n) continue;
                if (counts.Contains(n)) continue;
                counts.Add(n);
                omegas.Add(CueSpline.Omega(n, m, fs));
            }
            int g = counts.Count;
            var j = new double[dofs][];
            for (int d = 0; d < dofs; d++) j[d] = new double[g];
            var jSeq = new double[g];
            var buffer = new double[m];
            var fitters = new CueSplineFitter[g];
            double weightSum = 0;
            foreach (double w in style.Weights) weightSum += w;
            for (int k = 0; k < g; k++)
            {
                fitters[k] = new CueSplineFitter(m, CueSpline.CueFrames(counts[k], m), options.CueFit);
                double seq = 0;
                for (int d = 0; d < dofs; d++)
                {
                    // Constant DOFs give J = 0 (Pearson's convention) at every omega; their movement is 0 whatever omega.
                    fitters[k].Fit(style.Signals[d], buffer);
                    j[d][k] = Correlation.Pearson(buffer, warpedNeutral[d]);
                    if (style.Weights[d] > 0) seq += style.Weights[d] * j[d][k];
                }
                jSeq[k] = weightSum > 0 ? seq / weightSum : 0;
            }

            int seqBest = ArgMax(jSeq);
            var chosenOmega = new double[dofs];
            var cueFrames = new int[dofs][];
            var approx = new double[dofs][];
            for (int d = 0; d < dofs; d++)
            {
                int k = options.OmegaMode == OmegaMode.Sequence ? seqBest : ArgMax(j[d]);
                chosenOmega[d] = omegas[k];
                cueFrames[d] = CueSpline.CueFrames(counts[k], m);
                approx[d] = new double[m];
                fitters[k].Fit(style.Signals[d], approx[d]);
            }
            return new Result(chosenOmega, cueFrames, approx, new OmegaCurves { OmegaHz = omegas.ToArray(), J = j, JSeq = jSeq });
        }

        static int ArgMax(double[] values)
        {
            int best = 0;
            for (int i = 1; i < values.Length; i++) if (values[i] > values[best]) best = i;
            return best;
        }
    }
}

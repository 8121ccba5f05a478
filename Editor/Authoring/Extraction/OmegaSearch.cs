#nullable enable
using System;
using System.Collections.Generic;
using System.Numerics;
using System.Runtime.InteropServices;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// Eq. 9's cue rate: for every omega of the grid, the cue spline Y_approx of each DOF and J = rho(Y_approx, N~);
    /// per DOF from J, or for the sequence from J_seq = sum u_i rho_i / sum u_i, the omega <see cref="Pick"/> takes: the
    /// argmax, or (<see cref="ExtractionOptions.OmegaTolerance"/> above 0) the paper's "stop increasing omega as soon as
    /// the modelled signal resembles the neutral", the lowest omega whose J is within the tolerance of the maximum.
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
            double weightSum = 0;
            foreach (double w in style.Weights) weightSum += w;
            // Where the runtime accelerates Vector<double> (.NET; not Unity's Mono), DOFs are fitted and correlated
            // Vector<double>.Count at a time, the same bits per DOF: the fits' and correlations' dependency chains then
            // overlap instead of running one after another (measured: the grid of a 13.8 s, 64-DOF walk 30 -> 9 ms).
            DofLanes? lanes = Vector.IsHardwareAccelerated ? new DofLanes(style.Signals, warpedNeutral, m) : null;
            for (int k = 0; k < g; k++)
            {
                // One fitter at a time: each holds 36 bytes per frame, and keeping all 59 cost 2 KB per analysis frame
                // (the largest share of a long clip's memory); the chosen ones are built again below.
                var fitter = new CueSplineFitter(m, CueSpline.CueFrames(counts[k], m), options.CueFit);
                if (lanes != null && fitter.FitsLanes) lanes.Correlate(fitter, j, k);
                else
                    for (int d = 0; d < dofs; d++)
                    {
                        // Constant DOFs give J = 0 (Pearson's convention) at every omega; their movement is 0 whatever omega.
                        fitter.Fit(style.Signals[d], buffer);
                        j[d][k] = Correlation.Pearson(buffer, warpedNeutral[d]);
                    }
                double seq = 0;
                for (int d = 0; d < dofs; d++)
                    if (style.Weights[d] > 0) seq += style.Weights[d] * j[d][k];
                jSeq[k] = weightSum > 0 ? seq / weightSum : 0;
            }

            int seqBest = Pick(jSeq, options.OmegaTolerance);
            var chosenOmega = new double[dofs];
            var cueFrames = new int[dofs][];
            var approx = new double[dofs][];
            var chosen = new int[dofs];
            for (int d = 0; d < dofs; d++)
            {
                int k = chosen[d] = options.OmegaMode == OmegaMode.Sequence ? seqBest : Pick(j[d], options.OmegaTolerance);
                chosenOmega[d] = omegas[k];
                cueFrames[d] = CueSpline.CueFrames(counts[k], m);
            }
            // Each chosen omega's fitter built once more (the same construction, so the same bits) for the DOFs that chose it.
            for (int k = 0; k < g; k++)
            {
                CueSplineFitter? fitter = null;
                for (int d = 0; d < dofs; d++)
                {
                    if (chosen[d] != k) continue;
                    fitter ??= new CueSplineFitter(m, cueFrames[d], options.CueFit);
                    approx[d] = new double[m];
                    fitter.Fit(style.Signals[d], approx[d]);
                }
            }
            return new Result(chosenOmega, cueFrames, approx, new OmegaCurves(omegas.ToArray(), j, jSeq));
        }

        /// <summary>The style's and the aligned neutral's DOFs in blocks of Vector&lt;double&gt;.Count, frame-major within a block.</summary>
        sealed class DofLanes
        {
            readonly int _dofs, _frames, _width;
            readonly double[][] _style;
            readonly CentredLanes[] _neutral;
            readonly Vector<double>[] _approx;
            readonly double[] _r;

            public DofLanes(double[][] style, double[][] neutral, int frames)
            {
                _dofs = style.Length;
                _frames = frames;
                _width = Vector<double>.Count;
                int blocks = (_dofs + _width - 1) / _width;
                _style = new double[blocks][];
                _neutral = new CentredLanes[blocks];
                for (int b = 0; b < blocks; b++)
                {
                    _style[b] = Interleave(style, b);
                    // The neutral's side of every omega's correlation, once.
                    _neutral[b] = new CentredLanes(InterleaveVectors(neutral, b));
                }
                _approx = new Vector<double>[frames];
                _r = new double[_width];
            }

            Vector<double>[] InterleaveVectors(double[][] signals, int block)
            {
                var data = new Vector<double>[_frames];
                Interleave(signals, block, MemoryMarshal.Cast<Vector<double>, double>(data));
                return data;
            }

            double[] Interleave(double[][] signals, int block)
            {
                var data = new double[_frames * _width];
                Interleave(signals, block, data);
                return data;
            }

            // Lanes past the last DOF repeat it, so they hold ordinary numbers; their results are dropped.
            void Interleave(double[][] signals, int block, Span<double> data)
            {
                for (int l = 0; l < _width; l++)
                {
                    double[] signal = signals[Math.Min(block * _width + l, _dofs - 1)];
                    for (int f = 0; f < _frames; f++) data[f * _width + l] = signal[f];
                }
            }

            /// <summary>J of every DOF at grid point <paramref name="k"/> into <c>j[dof][k]</c>.</summary>
            public void Correlate(CueSplineFitter fitter, double[][] j, int k)
            {
                for (int b = 0; b < _style.Length; b++)
                {
                    fitter.FitLanes(MemoryMarshal.Cast<double, Vector<double>>(_style[b]), _approx);
                    Correlation.PearsonLanes(_approx, _neutral[b], _r);
                    for (int l = 0; l < _width && b * _width + l < _dofs; l++) j[b * _width + l][k] = _r[l];
                }
            }
        }

        /// <summary>
        /// The grid index omega stops at: the lowest whose J is within <paramref name="tolerance"/> of J's maximum over the
        /// grid (J converges to an asymptote as omega grows, so on its plateau the argmax is decided by noise); 0 gives
        /// the first strict maximum. Where J peaks and falls again this is the peak's rising side, never past it.
        /// </summary>
        internal static int Pick(double[] values, double tolerance)
        {
            int best = ArgMax(values);
            if (!(tolerance > 0)) return best;
            double enough = values[best] - tolerance;
            for (int i = 0; i < best; i++) if (values[i] >= enough) return i;
            return best;
        }

        static int ArgMax(double[] values)
        {
            int best = 0;
            for (int i = 1; i < values.Length; i++) if (values[i] > values[best]) best = i;
            return best;
        }
    }
}

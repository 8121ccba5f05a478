#nullable enable
using System;
using System.Collections.Generic;
using System.Numerics;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Numerics
{
    /// <summary>
    /// A cue spline fitter for one frame count and one set of cue frames (one omega): everything that depends only on
    /// the cues is computed here, so fitting many DOFs allocates nothing and costs O(m) each. Not thread-safe (it
    /// owns scratch buffers): use one instance per thread.
    /// </summary>
    public sealed class CueSplineFitter
    {
        readonly int[] _cues;
        // Interpolating: per frame, its knot interval j and the natural spline's weights on c_j, M_j and M_{j+1}
        // (the weight on c_{j+1} is 1 - a); Thomas factors of the second-derivative system.
        readonly int[]? _interval;
        readonly double[]? _a, _ca, _cb;
        readonly double[]? _h, _sub, _invDiag, _cPrime;
        readonly double[]? _values, _m;
        readonly NaturalSplineLeastSquares? _leastSquares;

        /// <summary>Prepares fits of <paramref name="frameCount"/>-frame signals with knots at <paramref name="cueFrames"/>.</summary>
        /// <param name="frameCount">Frames per signal, m &gt;= 2.</param>
        /// <param name="cueFrames">Strictly increasing frame indices starting at 0 and ending at m - 1 (see <see cref="CueSpline.CueFrames(int, int)"/>); copied.</param>
        /// <param name="mode">Interpolating (the paper's) or least squares.</param>
        /// <exception cref="ArgumentException">The cues are not strictly increasing from 0 to m - 1, or there are fewer than 2.</exception>
        public CueSplineFitter(int frameCount, int[] cueFrames, CueFit mode)
        {
            if (cueFrames == null) throw new ArgumentNullException(nameof(cueFrames));
            if (frameCount < 2) throw new ArgumentOutOfRangeException(nameof(frameCount), frameCount, "At least 2 frames are needed.");
            int n = cueFrames.Length;
            if (n < 2 || cueFrames[0] != 0 || cueFrames[n - 1] != frameCount - 1)
                throw new ArgumentException($"Cues must include both ends, frames 0 and {frameCount - 1}, and number at least 2.", nameof(cueFrames));
            for (int i = 1; i < n; i++)
                if (cueFrames[i] <= cueFrames[i - 1])
                    throw new ArgumentException($"Cue frames must be strictly increasing (cue {i} is {cueFrames[i]} after {cueFrames[i - 1]}).", nameof(cueFrames));
            if (mode != CueFit.Interpolating && mode != CueFit.LeastSquares)
                throw new ArgumentOutOfRangeException(nameof(mode), mode, "Unknown cue fit.");

            FrameCount = frameCount;
            Mode = mode;
            _cues = (int[])cueFrames.Clone();
            if (mode == CueFit.LeastSquares)
            {
                _leastSquares = new NaturalSplineLeastSquares(frameCount, _cues);
                return;
            }

            _interval = new int[frameCount];
            _a = new double[frameCount];
            _ca = new double[frameCount];
            _cb = new double[frameCount];
            _h = new double[n - 1];
            for (int j = 0; j < n - 1; j++) _h[j] = _cues[j + 1] - _cues[j];
            int jj = 0;
            for (int f = 0; f < frameCount; f++)
            {
                while (jj < n - 2 && f >= _cues[jj + 1]) jj++;
                double h = _h[jj];
                double a = (_cues[jj + 1] - f) / h, b = 1 - a;
                _interval[f] = jj;
                _a[f] = a;
                _ca[f] = (a * a * a - a) * h * h / 6;
                _cb[f] = (b * b * b - b) * h * h / 6;
            }

            // Interior equations h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (slope_i - slope_{i-1}),
            // M_0 = M_{n-1} = 0: strictly diagonally dominant, so elimination without pivoting is stable.
            int k = Math.Max(0, n - 2);
            _sub = new double[k];
            _invDiag = new double[k];
            _cPrime = new double[k];
            for (int i = 0; i < k; i++)
            {
                double hl = _h[i], hr = _h[i + 1];
                _sub[i] = i > 0 ? hl : 0;
                double diag = 2 * (hl + hr) - (i > 0 ? hl * _cPrime[i - 1] : 0);
                _invDiag[i] = 1 / diag;
                _cPrime[i] = i < k - 1 ? hr * _invDiag[i] : 0;
            }
            _values = new double[n];
            _m = new double[n];
        }

        /// <summary>Frames per signal this fitter takes.</summary>
        public int FrameCount { get; }

        /// <summary>How the spline is fitted to the signal.</summary>
        public CueFit Mode { get; }

        /// <summary>The knot (cue) frames.</summary>
        public IReadOnlyList<int> CueFrames => _cues;

        /// <summary>omega of these cues for a clip at <paramref name="frameRate"/> Hz (Eq. 9).</summary>
        public double OmegaHz(double frameRate) => CueSpline.Omega(_cues.Length, FrameCount, frameRate);

        /// <summary>
        /// Writes the cue spline of <paramref name="signal"/> at every frame into <paramref name="approximation"/>
        /// (Y_approx of Eq. 10; same units). The two may be the same buffer. Allocation-free.
        /// </summary>
        /// <exception cref="ArgumentException">Either length is not <see cref="FrameCount"/>.</exception>
        public void Fit(ReadOnlySpan<double> signal, Span<double> approximation)
        {
            if (signal.Length != FrameCount)
                throw new ArgumentException($"Signal has {signal.Length} frames, fitter expects {FrameCount}.", nameof(signal));
            if (approximation.Length != FrameCount)
                throw new ArgumentException($"Result has {approximation.Length} frames, fitter expects {FrameCount}.", nameof(approximation));
            if (_leastSquares != null)
            {
                _leastSquares.Fit(signal, approximation);
                return;
            }
            FitInterpolating(signal, approximation);
        }

        /// <summary>True when <see cref="FitLanes"/> serves these cues (least squares, 4 or more cues).</summary>
        public bool FitsLanes => _leastSquares != null && _leastSquares.FitsLanes;

        /// <summary>
        /// <see cref="Fit"/> of <c>Vector&lt;double&gt;.Count</c> signals at once (lane l of every element is signal l), with the
        /// same bits per lane; only where <see cref="FitsLanes"/>.
        /// </summary>
        public void FitLanes(ReadOnlySpan<Vector<double>> signals, Span<Vector<double>> approximations)
        {
            if (!FitsLanes) throw new InvalidOperationException("Lane fits need the least-squares fit and at least 4 cues.");
            if (signals.Length != FrameCount || approximations.Length != FrameCount)
                throw new ArgumentException($"Signals have {signals.Length} and results {approximations.Length} frames, fitter expects {FrameCount}.", nameof(signals));
            _leastSquares!.FitLanes(signals, approximations);
        }

        void FitInterpolating(ReadOnlySpan<double> signal, Span<double> approx)
        {
            double[] c = _values!, m = _m!, h = _h!, sub = _sub!, inv = _invDiag!, cp = _cPrime!;
            int n = _cues.Length, k = n - 2;
            for (int i = 0; i < n; i++) c[i] = signal[_cues[i]];
            m[0] = 0;
            m[n - 1] = 0;
            for (int i = 0; i < k; i++)
            {
                double rhs = 6 * ((c[i + 2] - c[i + 1]) / h[i + 1] - (c[i + 1] - c[i]) / h[i]);
                m[i + 1] = (rhs - (i > 0 ? sub[i] * m[i] : 0)) * inv[i];
            }
            for (int i = k - 2; i >= 0; i--) m[i + 1] -= cp[i] * m[i + 2];

            int[] interval = _interval!;
            double[] wa = _a!, ca = _ca!, cb = _cb!;
            for (int f = 0; f < approx.Length; f++)
            {
                int j = interval[f];
                double a = wa[f];
                approx[f] = a * c[j] + (1 - a) * c[j + 1] + ca[f] * m[j] + cb[f] * m[j + 1];
            }
        }
    }
}

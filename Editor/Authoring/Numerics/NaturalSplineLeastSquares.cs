#nullable enable
using System;
using System.Numerics;

namespace MotionStyle.Authoring.Numerics
{
    /// <summary>
    /// Least-squares fit over every frame by a natural cubic spline with fixed knots. The spline space is spanned by
    /// cubic B-splines on the clamped knot vector with the two end coefficients eliminated through S'' = 0 at the ends,
    /// so every frame touches at most 4 basis functions and the normal equations are a band of half-width 3: setting
    /// up is O(m), each fit O(m), where the cardinal (unit-vector interpolation) basis would make both O(m n).
    /// </summary>
    internal sealed class NaturalSplineLeastSquares
    {
        readonly int _n, _p, _width;
        readonly int[] _start;      // per frame: first natural basis index it touches
        readonly double[] _values;  // per frame: _width basis values from _start on
        readonly double[] _band;    // Cholesky factor of the normal matrix
        readonly double[] _coef;    // scratch: right-hand side, then coefficients
        Vector<double>[]? _laneCoef; // the same for FitLanes, made on first use

        public NaturalSplineLeastSquares(int frameCount, int[] knots)
        {
            int n = knots.Length;
            _n = n;
            _width = Math.Min(4, n);
            _p = _width - 1;
            _start = new int[frameCount];
            _values = new double[frameCount * _width];
            _coef = new double[n];

            // Clamped knot vector: t0 x4, interior knots once, t_{n-1} x4 (n + 2 B-splines).
            var u = new double[n + 6];
            for (int i = 0; i < 4; i++) { u[i] = knots[0]; u[n + 2 + i] = knots[n - 1]; }
            for (int i = 1; i < n - 1; i++) u[i + 3] = knots[i];

            // S''(t0) = a0 d0 + a1 d1 + a2 d2 = 0 eliminates d0; the mirrored condition eliminates d_{n+1}.
            double rl = (u[4] - u[1]) / (u[5] - u[2]);
            double leftTo0 = 1 + rl, leftTo1 = -rl;
            double rr = (u[n + 4] - u[n + 1]) / (u[n + 3] - u[n]);
            double rightToNm2 = -rr, rightToNm1 = 1 + rr;

            Span<double> basis = stackalloc double[4];
            var nat = new double[n];
            Span<double> left = stackalloc double[4];
            Span<double> right = stackalloc double[4];
            int interval = 0;
            for (int f = 0; f < frameCount; f++)
            {
                while (interval < n - 2 && f >= knots[interval + 1]) interval++;
                int span = interval + 3;
                CubicBasis(u, span, f, basis, left, right);

                int lo = int.MaxValue, hi = -1;
                for (int k = 0; k < 4; k++)
                {
                    int b = span - 3 + k;
                    double v = basis[k];
                    if (b == 0) { Add(nat, 0, leftTo0 * v, ref lo, ref hi); Add(nat, 1, leftTo1 * v, ref lo, ref hi); }
                    else if (b == n + 1) { Add(nat, n - 2, rightToNm2 * v, ref lo, ref hi); Add(nat, n - 1, rightToNm1 * v, ref lo, ref hi); }
                    else Add(nat, b - 1, v, ref lo, ref hi);
                }
                int start = Math.Min(lo, n - _width);
                _start[f] = start;
                for (int k = 0; k < _width; k++)
                {
                    _values[f * _width + k] = nat[start + k];
                    nat[start + k] = 0;
                }
            }

            _band = new double[n * (_p + 1)];
            for (int f = 0; f < frameCount; f++)
            {
                int s = _start[f], o = f * _width;
                for (int a = 0; a < _width; a++)
                    for (int b = 0; b <= a; b++)
                        _band[(s + a) * (_p + 1) + (a - b)] += _values[o + a] * _values[o + b];
            }
            if (!BandedCholesky.Factor(_band, n, _p))
                throw new InvalidOperationException("The least-squares cue spline's normal equations are singular.");
        }

        /// <summary>Writes the fitted spline at every frame; <paramref name="approx"/> may be the input buffer.</summary>
        public void Fit(ReadOnlySpan<double> y, Span<double> approx)
        {
            Span<double> c = _coef;
            c.Clear();
            if (_width == 4) AccumulateRuns(y, c);
            else
                for (int f = 0; f < y.Length; f++)
                {
                    int s = _start[f], o = f * _width;
                    for (int k = 0; k < _width; k++) c[s + k] += _values[o + k] * y[f];
                }
            BandedCholesky.Solve(_band, _n, _p, c);
            if (_width == 4) EvaluateRuns(c, approx);
            else
                for (int f = 0; f < approx.Length; f++)
                {
                    int s = _start[f], o = f * _width;
                    double sum = 0;
                    for (int k = 0; k < _width; k++) sum += _values[o + k] * c[s + k];
                    approx[f] = sum;
                }
        }

        /// <summary>True when <see cref="FitLanes"/> serves this spline (4 or more knots).</summary>
        public bool FitsLanes => _width == 4;

        /// <summary>
        /// <see cref="Fit"/> of <c>Vector&lt;double&gt;.Count</c> signals at once, lane l of <c>y[f]</c> being signal l's frame f:
        /// lane by lane the very operations of <see cref="Fit"/> in the same order (so the same bits), with the signals'
        /// dependency chains (the band solve's, above all) overlapped instead of run one after another.
        /// </summary>
        public void FitLanes(ReadOnlySpan<Vector<double>> y, Span<Vector<double>> approx)
        {
            if (_width != 4) throw new InvalidOperationException("Lane fits need at least 4 knots.");
            Span<Vector<double>> c = _laneCoef ??= new Vector<double>[_n];
            c.Clear();
            int m = y.Length, f = 0;
            int[] start = _start;
            double[] v = _values;
            while (f < m)
            {
                int s = start[f];
                Vector<double> a0 = Vector<double>.Zero, a1 = a0, a2 = a0, a3 = a0;
                for (; f < m && start[f] == s; f++)
                {
                    Vector<double> yf = y[f];
                    int o = 4 * f;
                    a0 += new Vector<double>(v[o]) * yf; a1 += new Vector<double>(v[o + 1]) * yf;
                    a2 += new Vector<double>(v[o + 2]) * yf; a3 += new Vector<double>(v[o + 3]) * yf;
                }
                c[s] += a0; c[s + 1] += a1; c[s + 2] += a2; c[s + 3] += a3;
            }
            BandedCholesky.SolveLanes(_band, _n, _p, c);
            f = 0;
            while (f < m)
            {
                int s = start[f];
                Vector<double> c0 = c[s], c1 = c[s + 1], c2 = c[s + 2], c3 = c[s + 3];
                for (; f < m && start[f] == s; f++)
                {
                    int o = 4 * f;
                    approx[f] = new Vector<double>(v[o]) * c0 + new Vector<double>(v[o + 1]) * c1 + new Vector<double>(v[o + 2]) * c2 + new Vector<double>(v[o + 3]) * c3;
                }
            }
        }

        // Frames between two knots share their 4 basis functions: summing such a run in registers avoids a
        // store-to-load chain through the same 4 coefficients at every frame.
        void AccumulateRuns(ReadOnlySpan<double> y, Span<double> c)
        {
            int m = y.Length, f = 0;
            int[] start = _start;
            double[] v = _values;
            while (f < m)
            {
                int s = start[f];
                double a0 = 0, a1 = 0, a2 = 0, a3 = 0;
                for (; f < m && start[f] == s; f++)
                {
                    double yf = y[f];
                    int o = 4 * f;
                    a0 += v[o] * yf; a1 += v[o + 1] * yf; a2 += v[o + 2] * yf; a3 += v[o + 3] * yf;
                }
                c[s] += a0; c[s + 1] += a1; c[s + 2] += a2; c[s + 3] += a3;
            }
        }

        void EvaluateRuns(ReadOnlySpan<double> c, Span<double> approx)
        {
            int m = approx.Length, f = 0;
            int[] start = _start;
            double[] v = _values;
            while (f < m)
            {
                int s = start[f];
                double c0 = c[s], c1 = c[s + 1], c2 = c[s + 2], c3 = c[s + 3];
                for (; f < m && start[f] == s; f++)
                {
                    int o = 4 * f;
                    approx[f] = v[o] * c0 + v[o + 1] * c1 + v[o + 2] * c2 + v[o + 3] * c3;
                }
            }
        }

        static void Add(double[] nat, int index, double value, ref int lo, ref int hi)
        {
            nat[index] += value;
            if (index < lo) lo = index;
            if (index > hi) hi = index;
        }

        /// <summary>The 4 cubic B-splines nonzero on knot span <paramref name="span"/> at x (de Boor / Cox recursion).</summary>
        static void CubicBasis(double[] u, int span, double x, Span<double> basis, Span<double> left, Span<double> right)
        {
            basis[0] = 1;
            for (int j = 1; j <= 3; j++)
            {
                left[j] = x - u[span + 1 - j];
                right[j] = u[span + j] - x;
                double saved = 0;
                for (int r = 0; r < j; r++)
                {
                    double temp = basis[r] / (right[r + 1] + left[j - r]);
                    basis[r] = saved + right[r + 1] * temp;
                    saved = left[j - r] * temp;
                }
                basis[j] = saved;
            }
        }
    }
}

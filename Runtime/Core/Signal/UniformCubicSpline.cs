using System;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Signal
{
    /// <summary>
    /// The natural cubic spline through samples at frames 0, 1, ..., n - 1, evaluated at fractional frames; the same curve
    /// as MathNet's <c>CubicSpline.InterpolateNaturalSorted</c> on those knots. The one implementation: resampling
    /// (<see cref="Evaluate"/>, <see cref="EvaluateLanes"/>) and signals read one instant at a time
    /// (<see cref="CubicSignals"/>: <see cref="SecondDerivatives"/> once, then <see cref="At"/>) run the same solve and
    /// the same evaluation, so they give the same bits.
    /// </summary>
    /// <remarks>Hand-written because resampling every DOF of every clip to the analysis rate was a measured hot path:
    /// MathNet builds a general spline per signal (about 1 ms for a 64-DOF, 273-frame clip); on uniform knots one
    /// tridiagonal factorisation serves every signal of that length, and evaluation needs no search.</remarks>
    internal sealed class UniformCubicSpline
    {
        readonly int _n;
        readonly double[] _factor; // modified diagonal of the Thomas algorithm for M[i-1] + 4 M[i] + M[i+1] = rhs
        readonly double[] _m;

        /// <summary>Prepares splines over <paramref name="sampleCount"/> uniformly spaced samples (at least 1).</summary>
        public UniformCubicSpline(int sampleCount)
        {
            if (sampleCount < 1) throw new ArgumentOutOfRangeException(nameof(sampleCount), sampleCount, "At least one sample is needed.");
            _n = sampleCount;
            _m = new double[sampleCount];
            _factor = new double[Math.Max(0, sampleCount - 2)];
            double previous = 0;
            for (int i = 0; i < _factor.Length; i++)
            {
                _factor[i] = 4 - (i == 0 ? 0 : 1 / previous);
                previous = _factor[i];
            }
        }

        /// <summary>Number of samples each signal has.</summary>
        public int SampleCount => _n;

        /// <summary>Evaluates the spline through <paramref name="samples"/> at each of <paramref name="frames"/> (clamped to [0, n - 1]). Not thread-safe.</summary>
        public void Evaluate(ReadOnlySpan<double> samples, ReadOnlySpan<double> frames, Span<double> result)
        {
            SecondDerivatives(samples, _m);
            if (_n < 3) { for (int i = 0; i < frames.Length; i++) result[i] = At(samples, _m, frames[i]); return; }
            // The resampling hot path: At's cubic branch without its per-call checks for one and two samples.
            int last = _n - 1;
            for (int i = 0; i < frames.Length; i++) result[i] = Cubic(samples, _m, Clamp(frames[i], last), last);
        }

        /// <summary>
        /// The spline's second derivatives at the samples into <paramref name="m"/> (n of them; 0 at both ends, the
        /// natural end conditions): the Thomas sweep for M[i-1] + 4 M[i] + M[i+1] = 6 (y[i+1] - 2 y[i] + y[i-1]).
        /// </summary>
        public void SecondDerivatives(ReadOnlySpan<double> y, Span<double> m)
        {
            if (y.Length != _n) throw new ArgumentException($"Expected {_n} samples, got {y.Length}.", nameof(y));
            if (m.Length != _n) throw new ArgumentException($"Expected {_n} second derivatives, got {m.Length}.", nameof(m));
            m[0] = 0;
            m[_n - 1] = 0;
            int inner = _n - 2;
            // Forward sweep over the interior unknowns M[1..n-2]: m holds the eliminated right-hand sides, not yet divided
            // by the modified diagonal (EvaluateLanes runs the same operations, lane by lane).
            for (int i = 0; i < inner; i++)
            {
                double rhs = 6 * (y[i + 2] - 2 * y[i + 1] + y[i]);
                m[i + 1] = i == 0 ? rhs : rhs - m[i] / _factor[i - 1];
            }
            for (int i = inner - 1; i >= 0; i--)
            {
                double next = i == inner - 1 ? 0 : m[i + 2];
                m[i + 1] = (m[i + 1] - next) / _factor[i];
            }
        }

        /// <summary>
        /// The spline through <paramref name="y"/>, whose second derivatives are <paramref name="m"/>
        /// (<see cref="SecondDerivatives"/>), at fractional <paramref name="frame"/>, clamped to [0, n - 1] (NaN reads
        /// frame 0). One sample is a constant, two a line.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double At(ReadOnlySpan<double> y, ReadOnlySpan<double> m, double frame)
        {
            int last = y.Length - 1;
            if (last == 0) return y[0];
            double t = Clamp(frame, last);
            if (last == 1) return y[0] + (y[1] - y[0]) * t;
            return Cubic(y, m, t, last);
        }

        // The cubic on the interval holding t (already clamped to [0, last], last >= 2).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double Cubic(ReadOnlySpan<double> y, ReadOnlySpan<double> m, double t, int last)
        {
            int k = (int)t;
            if (k >= last) k = last - 1;
            double u = t - k, v = 1 - u;
            return v * y[k] + u * y[k + 1] + ((v * v * v - v) * m[k] + (u * u * u - u) * m[k + 1]) / 6.0;
        }

        /// <summary>
        /// <see cref="Evaluate"/> of <c>Vector&lt;double&gt;.Count</c> signals at once, lane l holding
        /// <paramref name="samples"/>[f * Count + l] (frame-major): the same operations per lane in the same order, so the
        /// same bits as one signal at a time, with the solves' division chains of several signals overlapping. The caller
        /// gives the second-derivative lanes (<paramref name="m"/>, n of them) and the results (frame-major too).
        /// </summary>
        /// <remarks>Only where <see cref="Vector.IsHardwareAccelerated"/> pays (not on Unity's Mono); needs n &gt;= 3.</remarks>
        public void EvaluateLanes(ReadOnlySpan<Vector<double>> samples, ReadOnlySpan<double> frames, Span<Vector<double>> m, Span<Vector<double>> result)
        {
            if (_n < 3 || samples.Length != _n || m.Length != _n) throw new ArgumentException($"Expected {_n} >= 3 sample lanes, got {samples.Length}.", nameof(samples));
            int inner = _n - 2;
            var six = new Vector<double>(6);
            var two = new Vector<double>(2);
            m[0] = Vector<double>.Zero;
            m[_n - 1] = Vector<double>.Zero;
            for (int i = 0; i < inner; i++)
            {
                Vector<double> rhs = six * (samples[i + 2] - two * samples[i + 1] + samples[i]);
                m[i + 1] = i == 0 ? rhs : rhs - m[i] / new Vector<double>(_factor[i - 1]);
            }
            for (int i = inner - 1; i >= 0; i--)
            {
                Vector<double> next = i == inner - 1 ? Vector<double>.Zero : m[i + 2];
                m[i + 1] = (m[i + 1] - next) / new Vector<double>(_factor[i]);
            }
            int last = _n - 1;
            for (int i = 0; i < frames.Length; i++)
            {
                double t = Clamp(frames[i], last);
                int k = (int)t;
                if (k >= last) k = last - 1;
                double u = t - k, v = 1 - u;
                result[i] = new Vector<double>(v) * samples[k] + new Vector<double>(u) * samples[k + 1]
                    + (new Vector<double>(v * v * v - v) * m[k] + new Vector<double>(u * u * u - u) * m[k + 1]) / six;
            }
        }

        static double Clamp(double t, double hi) => t < 0 || double.IsNaN(t) ? 0 : t > hi ? hi : t;
    }
}

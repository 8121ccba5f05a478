using System;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>
    /// Signals sampled at any fractional frame, one instant at a time, through the natural cubic spline of each (the
    /// same curve as <c>Resampling.AtFrames</c> / <c>UniformCubicSpline</c>): the second derivatives are solved once
    /// here, so sampling an instant costs a few multiplications per signal and allocates nothing. What a clip player
    /// does for the runtime path outside Unity.
    /// </summary>
    public sealed class CubicFrames
    {
        readonly double[][] _y, _m;

        /// <summary>Prepares <paramref name="signals"/> (DOF-major <c>[dof][frame]</c>, at least one frame each, equal lengths).</summary>
        /// <exception cref="ArgumentException">No frames or unequal lengths.</exception>
        public CubicFrames(double[][] signals)
        {
            if (signals == null) throw new ArgumentNullException(nameof(signals));
            int n = signals.Length > 0 ? signals[0].Length : 0;
            _y = signals;
            _m = new double[signals.Length][];
            for (int d = 0; d < signals.Length; d++)
            {
                if (signals[d] == null || signals[d].Length != n || n == 0)
                    throw new ArgumentException($"Signal {d} has {signals[d]?.Length ?? 0} frames; every signal needs the same number, at least 1 ({n}).", nameof(signals));
                _m[d] = SecondDerivatives(signals[d]);
            }
            FrameCount = n;
        }

        /// <summary>Frames per signal.</summary>
        public int FrameCount { get; }
        /// <summary>Number of signals.</summary>
        public int Count => _y.Length;

        /// <summary>Signal <paramref name="signal"/> at fractional <paramref name="frame"/>, clamped to [0, n - 1].</summary>
        public double At(int signal, double frame)
        {
            double[] y = _y[signal];
            int last = y.Length - 1;
            if (last == 0) return y[0];
            double t = frame < 0 || double.IsNaN(frame) ? 0 : frame > last ? last : frame;
            int k = (int)t;
            if (k >= last) k = last - 1;
            double u = t - k, v = 1 - u;
            double[] m = _m[signal];
            return v * y[k] + u * y[k + 1] + ((v * v * v - v) * m[k] + (u * u * u - u) * m[k + 1]) / 6.0;
        }

        // Natural spline on unit spacing: M[i-1] + 4 M[i] + M[i+1] = 6 (y[i+1] - 2 y[i] + y[i-1]), M at the ends 0.
        static double[] SecondDerivatives(double[] y)
        {
            int n = y.Length;
            var m = new double[n];
            if (n < 3) return m;
            var c = new double[n];
            var r = new double[n];
            for (int i = 1; i < n - 1; i++)
            {
                double rhs = 6 * (y[i + 1] - 2 * y[i] + y[i - 1]);
                double diag = 4 - (i > 1 ? c[i - 1] : 0);
                c[i] = 1 / diag;
                r[i] = (rhs - (i > 1 ? r[i - 1] : 0)) / diag;
            }
            for (int i = n - 2; i >= 1; i--) m[i] = r[i] - c[i] * m[i + 1];
            return m;
        }
    }
}

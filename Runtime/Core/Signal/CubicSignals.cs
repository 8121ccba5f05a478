#nullable enable
using System;

namespace MotionStyle.Core.Signal
{
    /// <summary>
    /// Equal-length signals read at any fractional frame, one instant at a time, through each one's natural cubic spline
    /// (<see cref="UniformCubicSpline"/>, the curve resampling uses, to the bit): the second derivatives are solved once
    /// here, so reading an instant costs a few multiplications per signal and allocates nothing. What a clip player does
    /// for the runtime path outside Unity.
    /// </summary>
    internal sealed class CubicSignals
    {
        readonly double[][] _y, _m;

        /// <summary>Prepares <paramref name="signals"/> (DOF-major <c>[dof][frame]</c>, at least one frame each, equal lengths; kept, not copied).</summary>
        /// <exception cref="ArgumentException">No frames or unequal lengths.</exception>
        public CubicSignals(double[][] signals)
        {
            if (signals == null) throw new ArgumentNullException(nameof(signals));
            int n = signals.Length > 0 ? signals[0]?.Length ?? 0 : 0;
            for (int d = 0; d < signals.Length; d++)
                if (signals[d] == null || signals[d].Length != n || n == 0)
                    throw new ArgumentException($"Signal {d} has {signals[d]?.Length ?? 0} frames; every signal needs the same number, at least 1 ({n}).", nameof(signals));
            _y = signals;
            _m = new double[signals.Length][];
            UniformCubicSpline? spline = n > 0 ? new UniformCubicSpline(n) : null;
            for (int d = 0; d < signals.Length; d++)
            {
                _m[d] = new double[n];
                spline!.SecondDerivatives(signals[d], _m[d]);
            }
            FrameCount = n;
        }

        /// <summary>Frames per signal.</summary>
        public int FrameCount { get; }
        /// <summary>Number of signals.</summary>
        public int Count => _y.Length;

        /// <summary>Signal <paramref name="signal"/> at fractional <paramref name="frame"/>, clamped to [0, n - 1] (NaN reads frame 0).</summary>
        public double At(int signal, double frame) => UniformCubicSpline.At(_y[signal], _m[signal], frame);
    }
}

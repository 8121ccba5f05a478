using System;
using System.Numerics;
using System.Runtime.InteropServices;
using MotionStyle.Core.Signal;

namespace MotionStyle.Core.Motion
{
    /// <summary>
    /// Named, weighted signals (degrees of freedom) at one frame rate: what every analysis step works on,
    /// indifferent to where the signals came from (BVH joint rotations, humanoid muscles, root height).
    /// Layout: DOF-major, one contiguous array per DOF: <c>Signals[dof][frame]</c>.
    /// </summary>
    public sealed class DofMatrix
    {
        /// <summary>Creates a matrix over existing arrays (not copied).</summary>
        /// <exception cref="ArgumentException">Counts disagree, a signal has another length, a weight is negative or a value is not finite.</exception>
        public DofMatrix(string[] names, double[] weights, double frameRate, double[][] signals)
        {
            Names = names ?? throw new ArgumentNullException(nameof(names));
            Weights = weights ?? throw new ArgumentNullException(nameof(weights));
            Signals = signals ?? throw new ArgumentNullException(nameof(signals));
            if (names.Length != signals.Length || weights.Length != signals.Length)
                throw new ArgumentException($"{names.Length} names, {weights.Length} weights and {signals.Length} signals must agree.", nameof(signals));
            if (!(frameRate > 0) || double.IsInfinity(frameRate))
                throw new ArgumentException($"Frame rate must be positive and finite, got {frameRate}.", nameof(frameRate));
            FrameRate = frameRate;
            FrameCount = signals.Length > 0 ? signals[0].Length : 0;
            for (int d = 0; d < signals.Length; d++)
            {
                if (signals[d] == null || signals[d].Length != FrameCount)
                    throw new ArgumentException($"DOF '{names[d]}' has {signals[d]?.Length ?? 0} frames, expected {FrameCount}.", nameof(signals));
                if (!(weights[d] >= 0) || double.IsInfinity(weights[d]))
                    throw new ArgumentException($"DOF '{names[d]}' has weight {weights[d]}; weights must be finite and non-negative.", nameof(weights));
                double[] s = signals[d];
                for (int f = 0; f < s.Length; f++)
                    if (double.IsNaN(s[f]) || double.IsInfinity(s[f]))
                        throw new ArgumentException($"DOF '{names[d]}' is not finite at frame {f}.", nameof(signals));
            }
        }

        /// <summary>DOF names, e.g. "Spine.rx" or "Hips.height".</summary>
        public string[] Names { get; }
        /// <summary>Per-DOF weights (Eq. 3's u); 0 leaves a DOF out of alignment and similarity.</summary>
        public double[] Weights { get; }
        /// <summary>Sampling rate, Hz.</summary>
        public double FrameRate { get; }
        /// <summary>Samples per signal.</summary>
        public int FrameCount { get; }
        /// <summary>Number of DOFs.</summary>
        public int DofCount => Signals.Length;
        /// <summary>The signals, DOF-major.</summary>
        public double[][] Signals { get; }
        /// <summary>Duration from first to last sample, seconds.</summary>
        public double DurationSeconds => FrameCount > 1 ? (FrameCount - 1) / FrameRate : 0;

        /// <summary>Index of the DOF named <paramref name="name"/>, or -1.</summary>
        public int IndexOf(string name) => Array.IndexOf(Names, name);

        /// <summary>
        /// The same signals at <paramref name="frameRate"/> Hz over the same duration, by natural cubic spline
        /// interpolation. The last sample stays at the clip's last instant.
        /// </summary>
        public DofMatrix Resample(double frameRate)
        {
            if (!(frameRate > 0) || frameRate > 10000)
                throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "Frame rate must be in (0, 10000] Hz.");
            if (Math.Abs(frameRate - FrameRate) < 1e-9) return new DofMatrix(Names, Weights, FrameRate, CloneSignals());
            int newCount = ResampledFrameCount(FrameCount, FrameRate, frameRate);
            double[][] signals = ResampleSignals(Signals, FrameRate, frameRate, newCount);
            return new DofMatrix((string[])Names.Clone(), (double[])Weights.Clone(), frameRate, signals);
        }

        /// <summary>Frames needed to cover the same duration at another rate.</summary>
        public static int ResampledFrameCount(int frames, double fromRate, double toRate) =>
            frames <= 1 ? frames : Math.Max(2, (int)Math.Round((frames - 1) * toRate / fromRate) + 1);

        /// <summary>Cubic resampling of one signal sampled at <paramref name="fromRate"/> to <paramref name="count"/> samples at <paramref name="toRate"/>.</summary>
        public static double[] ResampleSignal(double[] signal, double fromRate, double toRate, int count) =>
            ResampleSignals(new[] { signal }, fromRate, toRate, count)[0];

        /// <summary>Cubic resampling of equal-length signals; one spline factorisation serves them all.</summary>
        static double[][] ResampleSignals(double[][] signals, double fromRate, double toRate, int count)
        {
            var result = new double[signals.Length][];
            int n = signals.Length > 0 ? signals[0].Length : 0;
            var frames = new double[count];
            for (int i = 0; i < count; i++) frames[i] = Math.Min(i * fromRate / toRate, Math.Max(0, n - 1));
            var spline = new UniformCubicSpline(Math.Max(1, n));
            int d0 = 0;
            // Where Vector<double> is accelerated (.NET), Count signals at a time: the same bits (see EvaluateLanes), and
            // resampling is most of encoding a clip to the analysis rate.
            if (Vector.IsHardwareAccelerated && n >= 3 && signals.Length >= 2) d0 = ResampleLanes(signals, spline, frames, result);
            for (int d = d0; d < signals.Length; d++)
            {
                result[d] = new double[count];
                if (n > 0) spline.Evaluate(signals[d], frames, result[d]);
            }
            return result;
        }

        /// <summary>Resamples whole blocks of <c>Vector&lt;double&gt;.Count</c> signals into <paramref name="result"/>; returns the first signal left.</summary>
        static int ResampleLanes(double[][] signals, UniformCubicSpline spline, double[] frames, double[][] result)
        {
            int width = Vector<double>.Count, n = signals[0].Length, count = frames.Length, blocks = signals.Length / width;
            var samples = new Vector<double>[n];
            var m = new Vector<double>[n];
            var lanes = new Vector<double>[count];
            Span<double> samplesFlat = MemoryMarshal.Cast<Vector<double>, double>(samples);
            ReadOnlySpan<double> lanesFlat = MemoryMarshal.Cast<Vector<double>, double>(lanes);
            for (int b = 0; b < blocks; b++)
            {
                for (int l = 0; l < width; l++)
                {
                    double[] signal = signals[b * width + l];
                    if (signal.Length != n) throw new ArgumentException("Signals must all have the same length.", nameof(signals));
                    for (int f = 0; f < n; f++) samplesFlat[f * width + l] = signal[f];
                }
                spline.EvaluateLanes(samples, frames, m, lanes);
                for (int l = 0; l < width; l++)
                {
                    var r = new double[count];
                    for (int f = 0; f < count; f++) r[f] = lanesFlat[f * width + l];
                    result[b * width + l] = r;
                }
            }
            return blocks * width;
        }

        /// <summary>A deep copy of the signals.</summary>
        public double[][] CloneSignals()
        {
            var copy = new double[DofCount][];
            for (int d = 0; d < DofCount; d++) copy[d] = (double[])Signals[d].Clone();
            return copy;
        }

        /// <summary>A matrix with the same names, weights and rate over other signals.</summary>
        public DofMatrix WithSignals(double[][] signals) => new DofMatrix(Names, Weights, FrameRate, signals);
    }
}

using System;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// The timing of a blend of SF sets: how fast the target's steps play (cadence) and how fast it covers ground
    /// (speed). Both combine geometrically over the sets, <c>cadence = exp(w * sum_i w_i ln T_i)</c> and
    /// <c>speed = exp(w * sum_i w_i ln s_i)</c>, so one set at weight 1 has its own ratios, the neutral (every weight 0
    /// or intensity 0) has 1 and 1, and halfway between two sets is their geometric mean. A product of powers is smooth
    /// in the weights, so a smooth weight fade gives a smooth change of rate; and the clock integrates the rates, so
    /// the gait phase never jumps when they change.
    /// </summary>
    public readonly struct StyleRates
    {
        /// <summary>Creates rates.</summary>
        public StyleRates(double periodRatio, double speedRatio) { PeriodRatio = periodRatio; SpeedRatio = speedRatio; }

        /// <summary>The style's gait-cycle period over the target's (the cycle ratio; above 1 steps slower). The target's pose plays at 1 / this.</summary>
        public double PeriodRatio { get; }
        /// <summary>The style's ground speed over the target's (the speed ratio; below 1 is slower). The result lasts 1 / this over the same path.</summary>
        public double SpeedRatio { get; }
        /// <summary>Ground covered per second of the target's pose time, over the target's (stride ratio): root motion streamed at the pose's rate is scaled by this.</summary>
        public double RootMotionScale => SpeedRatio * PeriodRatio;
        /// <summary>The neutral's rates: 1 and 1.</summary>
        public static StyleRates Neutral => new StyleRates(1, 1);
    }

    /// <summary>
    /// Combines the sets' ratios into <see cref="StyleRates"/> (see there). Allocation-free. Each set's ratio and the
    /// blend's cadence and speed are kept within <see cref="MinRatio"/>..<see cref="MaxRatio"/>: weights and intensity
    /// above 1 exaggerate (0.25 at weight 5 is 1/1024), and a clock that runs a thousand times slower, or not at all,
    /// is no style. Offline application refuses such a blend (<see cref="IsInRange"/>); a player, which cannot refuse a
    /// frame, plays it at the bound.
    /// </summary>
    internal static class StyleTiming
    {
        /// <summary>Smallest and largest ratio honoured, of one set and of a blend; values outside are clamped (a ratio of 0 would stop the clock).</summary>
        public const double MinRatio = 0.05, MaxRatio = 20;

        static readonly double LogMin = Math.Log(MinRatio), LogMax = Math.Log(MaxRatio);

        /// <summary>
        /// True when the blend's cadence and speed, before the clamp, are within <see cref="MinRatio"/>..<see cref="MaxRatio"/>
        /// (and finite): what offline application checks before it plays anything.
        /// </summary>
        /// <param name="weights">The sets' weights.</param>
        /// <param name="logCadence">The sets' logarithmic cycle ratios (<see cref="LogRatio"/>).</param>
        /// <param name="logSpeed">The sets' logarithmic speed ratios.</param>
        /// <param name="intensity">The intensity (style weight) on the whole blend.</param>
        /// <param name="cadence">The blend's cadence before the clamp (may be 0 or infinite).</param>
        /// <param name="speed">The blend's speed before the clamp.</param>
        public static bool IsInRange(double[] weights, double[] logCadence, double[] logSpeed, double intensity, out double cadence, out double speed)
        {
            Sums(weights, logCadence, logSpeed, out double c, out double s);
            cadence = Math.Exp(intensity * c);
            speed = Math.Exp(intensity * s);
            return InRange(intensity * c) && InRange(intensity * s);
        }

        // A tiny margin so a set at exactly the bound (ratio 1/20 at weight 1) stays in range whatever the rounding of ln.
        static bool InRange(double log) => log >= LogMin - 1e-12 && log <= LogMax + 1e-12;

        // exp of the clamped log rate; a non-finite one (NaN weights) is the neutral's 1. Inlined: a call per rate on Mono.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double Rate(double log) => double.IsNaN(log) ? 1 : Math.Exp(log < LogMin ? LogMin : log > LogMax ? LogMax : log);

        /// <summary>
        /// Rates for the first <paramref name="count"/> weights, with the sets' logarithmic cadence and speed ratios
        /// (<see cref="LogRatio"/>), scaled by <paramref name="intensity"/>.
        /// </summary>
        public static StyleRates Blend<TFloats>(TFloats weights, double[] logCadence, double[] logSpeed, int count, double intensity)
            where TFloats : struct, IBuffer<float>
        {
            double c = 0, s = 0;
            for (int i = 0; i < count; i++)
            {
                c += weights[i] * logCadence[i];
                s += weights[i] * logSpeed[i];
            }
            return new StyleRates(Rate(intensity * c), Rate(intensity * s));
        }

        /// <summary>Rates for weights held as doubles (see the other overload).</summary>
        /// <exception cref="ArgumentException">The arrays differ in length.</exception>
        public static StyleRates Blend(double[] weights, double[] logCadence, double[] logSpeed, double intensity)
        {
            Sums(weights, logCadence, logSpeed, out double c, out double s);
            return new StyleRates(Rate(intensity * c), Rate(intensity * s));
        }

        static void Sums(double[] weights, double[] logCadence, double[] logSpeed, out double c, out double s)
        {
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            if (logCadence == null) throw new ArgumentNullException(nameof(logCadence));
            if (logSpeed == null) throw new ArgumentNullException(nameof(logSpeed));
            if (weights.Length != logCadence.Length || weights.Length != logSpeed.Length)
                throw new ArgumentException($"{weights.Length} weights for {logCadence.Length} cadence and {logSpeed.Length} speed ratios.", nameof(weights));
            c = 0; s = 0;
            for (int i = 0; i < weights.Length; i++)
            {
                c += weights[i] * logCadence[i];
                s += weights[i] * logSpeed[i];
            }
        }

        /// <summary>ln of the clamped ratio; 0 (ratio 1) for a non-finite or non-positive one.</summary>
        public static double LogRatio(double ratio)
        {
            if (!(ratio > 0) || double.IsInfinity(ratio)) return 0;
            return Math.Log(ratio < MinRatio ? MinRatio : ratio > MaxRatio ? MaxRatio : ratio);
        }
    }
}

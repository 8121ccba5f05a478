using System;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// The bound neutral clip's gait phase (cycles) as a function of its normalised time. Sampled at k / (n - 1)
    /// over one play of the clip; a looped clip's phase is made to advance by a whole number of cycles per loop,
    /// so the gait (and the style keyed by it) runs on across the seam without a jump.
    /// </summary>
    internal sealed class PhaseMap
    {
        readonly double[] _phase;
        readonly double _cyclesPerPlay;

        PhaseMap(double[] phase, bool looped)
        {
            _phase = phase;
            Looped = looped;
            _cyclesPerPlay = phase[phase.Length - 1] - phase[0];
        }

        /// <summary>Whether the clip loops.</summary>
        public bool Looped { get; }
        /// <summary>Gait cycles in one play of the clip (a whole number for looped clips).</summary>
        public double CyclesPerPlay => _cyclesPerPlay;
        /// <summary>Number of samples.</summary>
        public int Samples => _phase.Length;

        /// <summary>A phase that advances evenly: <paramref name="cyclesPerPlay"/> cycles per play, starting at <paramref name="phaseAtStart"/>.</summary>
        /// <exception cref="ArgumentException">The cycle count is not finite and positive.</exception>
        public static PhaseMap Linear(double cyclesPerPlay, double phaseAtStart = 0, bool looped = true)
        {
            if (!(cyclesPerPlay > 0) || double.IsInfinity(cyclesPerPlay))
                throw new ArgumentException($"Cycles per play must be finite and positive, got {cyclesPerPlay}.", nameof(cyclesPerPlay));
            return FromSamples(new[] { phaseAtStart, phaseAtStart + cyclesPerPlay }, looped);
        }

        /// <summary>
        /// A map from unwrapped phase samples (cycles, non-decreasing) at normalised times k / (n - 1). For a looped
        /// clip the total is rounded to the nearest whole number of cycles (at least 1) and the difference spread
        /// evenly over the clip, which changes the phase rate by the mismatch's fraction (a clip trimmed to 1.95
        /// cycles advances 2.6 % faster in phase).
        /// </summary>
        /// <exception cref="ArgumentException">Fewer than 2 samples, or a non-finite sample.</exception>
        public static PhaseMap FromSamples(double[] phaseCycles, bool looped)
        {
            if (phaseCycles == null) throw new ArgumentNullException(nameof(phaseCycles));
            if (phaseCycles.Length < 2) throw new ArgumentException($"A phase map needs at least 2 samples, got {phaseCycles.Length}.", nameof(phaseCycles));
            var phase = new double[phaseCycles.Length];
            for (int k = 0; k < phase.Length; k++)
            {
                if (double.IsNaN(phaseCycles[k]) || double.IsInfinity(phaseCycles[k]))
                    throw new ArgumentException($"Phase sample {k} is {phaseCycles[k]}.", nameof(phaseCycles));
                phase[k] = phaseCycles[k];
            }
            if (looped)
            {
                int last = phase.Length - 1;
                double total = phase[last] - phase[0];
                double whole = Math.Max(1, Math.Round(total));
                for (int k = 1; k <= last; k++) phase[k] += (whole - total) * k / last;
            }
            return new PhaseMap(phase, looped);
        }

        /// <summary>
        /// The phase at <paramref name="playTime"/>: clip time over clip length, counting plays (2.25 is a quarter into
        /// the third play). Looped clips add <see cref="CyclesPerPlay"/> per completed play; others clamp to 0..1.
        /// Allocation-free.
        /// </summary>
        public double PhaseAt(double playTime)
        {
            if (!(playTime - playTime == 0)) return _phase[0]; // NaN or infinite: x - x is NaN (IsNaN/IsInfinity are calls on Mono)
            double plays = 0, u = playTime;
            if (Looped)
            {
                plays = Math.Floor(playTime);
                u = playTime - plays;
            }
            else if (u < 0) u = 0;
            else if (u > 1) u = 1;
            return PhaseAtSample(plays, u * (_phase.Length - 1));
        }

        /// <summary>
        /// The phase at fractional sample <paramref name="sample"/> (0..<see cref="Samples"/> - 1) of the play after
        /// <paramref name="wholePlays"/> whole ones (0 for an open clip): <see cref="PhaseAt"/> at
        /// <c>wholePlays + sample / (Samples - 1)</c>, for a caller that has split the time already (<see cref="GaitLoop"/>).
        /// </summary>
        /// <remarks>
        /// The sample pair is TableSampling.Locate's on an open table (<see cref="TableSampling.OpenPairStart"/>), without
        /// Locate's call: the player reads this every frame, and on Mono the call with its three out parameters cost more
        /// than the lookup.
        /// </remarks>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal double PhaseAtSample(double wholePlays, double sample)
        {
            double[] phase = _phase;
            int k = TableSampling.OpenPairStart(sample, phase.Length);
            return wholePlays * _cyclesPerPlay + phase[k] + (phase[k + 1] - phase[k]) * (sample - k);
        }
    }
}

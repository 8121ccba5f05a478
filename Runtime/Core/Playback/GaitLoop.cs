#nullable enable
using System;
using System.Runtime.CompilerServices;
using MotionStyle.Core.Features;
using MotionStyle.Core.Signal;

namespace MotionStyle.Core.Playback
{
    /// <summary>Which target frames make the pose at one instant, and the gait phase there.</summary>
    public struct PoseSample
    {
        /// <summary>Target frame (at the analysis rate) whose pose is taken.</summary>
        public double FrameA;
        /// <summary>The same phase one lap earlier, blended in near a loop seam.</summary>
        public double FrameB;
        /// <summary>Weight of <see cref="FrameB"/>, 0..1.</summary>
        public double BlendB;
        /// <summary>Unwrapped gait phase, cycles.</summary>
        public double PhaseCycles;
    }

    /// <summary>
    /// A gait target played for as long as the style needs: the pose clock (unwrapped target frames, advancing at the
    /// style's cadence) maps to the target frames to show. When the clock runs past the target's end, the target's
    /// whole cycles are looped, cross-fading between the same phase of two laps over <see cref="SeamCycles"/> of a
    /// cycle before each seam so no pose jumps. A clip authored as a loop (<see cref="Looped"/>) simply wraps.
    /// Built once per target; <see cref="Locate"/> is allocation-free.
    /// </summary>
    public sealed class GaitLoop
    {
        /// <summary>Cross-fade length before a loop seam, in gait cycles.</summary>
        public const double SeamCycles = 0.25;

        readonly double[] _phase;
        readonly PhaseMap? _looped;
        readonly double _last, _lo, _hi, _cyclesPerFrame, _lap;

        GaitLoop(double[] phase, PhaseMap? looped)
        {
            _phase = phase;
            _looped = looped;
            int m = phase.Length;
            _last = m - 1;
            _lo = phase[0];
            _hi = phase[m - 1];
            _cyclesPerFrame = m > 1 ? (_hi - _lo) / _last : 0;
            _lap = Math.Floor(_hi - _lo - SeamCycles);
        }

        /// <summary>Frames of the target.</summary>
        public int FrameCount => _phase.Length;
        /// <summary>Whether the target is an authored loop (wraps) rather than an open clip (looped by whole cycles with seam blends).</summary>
        public bool Looped => _looped != null;

        /// <summary>An open target with gait phase <paramref name="phaseCycles"/> per frame (unwrapped, non-decreasing).</summary>
        /// <exception cref="ArgumentException">Fewer than 2 frames or a non-finite phase.</exception>
        public static GaitLoop Open(double[] phaseCycles)
        {
            Check(phaseCycles);
            return new GaitLoop((double[])phaseCycles.Clone(), null);
        }

        /// <summary>A target authored as a loop: its phase (<see cref="PhaseMap"/>) advances a whole number of cycles per play.</summary>
        /// <exception cref="ArgumentException">Fewer than 2 frames or a non-finite phase.</exception>
        public static GaitLoop Loop(double[] phaseCycles)
        {
            Check(phaseCycles);
            return new GaitLoop((double[])phaseCycles.Clone(), PhaseMap.FromSamples(phaseCycles, true));
        }

        /// <summary>
        /// The pose at pose clock <paramref name="poseFrame"/> (target frames since the start, unwrapped). An open target
        /// is looped only when <paramref name="loops"/> (the result needs more steps than the target holds); otherwise it
        /// plays as it is, so a result as long as the target is the target itself.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)] // into the player's Sample: a call fewer per frame on Mono
        public void Locate(double poseFrame, bool loops, out PoseSample sample)
        {
            double raw = poseFrame > 0 && !double.IsInfinity(poseFrame) ? poseFrame : 0;
            if (_looped != null) LocateLooped(raw, out sample);
            else LocateOpen(raw, loops, out sample);
        }

        // Each path its own small method: Mono's JIT gives a method one stack frame for all its paths and keeps its
        // doubles there, so the common path of a player on a looped clip pays for none of the open path's.
        void LocateOpen(double raw, bool loops, out PoseSample sample)
        {
            sample = default;
            loops &= _lap >= 1;
            if (raw <= _last || !loops)
            {
                double frame = raw <= _last ? raw : _last; // Math.Min, a call on Mono (raw is not NaN)
                double p = raw <= _last ? LinearInterpolation.At(_phase, frame) : _hi + (raw - _last) * _cyclesPerFrame;
                sample.FrameA = sample.FrameB = frame;
                sample.PhaseCycles = p;
                if (loops && p > _hi - SeamCycles) Seam(p, ref sample);
                return;
            }
            double unwrapped = _hi + (raw - _last) * _cyclesPerFrame;
            double k = Math.Ceiling((unwrapped - _hi) / _lap);
            double inLap = unwrapped - k * _lap;
            sample.FrameA = sample.FrameB = LinearInterpolation.FrameOf(_phase, inLap);
            sample.PhaseCycles = unwrapped;
            if (inLap > _hi - SeamCycles) Seam(inLap, ref sample);
        }

        // An authored loop wraps.
        void LocateLooped(double raw, out PoseSample sample)
        {
            double plays = raw / _last; // _last >= 1: a target has at least 2 frames
            double whole = Math.Floor(plays);
            double frame = (plays - whole) * _last;
            sample.FrameA = sample.FrameB = frame;
            sample.BlendB = 0;
            sample.PhaseCycles = _looped!.PhaseAtSample(whole, frame); // PhaseAt(plays): the map's samples are the target's frames
        }

        void Seam(double inLap, ref PoseSample sample)
        {
            double t = (inLap - (_hi - SeamCycles)) / SeamCycles;
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            sample.BlendB = t * t * (3 - 2 * t);
            sample.FrameB = LinearInterpolation.FrameOf(_phase, inLap - _lap);
        }

        static void Check(double[] phaseCycles)
        {
            if (phaseCycles == null) throw new ArgumentNullException(nameof(phaseCycles));
            if (phaseCycles.Length < 2) throw new ArgumentException($"A gait target needs at least 2 frames, got {phaseCycles.Length}.", nameof(phaseCycles));
            for (int f = 0; f < phaseCycles.Length; f++)
                if (double.IsNaN(phaseCycles[f]) || double.IsInfinity(phaseCycles[f]))
                    throw new ArgumentException($"Gait phase at frame {f} is {phaseCycles[f]}.", nameof(phaseCycles));
        }
    }
}

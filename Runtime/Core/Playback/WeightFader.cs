using System;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Cross-fades a list of blend weights (one per SF set) to new targets over a time, along <see cref="FadeCurve"/>:
    /// every weight arrives exactly when the fade ends, moves monotonically and without a kink, and a fade started
    /// mid-fade continues from the current weights and velocities. Weights that sum to 1 before and after keep
    /// summing to 1 throughout a fade from rest. Allocation-free per step; it grows only when channels are added.
    /// </summary>
    public sealed class WeightFader
    {
        // One record per weight (one bounds check per weight and frame on Mono, where five arrays were five). The change
        // (target - start) and the start slope (start velocity times the duration) are fixed for a fade, so they are
        // kept with it rather than recomputed every frame; the values are the same bits.
        struct Channel
        {
            public double Start, StartVelocity, Target, Value, Velocity;
            public double Delta, Slope;
        }

        Channel[] _channels = Array.Empty<Channel>();
        double _elapsed, _duration;
        const double EndToleranceSeconds = 1e-9;

        /// <summary>Creates a fader with <paramref name="count"/> weights, all 0 and at rest.</summary>
        public WeightFader(int count = 0) { Resize(count); }

        /// <summary>Number of weights.</summary>
        public int Count { get; private set; }
        /// <summary>True while a fade is under way.</summary>
        public bool IsFading => _elapsed < _duration;
        /// <summary>Seconds left until the current fade ends (0 when none is under way).</summary>
        public double RemainingSeconds => IsFading ? _duration - _elapsed : 0;
        /// <summary>Weight <paramref name="index"/> now.</summary>
        public double this[int index] => _channels[index].Value;
        /// <summary>Weight <paramref name="index"/>'s velocity now, per second.</summary>
        public double Velocity(int index) => _channels[index].Velocity;
        /// <summary>The weight <paramref name="index"/> is fading to.</summary>
        public double Target(int index) => _channels[index].Target;

        /// <summary>
        /// Sets the number of weights; new weights are 0 and at rest, removed ones are dropped. Allocates only
        /// when the count grows past what it has held before.
        /// </summary>
        public void Resize(int count)
        {
            if (count < 0) throw new ArgumentOutOfRangeException(nameof(count), count, "The weight count must be non-negative.");
            if (count > _channels.Length) Array.Resize(ref _channels, Math.Max(count, 2 * _channels.Length));
            for (int i = count; i < Count; i++) _channels[i] = default;
            Count = count;
        }

        /// <summary>
        /// Removes weight <paramref name="index"/>, shifting the later ones down (when its set leaves the list).
        /// </summary>
        public void RemoveAt(int index)
        {
            if (index < 0 || index >= Count) throw new ArgumentOutOfRangeException(nameof(index));
            for (int i = index; i < Count - 1; i++) _channels[i] = _channels[i + 1];
            _channels[Count - 1] = default;
            Count--;
        }

        /// <summary>Sets the target of weight <paramref name="index"/> without starting a fade (call <see cref="Begin"/> after setting every target).</summary>
        public void SetTarget(int index, double target)
        {
            if (index < 0 || index >= Count) throw new ArgumentOutOfRangeException(nameof(index));
            if (double.IsNaN(target) || double.IsInfinity(target)) throw new ArgumentException($"Weight targets must be finite, got {target}.", nameof(target));
            ref Channel c = ref _channels[index];
            c.Target = target;
            c.Delta = target - c.Start;
        }

        /// <summary>
        /// Starts a fade of every weight from where it is now to its target, reaching it in exactly
        /// <paramref name="durationSeconds"/>; 0 (or less) jumps at once.
        /// </summary>
        public void Begin(double durationSeconds)
        {
            double duration = durationSeconds > 0 && !double.IsInfinity(durationSeconds) ? durationSeconds : 0;
            for (int i = 0; i < Count; i++)
            {
                ref Channel c = ref _channels[i];
                c.Start = c.Value;
                c.StartVelocity = FadeCurve.ClampStartVelocity(c.Value, c.Target, c.Velocity, duration);
                c.Delta = c.Target - c.Start;
                c.Slope = c.StartVelocity * duration;
                if (duration == 0) { c.Value = c.Target; c.Velocity = 0; }
            }
            _elapsed = 0;
            _duration = duration;
        }

        /// <summary>Advances the fade by <paramref name="deltaSeconds"/> (negative or non-finite steps count as 0).</summary>
        public void Step(double deltaSeconds)
        {
            if (!IsFading) return;
            if (deltaSeconds > 0 && !double.IsInfinity(deltaSeconds)) _elapsed += deltaSeconds;
            // Frame times summed in floating point land a hair short of the duration; a nanosecond left is done.
            if (_elapsed >= _duration - EndToleranceSeconds) _elapsed = _duration;
            // FadeCurve.Evaluate per weight, its ends decided once for all of them (the fade is under way, so the
            // duration is positive) and its basis computed once: the weights fade in step.
            int count = Count;
            if (_elapsed >= _duration)
            {
                for (int i = 0; i < count; i++) { ref Channel c = ref _channels[i]; c.Value = c.Target; c.Velocity = 0; }
                return;
            }
            if (!(_elapsed > 0))
            {
                for (int i = 0; i < count; i++) { ref Channel c = ref _channels[i]; c.Value = c.Start; c.Velocity = c.StartVelocity; }
                return;
            }
            FadeCurve.At(_elapsed / _duration, out FadeCurve.Basis basis);
            double duration = _duration;
            for (int i = 0; i < count; i++)
            {
                ref Channel c = ref _channels[i];
                c.Value = FadeCurve.Value(basis, c.Start, c.Delta, c.Slope);
                c.Velocity = FadeCurve.Velocity(basis, c.Delta, c.Slope, duration);
            }
        }

        /// <summary>Copies the current weights to <paramref name="destination"/>[0..Count) as floats.</summary>
        public void CopyTo<TFloats>(TFloats destination) where TFloats : struct, IBuffer<float>
        {
            Channel[] channels = _channels;
            int count = Count;
            for (int i = 0; i < count; i++) destination[i] = (float)channels[i].Value;
        }
    }
}

using System;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Follows the direction the body travels, frame by frame, and cross-fades each set between its two tables:
    /// the full cycle form (the set's own direction, or a quarter turn from it) and the posture-only table
    /// (<see cref="DirectionRule"/>: the opposite direction). A locomotion blend tree that goes from walking forward to
    /// walking backward therefore needs no rebind. Slots are laid out <c>[full_0 .. full_n-1, postureOnly_0 .. postureOnly_n-1]</c>
    /// (<see cref="SlotCount"/>); the set weights are split between them by <see cref="Split{TSets, TSlots}"/>. The
    /// timing is not keyed to the direction (cadence and speed transfer either way), so the clock never jumps.
    /// Allocation-free per frame.
    /// </summary>
    public sealed class DirectionFollower
    {
        /// <summary>
        /// Duration of the cross-fade between a set's two tables, seconds: about a third of a gait cycle, long enough
        /// that no frame's change exceeds the walk's own frame-to-frame motion, short against the second the smoothed
        /// velocity takes to turn round.
        /// </summary>
        public const double DefaultFadeSeconds = 0.4;

        readonly TravelDirection[] _setTravel;
        readonly TravelTracker _tracker;
        readonly WeightFader _postureOnly;
        readonly double _fadeSeconds;

        /// <summary>
        /// Follows a blend of sets extracted from clips travelling <paramref name="setTravel"/>, starting on a target
        /// travelling <paramref name="initial"/> (the bound clip's whole-clip direction), whose velocities
        /// (<see cref="Step"/>) are in the units of a rig of <paramref name="rigScale"/> (its legs over 90 cm, in its own
        /// unit; 1 for cm of a human-scale body).
        /// </summary>
        /// <exception cref="ArgumentException">The fade is negative or not finite, or the scale not positive and finite.</exception>
        public DirectionFollower(TravelDirection[] setTravel, TravelDirection initial, double fadeSeconds = DefaultFadeSeconds, double rigScale = 1)
        {
            if (setTravel == null) throw new ArgumentNullException(nameof(setTravel));
            if (!(fadeSeconds >= 0) || double.IsInfinity(fadeSeconds)) throw new ArgumentException($"The fade must be a non-negative time, got {fadeSeconds}.", nameof(fadeSeconds));
            _setTravel = (TravelDirection[])setTravel.Clone();
            _tracker = new TravelTracker(initial, rigScale);
            _fadeSeconds = fadeSeconds;
            _postureOnly = new WeightFader(setTravel.Length);
            Retarget();
            _postureOnly.Begin(0);
        }

        /// <summary>Number of sets.</summary>
        public int SetCount => _setTravel.Length;
        /// <summary>Slots (tables) the split weights drive: two per set.</summary>
        public int Slots => SlotCount(_setTravel.Length);
        /// <summary>The direction the body travels now.</summary>
        public TravelDirection Direction => _tracker.Direction;
        /// <summary>True while a set is cross-fading between its tables.</summary>
        public bool IsFading => _postureOnly.IsFading;
        /// <summary>The share of set <paramref name="set"/>'s weight on its posture-only table now, 0..1.</summary>
        public double PostureOnlyShare(int set) => _postureOnly[set];

        /// <summary>Slots for <paramref name="sets"/> sets: the full tables, then the posture-only ones.</summary>
        public static int SlotCount(int sets) => 2 * sets;

        /// <summary>
        /// Advances by <paramref name="deltaSeconds"/> with the root's horizontal velocity in the body's heading frame,
        /// cm/s (<paramref name="forwardCmPerSecond"/> towards the facing, <paramref name="leftCmPerSecond"/> to the left):
        /// a change of direction starts the sets' cross-fades.
        /// </summary>
        public void Step(double deltaSeconds, double forwardCmPerSecond, double leftCmPerSecond)
        {
            TravelDirection before = _tracker.Direction;
            if (_tracker.Step(deltaSeconds, forwardCmPerSecond, leftCmPerSecond) != before)
            {
                Retarget();
                _postureOnly.Begin(_fadeSeconds);
            }
            _postureOnly.Step(deltaSeconds);
        }

        /// <summary>
        /// Writes the slot weights for <paramref name="setWeights"/> (<see cref="SetCount"/> of them) to
        /// <paramref name="slotWeights"/> (<see cref="Slots"/>): set i's weight times (1 - its posture-only share) on
        /// slot i, times the share on slot <see cref="SetCount"/> + i.
        /// </summary>
        public void Split<TSets, TSlots>(TSets setWeights, TSlots slotWeights)
            where TSets : struct, IBuffer<float>
            where TSlots : struct, IBuffer<float>
        {
            int n = _setTravel.Length;
            for (int i = 0; i < n; i++)
            {
                float w = setWeights[i], share = (float)_postureOnly[i];
                slotWeights[i] = w * (1 - share);
                slotWeights[n + i] = w * share;
            }
        }

        void Retarget()
        {
            for (int i = 0; i < _setTravel.Length; i++)
                _postureOnly.SetTarget(i, DirectionRule.For(_setTravel[i], _tracker.Direction) == DirectionTransfer.PostureOnly ? 1 : 0);
        }
    }
}

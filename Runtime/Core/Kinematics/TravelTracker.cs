using System;
using System.Runtime.CompilerServices;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// The direction a body travels, followed frame by frame from the root's horizontal velocity in the body's heading
    /// frame: the velocity smoothed over <see cref="SmoothingSeconds"/>, then classified into
    /// <see cref="TravelDirections"/>' sectors with <see cref="HysteresisDegrees"/> of hysteresis; below
    /// <see cref="MinimumCmPerSecond"/> the last direction stays. The per-clip measure (<see cref="TravelDirections.Classify(MotionClip)"/>)
    /// is the same steps' mean over the whole clip. Allocation-free.
    /// </summary>
    sealed class TravelTracker
    {
        /// <summary>
        /// Time constant of the velocity's smoothing, seconds: a walk's velocity swings within every step (a backward
        /// walk's body surges and stalls), and half a gait cycle (dataset-1 walks: 1.0-1.2 s) averages most of that
        /// swing while a change of direction is followed within about a second.
        /// </summary>
        public const double SmoothingSeconds = 0.5;

        /// <summary>How far inside a new sector the smoothed angle must be before the direction changes, degrees.</summary>
        public const double HysteresisDegrees = 10;

        /// <summary>
        /// Speed below which the direction is kept, cm/s for a 90 cm leg (scaled by the rig given at construction): half the
        /// slowest walks of the corpora (elderly, about 50 cm/s).
        /// Below it, as a walk stops and turns round, the velocity's angle is mostly sway.
        /// </summary>
        public const double MinimumCmPerSecond = 25;

        double _forward, _left;
        bool _primed;
        readonly double _rigScale;
        // The smoothing factor of the last step's length: frames of one length (a fixed frame rate) reuse it rather
        // than take an exp each (a call into libm on Mono).
        double _smoothingDelta, _smoothingFactor;

        // Tangents of the angles a little (a relative 1e-9, far beyond the rounding of atan2 and of the degrees) inside
        // a sector's edges: a velocity within them is certainly in that sector (see KeepsDirection).
        static readonly double InsideForwardTan = Math.Tan(TravelDirections.SectorHalfWidthDegrees * Math.PI / 180) * (1 - 1e-9);
        static readonly double InsideSidewaysTan = Math.Tan((90 - TravelDirections.SectorHalfWidthDegrees) * Math.PI / 180) * (1 - 1e-9);

        /// <summary>
        /// Starts travelling <paramref name="initial"/> (the whole clip's direction, measured at bind time) on a rig of
        /// <paramref name="rigScale"/> (its legs over 90 cm in its own length unit, <c>RigScale</c>; 1 for velocities in
        /// cm of a human-scale body, as Unity's humanoid root motion gives).
        /// </summary>
        /// <exception cref="ArgumentException">The scale is not positive and finite.</exception>
        public TravelTracker(TravelDirection initial, double rigScale = 1)
        {
            if (!(rigScale > 0) || double.IsInfinity(rigScale)) throw new ArgumentException($"The rig scale must be positive and finite, got {rigScale}.", nameof(rigScale));
            Direction = initial;
            _rigScale = rigScale;
        }

        /// <summary>The direction now.</summary>
        public TravelDirection Direction { get; private set; }

        /// <summary>
        /// Advances by <paramref name="deltaSeconds"/> with the root's velocity now (the rig's length unit per second), towards the facing
        /// (<paramref name="forwardCmPerSecond"/>) and the body's left (<paramref name="leftCmPerSecond"/>). Steps that
        /// are not positive and velocities that are not finite change nothing.
        /// </summary>
        public TravelDirection Step(double deltaSeconds, double forwardCmPerSecond, double leftCmPerSecond)
        {
            // x - x is 0 for a finite x and NaN otherwise: a subtraction and a compare where IsNaN/IsInfinity are calls on Mono.
            if (!(deltaSeconds > 0) || !(deltaSeconds - deltaSeconds == 0) || !(forwardCmPerSecond - forwardCmPerSecond == 0)
                || !(leftCmPerSecond - leftCmPerSecond == 0)) return Direction;
            if (!_primed)
            {
                _forward = forwardCmPerSecond;
                _left = leftCmPerSecond;
                _primed = true;
            }
            else
            {
                if (deltaSeconds != _smoothingDelta)
                {
                    _smoothingDelta = deltaSeconds;
                    _smoothingFactor = 1 - Math.Exp(-deltaSeconds / SmoothingSeconds);
                }
                double a = _smoothingFactor;
                _forward += a * (forwardCmPerSecond - _forward);
                _left += a * (leftCmPerSecond - _left);
            }
            if (KeepsDirection(Direction, _forward, _left)) return Direction;
            double speed = Math.Sqrt(_forward * _forward + _left * _left) / _rigScale;
            double angle = Math.Atan2(_left, _forward) * 180 / Math.PI;
            Direction = TravelDirections.FromAngle(angle, speed, Direction, HysteresisDegrees, MinimumCmPerSecond);
            return Direction;
        }

        // True when the hysteresis classification certainly keeps `direction`: the velocity lies inside its sector (then
        // it is the candidate sector, and it is kept at any speed: below the minimum the last direction stays). What a body
        // walking one way meets every frame, decided without the square root and the atan2 (Mono: an x87 fsqrt and a
        // libm call) and the same answer; anything near an edge, and the in-place start, takes the full classification.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static bool KeepsDirection(TravelDirection direction, double forward, double left)
        {
            double k;
            switch (direction)
            {
                case TravelDirection.Forward: k = forward * InsideForwardTan; return left <= k && -left <= k;
                case TravelDirection.Backward: k = -forward * InsideForwardTan; return left <= k && -left <= k;
                case TravelDirection.Left: k = left * InsideSidewaysTan; return forward <= k && -forward <= k;
                case TravelDirection.Right: k = -left * InsideSidewaysTan; return forward <= k && -forward <= k;
                default: return false;
            }
        }
    }
}

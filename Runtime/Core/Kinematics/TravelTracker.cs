using System;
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
            if (!(deltaSeconds > 0) || double.IsInfinity(deltaSeconds) || !IsFinite(forwardCmPerSecond) || !IsFinite(leftCmPerSecond)) return Direction;
            if (!_primed)
            {
                _forward = forwardCmPerSecond;
                _left = leftCmPerSecond;
                _primed = true;
            }
            else
            {
                double a = 1 - Math.Exp(-deltaSeconds / SmoothingSeconds);
                _forward += a * (forwardCmPerSecond - _forward);
                _left += a * (leftCmPerSecond - _left);
            }
            double speed = Math.Sqrt(_forward * _forward + _left * _left) / _rigScale;
            double angle = Math.Atan2(_left, _forward) * 180 / Math.PI;
            Direction = TravelDirections.FromAngle(angle, speed, Direction, HysteresisDegrees, MinimumCmPerSecond);
            return Direction;
        }

        static bool IsFinite(double x) => !double.IsNaN(x) && !double.IsInfinity(x);
    }
}

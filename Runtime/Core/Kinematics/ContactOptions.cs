using System;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>How a foot point's horizontal speed at a frame is estimated.</summary>
    public enum ContactSpeed
    {
        /// <summary>Central difference over frames f - 1 and f + 1.</summary>
        Central,
        /// <summary>
        /// The slower of the two one-sided differences (f - 1 to f, f to f + 1): a frame counts as still when the foot
        /// stays put on either side of it. A central difference spans two frame intervals (67 ms at 30 fps), so on a
        /// run, whose toe holds still for only 2-3 frames, it blurs the touchdown's and push-off's motion into the
        /// stance and leaves one still frame or none.
        /// </summary>
        SlowerSide,
    }

    /// <summary>
    /// Thresholds for <see cref="FootContactDetector"/>. Distances and speeds are given for a leg of
    /// <see cref="ReferenceLegLengthCm"/> and scaled by the rig's mean leg length, so one set of values suits
    /// children, adults and giants; the frame counts follow from seconds and the clip's frame rate.
    /// </summary>
    /// <remarks>
    /// Enter and exit thresholds differ (hysteresis): a foot must come close and slow to start a contact, and
    /// must clearly rise or move to end it, so a foot hovering near one threshold does not flicker.
    /// </remarks>
    public sealed class ContactOptions
    {
        /// <summary>Leg length (thigh plus shin, cm) for which the distance and speed thresholds are given.</summary>
        public double ReferenceLegLengthCm { get; set; } = RigScale.ReferenceLegLengthCm;
        /// <summary>When false, thresholds are used as given, whatever the leg length.</summary>
        public bool ScaleWithLegLength { get; set; } = true;
        /// <summary>Percentile (0..100) of each foot point's height over the clip taken as that point's floor level.</summary>
        public double FloorPercentile { get; set; } = 5;
        /// <summary>Height above the floor (cm) below which a point may start a contact.</summary>
        public double EnterHeightCm { get; set; } = 5;
        /// <summary>Height above the floor (cm) above which a point no longer holds a contact.</summary>
        public double ExitHeightCm { get; set; } = 7;
        /// <summary>Horizontal speed (cm/s) below which a point may start a contact.</summary>
        public double EnterSpeedCmPerSecond { get; set; } = 20;
        /// <summary>Horizontal speed (cm/s) above which a point no longer holds a contact.</summary>
        public double ExitSpeedCmPerSecond { get; set; } = 30;
        /// <summary>
        /// Contacts shorter than this are dropped: 0.05 s is 2 frames at 30 fps, 3 at 60, 6 at 120. A run's toe holds
        /// still for 2-3 frames at 30 fps: with 0.1 s (3 frames) the detector found 133 of the 145 stances of the 15
        /// dataset-1 runs, with 0.05 s 144 (measured 2026-12-17). A walk's stances last 10 frames or more at 30 fps:
        /// on the 54 shared walks the shorter minimum changes 2 of 812 stances.
        /// </summary>
        public double MinContactSeconds { get; set; } = 0.05;
        /// <summary>Gaps between two contacts of one foot shorter than this are filled (0.1 s: 1 or 2 frames at 30 fps).</summary>
        public double MinGapSeconds { get; set; } = 0.1;
        /// <summary>
        /// How a point's speed is estimated. Central by default: <see cref="ContactSpeed.SlowerSide"/> also finds 144 run
        /// stances but lengthens every walk stance by a frame at each end, and pinning a foot on its take-off frame
        /// makes the thigh jump (10.8 vs 8.2 degrees per frame on dataset-2_walk_normal_001).
        /// </summary>
        public ContactSpeed Speed { get; set; } = ContactSpeed.Central;

        /// <summary>The defaults above.</summary>
        public static ContactOptions Default => new ContactOptions();

        /// <summary>Distance and speed scale for a rig with this mean leg length (1 when scaling is off).</summary>
        public double ScaleFor(double legLengthCm) => ScaleWithLegLength ? legLengthCm / ReferenceLegLengthCm : 1.0;

        /// <summary>Whole frames for a duration in seconds at <paramref name="frameRate"/> Hz (at least 1).</summary>
        public static int Frames(double seconds, double frameRate) => Math.Max(1, (int)Math.Round(seconds * frameRate));

        /// <summary>Throws when a value is out of range.</summary>
        /// <exception cref="ArgumentException">Names the offending option.</exception>
        public void Validate()
        {
            Positive(ReferenceLegLengthCm, nameof(ReferenceLegLengthCm));
            if (!(FloorPercentile >= 0 && FloorPercentile <= 100))
                throw new ArgumentException($"{nameof(FloorPercentile)} must be in 0..100, got {FloorPercentile}.", nameof(FloorPercentile));
            Positive(EnterHeightCm, nameof(EnterHeightCm));
            Positive(EnterSpeedCmPerSecond, nameof(EnterSpeedCmPerSecond));
            if (!(ExitHeightCm >= EnterHeightCm))
                throw new ArgumentException($"{nameof(ExitHeightCm)} ({ExitHeightCm}) must be at least {nameof(EnterHeightCm)} ({EnterHeightCm}).", nameof(ExitHeightCm));
            if (!(ExitSpeedCmPerSecond >= EnterSpeedCmPerSecond))
                throw new ArgumentException($"{nameof(ExitSpeedCmPerSecond)} ({ExitSpeedCmPerSecond}) must be at least {nameof(EnterSpeedCmPerSecond)} ({EnterSpeedCmPerSecond}).", nameof(ExitSpeedCmPerSecond));
            NonNegative(MinContactSeconds, nameof(MinContactSeconds));
            NonNegative(MinGapSeconds, nameof(MinGapSeconds));
        }

        static void Positive(double value, string name)
        {
            if (!(value > 0) || double.IsInfinity(value)) throw new ArgumentException($"{name} must be positive and finite, got {value}.", name);
        }

        static void NonNegative(double value, string name)
        {
            if (!(value >= 0) || double.IsInfinity(value)) throw new ArgumentException($"{name} must be non-negative and finite, got {value}.", name);
        }
    }
}

#nullable enable
using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// Finds when each foot is planted: its ankle or toe is near the floor and nearly still, with hysteresis and a
    /// minimum duration (the cleanup rule of ARCHITECTURE.md, after Kovar et al. 2002 and orangeduck's Motion-Matching).
    /// </summary>
    public static class FootContactDetector
    {
        /// <summary>
        /// Detects contacts on <paramref name="clip"/>. The floor level of each point (ankle, toe) is the
        /// <see cref="ContactOptions.FloorPercentile"/> of that point's world height over both feet and all frames;
        /// speeds are horizontal, by central differences. A foot is in contact when either of its points is below
        /// the height threshold and slower than the speed threshold.
        /// </summary>
        /// <param name="clip">The motion (cm, Y up).</param>
        /// <param name="legs">The legs, e.g. from <see cref="LegDetection.Detect"/>.</param>
        /// <param name="options">Thresholds, or null for <see cref="ContactOptions.Default"/>.</param>
        /// <returns>Per-foot flags and intervals; an empty clip gives empty tracks.</returns>
        /// <exception cref="ArgumentException">An option is out of range.</exception>
        public static FootContacts Detect(MotionClip clip, LegRig legs, ContactOptions? options = null)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (legs == null) throw new ArgumentNullException(nameof(legs));
            options ??= ContactOptions.Default;
            options.Validate();
            FootTrajectories paths = FootTrajectories.Compute(clip, legs);
            int frames = clip.FrameCount;
            double ankleFloor = Floor(paths.Ankle, options.FloorPercentile);
            double toeFloor = Floor(paths.Toe, options.FloorPercentile);

            double scale = options.ScaleFor(legs.MeanLengthCm);
            var thresholds = new Thresholds(options.EnterHeightCm * scale, options.ExitHeightCm * scale,
                options.EnterSpeedCmPerSecond * scale, options.ExitSpeedCmPerSecond * scale);
            int minContact = ContactOptions.Frames(options.MinContactSeconds, clip.FrameRate);
            int minGap = options.MinGapSeconds > 0 ? ContactOptions.Frames(options.MinGapSeconds, clip.FrameRate) : 0;

            var tracks = new FootContactTrack[legs.Count];
            for (int leg = 0; leg < legs.Count; leg++)
            {
                var flags = new bool[frames];
                bool inContact = false;
                for (int f = 0; f < frames; f++)
                {
                    double ankleHeight = paths.Ankle[leg][f].Y - ankleFloor, toeHeight = paths.Toe[leg][f].Y - toeFloor;
                    double ankleSpeed = Speed(paths.Ankle[leg], f, clip.FrameRate, options.Speed), toeSpeed = Speed(paths.Toe[leg], f, clip.FrameRate, options.Speed);
                    inContact = inContact
                        ? thresholds.Holds(ankleHeight, ankleSpeed) || thresholds.Holds(toeHeight, toeSpeed)
                        : thresholds.Starts(ankleHeight, ankleSpeed) || thresholds.Starts(toeHeight, toeSpeed);
                    flags[f] = inContact;
                }
                // Gaps first: a one-frame dropout inside a stance must not split it into two short contacts
                // that the duration rule would then delete.
                FillShortGaps(flags, minGap);
                RemoveShortRuns(flags, minContact);
                tracks[leg] = new FootContactTrack(flags);
            }
            return new FootContacts(tracks[0], tracks[1], clip.FrameRate, ankleFloor, toeFloor);
        }

        readonly struct Thresholds
        {
            readonly double _enterHeight, _exitHeight, _enterSpeed, _exitSpeed;

            public Thresholds(double enterHeight, double exitHeight, double enterSpeed, double exitSpeed)
            {
                _enterHeight = enterHeight; _exitHeight = exitHeight; _enterSpeed = enterSpeed; _exitSpeed = exitSpeed;
            }

            public bool Starts(double height, double speed) => height < _enterHeight && speed < _enterSpeed;
            public bool Holds(double height, double speed) => height < _exitHeight && speed < _exitSpeed;
        }

        static double Floor(Vec3[][] points, double percentile)
        {
            int n = 0;
            foreach (Vec3[] p in points) n += p.Length;
            var heights = new double[n];
            int k = 0;
            foreach (Vec3[] p in points)
                foreach (Vec3 v in p) heights[k++] = v.Y;
            return FootTrajectories.Percentile(heights, percentile);
        }

        // Horizontal speed, cm/s: central difference inside the clip (or the slower one-sided difference), one-sided at
        // its ends, 0 for a single frame.
        internal static double Speed(Vec3[] path, int f, double frameRate, ContactSpeed mode = ContactSpeed.Central)
        {
            if (path.Length < 2) return 0;
            int a = Math.Max(0, f - 1), b = Math.Min(path.Length - 1, f + 1);
            if (mode == ContactSpeed.SlowerSide && a < f && f < b)
                return Math.Min(FootTrajectories.Horizontal(path[f] - path[a]), FootTrajectories.Horizontal(path[b] - path[f])) * frameRate;
            return FootTrajectories.Horizontal(path[b] - path[a]) * frameRate / (b - a);
        }

        /// <summary>Closes off-runs shorter than <paramref name="minGap"/> frames between two on-frames.</summary>
        internal static void FillShortGaps(bool[] flags, int minGap)
        {
            int lastOn = -1;
            for (int f = 0; f < flags.Length; f++)
            {
                if (!flags[f]) continue;
                int gap = f - lastOn - 1;
                if (lastOn >= 0 && gap > 0 && gap < minGap)
                    for (int g = lastOn + 1; g < f; g++) flags[g] = true;
                lastOn = f;
            }
        }

        /// <summary>Clears on-runs shorter than <paramref name="minRun"/> frames.</summary>
        internal static void RemoveShortRuns(bool[] flags, int minRun)
        {
            int start = -1;
            for (int f = 0; f <= flags.Length; f++)
            {
                bool on = f < flags.Length && flags[f];
                if (on && start < 0) start = f;
                else if (!on && start >= 0)
                {
                    if (f - start < minRun)
                        for (int g = start; g < f; g++) flags[g] = false;
                    start = -1;
                }
            }
        }
    }
}

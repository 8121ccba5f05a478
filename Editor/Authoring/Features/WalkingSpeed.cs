using System;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Core.Features
{
    /// <summary>How fast a take travels: the motion root's horizontal speed along its path, sway removed.</summary>
    public static class WalkingSpeed
    {
        /// <summary>
        /// Mean horizontal speed (cm/s) of <paramref name="root"/> sampled at <paramref name="frameRate"/>: the path is
        /// smoothed by a centred moving average over <paramref name="windowSeconds"/> (one gait cycle removes the
        /// side-to-side sway of each step), then its length is divided by the duration. 0 for fewer than 2 frames.
        /// </summary>
        public static double MeanCmPerSecond(RootTrack root, double frameRate, double windowSeconds)
        {
            int n = root.FrameCount;
            if (n < 2) return 0;
            int radius = Math.Max(0, (int)Math.Round(0.5 * windowSeconds * frameRate));
            radius = Math.Min(radius, (n - 1) / 2);
            double length = 0, px = 0, pz = 0;
            for (int i = 0; i < n; i++)
            {
                int lo = Math.Max(0, i - radius), hi = Math.Min(n - 1, i + radius);
                double sx = 0, sz = 0;
                for (int k = lo; k <= hi; k++) { sx += root.X[k]; sz += root.Z[k]; }
                double x = sx / (hi - lo + 1), z = sz / (hi - lo + 1);
                if (i > 0) length += Math.Sqrt((x - px) * (x - px) + (z - pz) * (z - pz));
                px = x; pz = z;
            }
            return length / ((n - 1) / frameRate);
        }

        /// <summary>Below this root speed (cm/s) a take counts as in place and gets no speed ratio.</summary>
        public const double MinTravelCmPerSecond = 5.0;

        /// <summary>
        /// The set's speed ratio, style speed over neutral speed (cm/s each); null where either was not measured or
        /// either take stays in place (at most <see cref="MinTravelCmPerSecond"/>).
        /// </summary>
        public static double? Ratio(double? styleCmPerSecond, double? neutralCmPerSecond) =>
            styleCmPerSecond is double style && neutralCmPerSecond is double neutral && neutral > MinTravelCmPerSecond && style > MinTravelCmPerSecond
                ? style / neutral : (double?)null;
    }
}

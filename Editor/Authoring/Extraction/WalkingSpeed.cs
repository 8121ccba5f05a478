using System;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>How fast a take travels: the motion root's horizontal speed along its path, sway removed.</summary>
    public static class WalkingSpeed
    {
        /// <summary>
        /// Mean horizontal speed (cm/s) of <paramref name="root"/> sampled at <paramref name="frameRate"/>: the path is
        /// smoothed by a centred moving average over <paramref name="windowSeconds"/> (one gait cycle removes the
        /// side-to-side sway of each step), then its length is divided by the duration. 0 for fewer than 2 frames.
        /// </summary>
        /// <remarks>
        /// The window narrows symmetrically at the ends (<see cref="MovingAverage.Shrinking"/>), so the smoothed path keeps
        /// the take's first and last positions and its net travel. A window truncated at the ends pulls them inward by up
        /// to half a window: on a one-cycle loop (the window is the take) that about halved the measured speed, and the
        /// dataset-1 runs' speed ratios against their one-cycle neutral came out up to 1.7 times too high (angry 1.81,
        /// 1.06 now).
        /// </remarks>
        public static double MeanCmPerSecond(RootTrack root, double frameRate, double windowSeconds)
        {
            int n = root.FrameCount;
            if (n < 2) return 0;
            int radius = Math.Max(0, (int)Math.Round(0.5 * windowSeconds * frameRate));
            radius = Math.Min(radius, (n - 1) / 2);
            double[] x = MovingAverage.Shrinking(root.X, 2 * radius + 1), z = MovingAverage.Shrinking(root.Z, 2 * radius + 1);
            double length = 0;
            for (int i = 1; i < n; i++)
                length += Math.Sqrt((x[i] - x[i - 1]) * (x[i] - x[i - 1]) + (z[i] - z[i - 1]) * (z[i] - z[i - 1]));
            return length / ((n - 1) / frameRate);
        }

        /// <summary>
        /// Below this root speed a take counts as in place and gets no speed ratio: cm/s for a 90 cm leg, scaled by the
        /// rig (<c>RigScale</c>), so the same walk in metres keeps its ratio.
        /// </summary>
        public const double MinTravelCmPerSecond = 5.0;

        /// <summary>
        /// The set's speed ratio, style speed over neutral speed (each in its clip's unit per second); null where either
        /// was not measured or either take stays in place (at most <see cref="MinTravelCmPerSecond"/> times its rig's
        /// scale, <paramref name="styleRigScale"/> and <paramref name="neutralRigScale"/>: legs over 90 cm in the clip's unit).
        /// </summary>
        public static double? Ratio(double? styleCmPerSecond, double? neutralCmPerSecond, double styleRigScale = 1, double neutralRigScale = 1) =>
            styleCmPerSecond is double style && neutralCmPerSecond is double neutral
            && neutral > MinTravelCmPerSecond * neutralRigScale && style > MinTravelCmPerSecond * styleRigScale
                ? style / neutral : (double?)null;
    }
}

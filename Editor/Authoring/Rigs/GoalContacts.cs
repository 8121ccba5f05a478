#nullable enable
using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Authoring.Rigs
{
    /// <summary>
    /// Foot contacts of a humanoid clip from its foot IK goal curves ("LeftFootT.x/y/z", "RightFootT.x/y/z"), the
    /// humanoid counterpart of <see cref="FootContactDetector"/> (which needs a skeleton): a foot is planted while its
    /// goal is near the clip's floor and nearly still, with hysteresis (enter and exit thresholds), short gaps filled
    /// and short contacts dropped. Humanoid goals are stored relative to the body transform ("RootT", "RootQ"), so
    /// <see cref="ToWorld"/> puts them back in the clip's space before speeds mean anything.
    /// </summary>
    public static class GoalContacts
    {
        /// <summary>Points from three coordinate signals of equal length.</summary>
        /// <exception cref="ArgumentException">The signals differ in length.</exception>
        public static Vec3[] Path(double[] x, double[] y, double[] z)
        {
            if (x == null) throw new ArgumentNullException(nameof(x));
            if (y == null) throw new ArgumentNullException(nameof(y));
            if (z == null) throw new ArgumentNullException(nameof(z));
            if (x.Length != y.Length || x.Length != z.Length)
                throw new ArgumentException($"Coordinate signals have {x.Length}, {y.Length} and {z.Length} samples.", nameof(z));
            var path = new Vec3[x.Length];
            for (int i = 0; i < path.Length; i++) path[i] = new Vec3(x[i], y[i], z[i]);
            return path;
        }

        /// <summary>
        /// A goal path relative to the body transform, in the clip's space: <c>body + bodyRotation * goal</c> per frame.
        /// A null position or rotation is the origin or identity (a clip without root motion curves).
        /// </summary>
        /// <exception cref="ArgumentException">The arrays differ in length.</exception>
        public static Vec3[] ToWorld(Vec3[] goal, Vec3[]? bodyPosition, Quat[]? bodyRotation)
        {
            if (goal == null) throw new ArgumentNullException(nameof(goal));
            if (bodyPosition != null && bodyPosition.Length != goal.Length)
                throw new ArgumentException($"{bodyPosition.Length} body positions for {goal.Length} goal samples.", nameof(bodyPosition));
            if (bodyRotation != null && bodyRotation.Length != goal.Length)
                throw new ArgumentException($"{bodyRotation.Length} body rotations for {goal.Length} goal samples.", nameof(bodyRotation));
            var world = new Vec3[goal.Length];
            for (int i = 0; i < world.Length; i++)
            {
                Vec3 p = bodyRotation != null ? bodyRotation[i].Normalized().Rotate(goal[i]) : goal[i];
                world[i] = bodyPosition != null ? p + bodyPosition[i] : p;
            }
            return world;
        }

        /// <summary>
        /// Contacts of both feet from their goal paths (Y up, in <paramref name="centimetresPerUnit"/> cm per unit;
        /// humanoid units are about metres). Each foot's floor is the <see cref="ContactOptions.FloorPercentile"/> of
        /// both feet's heights; speeds are horizontal, by central differences. Thresholds are used as given (humanoid
        /// goals are already normalised to the avatar's scale; <see cref="ContactOptions.ScaleWithLegLength"/> is ignored).
        /// </summary>
        /// <param name="left">Left foot goal per frame.</param>
        /// <param name="right">Right foot goal per frame.</param>
        /// <param name="frameRate">Frames per second, Hz.</param>
        /// <param name="options">Thresholds, or null for <see cref="ContactOptions.Default"/>.</param>
        /// <param name="useSpeed">
        /// False to decide by height alone: for in-place clips (no root motion), where a planted foot slides back
        /// under the body at the walking speed.
        /// </param>
        /// <param name="centimetresPerUnit">Centimetres per unit of the paths.</param>
        /// <exception cref="ArgumentException">The paths differ in length, the rate is not positive, or an option is out of range.</exception>
        public static FootContacts Detect(Vec3[] left, Vec3[] right, double frameRate, ContactOptions? options = null, bool useSpeed = true,
            double centimetresPerUnit = HumanoidGait.CentimetresPerUnit)
        {
            if (left == null) throw new ArgumentNullException(nameof(left));
            if (right == null) throw new ArgumentNullException(nameof(right));
            if (left.Length != right.Length) throw new ArgumentException($"Foot paths have {left.Length} and {right.Length} samples.", nameof(right));
            if (!(frameRate > 0) || double.IsInfinity(frameRate)) throw new ArgumentException($"The frame rate must be positive, got {frameRate}.", nameof(frameRate));
            if (!(centimetresPerUnit > 0) || double.IsInfinity(centimetresPerUnit))
                throw new ArgumentException($"Centimetres per unit must be positive, got {centimetresPerUnit}.", nameof(centimetresPerUnit));
            options ??= ContactOptions.Default;
            options.Validate();

            int frames = left.Length;
            var heights = new double[2 * frames];
            for (int f = 0; f < frames; f++)
            {
                heights[f] = left[f].Y * centimetresPerUnit;
                heights[frames + f] = right[f].Y * centimetresPerUnit;
            }
            double floor = frames > 0 ? FootTrajectories.Percentile(heights, options.FloorPercentile) : 0;
            int minContact = ContactOptions.Frames(options.MinContactSeconds, frameRate);
            int minGap = options.MinGapSeconds > 0 ? ContactOptions.Frames(options.MinGapSeconds, frameRate) : 0;
            var tracks = new FootContactTrack[2];
            for (int foot = 0; foot < 2; foot++)
            {
                Vec3[] path = foot == LegRig.LeftIndex ? left : right;
                var flags = new bool[frames];
                bool inContact = false;
                for (int f = 0; f < frames; f++)
                {
                    double height = path[f].Y * centimetresPerUnit - floor;
                    double speed = useSpeed ? FootContactDetector.Speed(path, f, frameRate) * centimetresPerUnit : 0;
                    inContact = inContact
                        ? height < options.ExitHeightCm && speed < options.ExitSpeedCmPerSecond
                        : height < options.EnterHeightCm && speed < options.EnterSpeedCmPerSecond;
                    flags[f] = inContact;
                }
                // Gaps first, so a dropout inside a stance does not split it into two contacts the duration rule deletes.
                FootContactDetector.FillShortGaps(flags, minGap);
                FootContactDetector.RemoveShortRuns(flags, minContact);
                tracks[foot] = new FootContactTrack(flags);
            }
            return new FootContacts(tracks[0], tracks[1], frameRate, floor, floor);
        }
    }
}

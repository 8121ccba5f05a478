#nullable enable
using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>Which way a clip travels relative to the body's facing.</summary>
    public enum TravelDirection
    {
        /// <summary>Towards where the body faces (and the value of sets written before the field existed).</summary>
        Forward,
        /// <summary>Away from where the body faces (walking backward).</summary>
        Backward,
        /// <summary>Towards the body's left (strafing left).</summary>
        Left,
        /// <summary>Towards the body's right (strafing right).</summary>
        Right,
        /// <summary>No net travel (stepping on the spot, idle).</summary>
        InPlace,
    }

    /// <summary>
    /// Measures a clip's <see cref="TravelDirection"/> once: the motion root's horizontal displacement, frame to frame,
    /// expressed in the body's heading frame and summed. The facing comes from the hips (forward = (left hip - right
    /// hip) x up), not from the root's rest orientation, so it holds for any rig whose legs are found, whatever way
    /// its rest pose faces.
    /// </summary>
    public static class TravelDirections
    {
        /// <summary>
        /// Net speed below which a clip counts as <see cref="TravelDirection.InPlace"/>, cm/s: a tenth of the slowest walks
        /// of the corpora (elderly, about 50 cm/s), well above the drift of a capture standing still (under 1 cm/s).
        /// </summary>
        public const double InPlaceCmPerSecond = 5;

        /// <summary>Half-width of the forward and backward sectors, degrees: the sectors split the circle into quarters.</summary>
        public const double SectorHalfWidthDegrees = 45;

        /// <summary>The direction of <paramref name="clip"/>; <see cref="TravelDirection.Forward"/> when its legs or motion root cannot be found.</summary>
        public static TravelDirection Classify(MotionClip clip) => Classify(clip, out _, out _);

        /// <summary>
        /// The direction of <paramref name="clip"/>, with the angle of travel from the facing (degrees, positive to the
        /// body's left, 180 straight back) and the net speed in the heading frame (cm/s).
        /// </summary>
        public static TravelDirection Classify(MotionClip clip, out double angleDegrees, out double speedCmPerSecond)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            angleDegrees = 0;
            speedCmPerSecond = 0;
            int root = MotionRoot.Find(clip);
            LegRig legs;
            try { legs = LegDetection.Detect(clip.Skeleton); }
            catch (LegJointNotFoundException) { return TravelDirection.Forward; }
            if (root < 0 || clip.FrameCount < 2) return root < 0 ? TravelDirection.InPlace : TravelDirection.Forward;

            Vec3[] world = ForwardKinematics.WorldPositions(clip);
            int joints = clip.Skeleton.JointCount, n = clip.FrameCount;
            var path = new Vec3[n];
            var facing = new Vec3[n];
            var left = new Vec3[n];
            for (int f = 0; f < n; f++)
            {
                path[f] = world[f * joints + root];
                Vec3 lateral = world[f * joints + legs.Left.Hip] - world[f * joints + legs.Right.Hip];
                left[f] = new Vec3(lateral.X, 0, lateral.Z);
                // Right-handed, Y up (the BVH frame): forward = left x up = (-z, 0, x).
                facing[f] = new Vec3(-lateral.Z, 0, lateral.X);
            }
            return Classify(path, facing, left, clip.DurationSeconds, out angleDegrees, out speedCmPerSecond);
        }

        /// <summary>
        /// The direction of a path of <paramref name="path"/> positions (cm) over <paramref name="durationSeconds"/>, the
        /// body facing <paramref name="facing"/> with its left towards <paramref name="left"/> at each sample (any length;
        /// only their horizontal directions count). The caller gives both axes, so either handedness works: Unity's
        /// humanoid body rotation q gives facing q(+Z) and left q(-X).
        /// </summary>
        /// <exception cref="ArgumentException">The arrays differ in length.</exception>
        public static TravelDirection Classify(Vec3[] path, Vec3[] facing, Vec3[] left, double durationSeconds,
            out double angleDegrees, out double speedCmPerSecond)
        {
            if (path == null) throw new ArgumentNullException(nameof(path));
            if (facing == null) throw new ArgumentNullException(nameof(facing));
            if (left == null) throw new ArgumentNullException(nameof(left));
            if (facing.Length != path.Length || left.Length != path.Length)
                throw new ArgumentException($"{path.Length} positions, {facing.Length} facings and {left.Length} left axes.", nameof(facing));
            double along = 0, aside = 0;
            for (int f = 0; f + 1 < path.Length; f++)
            {
                // Each step is read in the heading at its middle: the mean of both samples' axes.
                Vec3 step = path[f + 1] - path[f];
                along += Component(step, facing[f] + facing[f + 1]);
                aside += Component(step, left[f] + left[f + 1]);
            }
            speedCmPerSecond = durationSeconds > 0 ? Math.Sqrt(along * along + aside * aside) / durationSeconds : 0;
            angleDegrees = Math.Atan2(aside, along) * 180 / Math.PI;
            return FromAngle(angleDegrees, speedCmPerSecond);
        }

        /// <summary>The direction of travel at <paramref name="angleDegrees"/> from the facing (positive to the left) and <paramref name="speedCmPerSecond"/>.</summary>
        public static TravelDirection FromAngle(double angleDegrees, double speedCmPerSecond)
        {
            if (!(speedCmPerSecond >= InPlaceCmPerSecond)) return TravelDirection.InPlace;
            double a = Math.Abs(angleDegrees);
            if (a <= SectorHalfWidthDegrees) return TravelDirection.Forward;
            if (a >= 180 - SectorHalfWidthDegrees) return TravelDirection.Backward;
            return angleDegrees > 0 ? TravelDirection.Left : TravelDirection.Right;
        }

        /// <summary>The name used in <c>.sfset</c> files and summaries ("forward", "backward", "left", "right", "inPlace").</summary>
        public static string Name(TravelDirection direction) => direction switch
        {
            TravelDirection.Backward => "backward",
            TravelDirection.Left => "left",
            TravelDirection.Right => "right",
            TravelDirection.InPlace => "inPlace",
            _ => "forward",
        };

        /// <summary>Parses <see cref="Name"/>'s form; false for anything else.</summary>
        public static bool TryParse(string? name, out TravelDirection direction)
        {
            for (var d = TravelDirection.Forward; d <= TravelDirection.InPlace; d++)
                if (string.Equals(name, Name(d), StringComparison.Ordinal)) { direction = d; return true; }
            direction = TravelDirection.Forward;
            return false;
        }

        // The horizontal component of step along axis's horizontal direction (0 for a vertical or zero axis).
        static double Component(Vec3 step, Vec3 axis)
        {
            double norm = Math.Sqrt(axis.X * axis.X + axis.Z * axis.Z);
            return norm < 1e-9 ? 0 : (step.X * axis.X + step.Z * axis.Z) / norm;
        }
    }
}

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
            int joints = clip.Skeleton.JointCount;
            double forward = 0, left = 0;
            for (int f = 0; f + 1 < clip.FrameCount; f++)
            {
                // The heading at the middle of the step: the mean of both frames' hip axes.
                Vec3 lateral = Hips(world, f * joints, legs) + Hips(world, (f + 1) * joints, legs);
                double lx = lateral.X, lz = lateral.Z, norm = Math.Sqrt(lx * lx + lz * lz);
                if (norm < 1e-9) continue;
                lx /= norm; lz /= norm;
                Vec3 step = world[(f + 1) * joints + root] - world[f * joints + root];
                // forward = lateral x up = (-lz, 0, lx); left = lateral.
                forward += -lz * step.X + lx * step.Z;
                left += lx * step.X + lz * step.Z;
            }
            speedCmPerSecond = Math.Sqrt(forward * forward + left * left) / clip.DurationSeconds;
            angleDegrees = Math.Atan2(left, forward) * 180 / Math.PI;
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

        static Vec3 Hips(Vec3[] world, int offset, LegRig legs)
        {
            Vec3 d = world[offset + legs.Left.Hip] - world[offset + legs.Right.Hip];
            return new Vec3(d.X, 0, d.Z);
        }
    }
}

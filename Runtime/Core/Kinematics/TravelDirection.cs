#nullable enable
using System;
using MotionStyle.Core.Features;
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
    /// expressed in the body's heading frame and summed (the per-frame form of the same steps, <see cref="TryHeadingVelocities(MotionClip, out double[], out double[])"/>,
    /// and the same sectors with hysteresis are what <see cref="TravelTracker"/> follows at run time). The facing comes from the hips (forward = (left hip - right
    /// hip) x up), not from the root's rest orientation, so it holds for any rig whose legs are found, whatever way
    /// its rest pose faces.
    /// </summary>
    public static class TravelDirections
    {
        /// <summary>
        /// Net speed below which a clip counts as <see cref="TravelDirection.InPlace"/>, cm/s for a 90 cm leg (scaled by the
        /// rig, <c>RigScale</c>: 0.05 m/s for the same walk in metres): a tenth of the slowest walks of the corpora
        /// (elderly, about 50 cm/s), well above the drift of a capture standing still (under 1 cm/s).
        /// </summary>
        public const double InPlaceCmPerSecond = 5;

        /// <summary>Half-width of the forward and backward sectors, degrees: the sectors split the circle into quarters.</summary>
        public const double SectorHalfWidthDegrees = 45;

        /// <summary>The direction of <paramref name="clip"/>; <see cref="TravelDirection.Forward"/> when its legs cannot be found, <see cref="TravelDirection.InPlace"/> without a motion root.</summary>
        public static TravelDirection Classify(MotionClip clip) => Classify(clip, out _, out _);

        /// <summary>
        /// The direction of <paramref name="clip"/>, with the angle of travel from the facing (degrees, positive to the
        /// body's left, 180 straight back) and the net speed in the heading frame (the clip's length unit per second; the
        /// in-place threshold is scaled by the rig's legs, so the direction does not depend on the unit).
        /// </summary>
        public static TravelDirection Classify(MotionClip clip, out double angleDegrees, out double speedCmPerSecond) =>
            Classify(clip, null, out angleDegrees, out speedCmPerSecond);

        /// <summary>
        /// <see cref="Classify(MotionClip, out double, out double)"/> from the clip's world positions where they were computed
        /// already (<see cref="ForwardKinematics.WorldPositions"/>; null computes them).
        /// </summary>
        internal static TravelDirection Classify(MotionClip clip, Vec3[]? worldPositions, out double angleDegrees, out double speedCmPerSecond)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            angleDegrees = 0;
            speedCmPerSecond = 0;
            if (LegDetection.TryDetect(clip.Skeleton) == null) return TravelDirection.Forward;
            if (MotionRoot.Find(clip) < 0) return TravelDirection.InPlace;
            if (!TryHeadingSteps(clip, worldPositions, out double[] along, out double[] aside)) return TravelDirection.Forward;
            return FromSteps(along, aside, clip.DurationSeconds, RigScale.Of(clip.Skeleton), out angleDegrees, out speedCmPerSecond);
        }

        /// <summary>
        /// The motion root's horizontal velocity at each frame of <paramref name="clip"/> in the body's heading frame, cm/s:
        /// towards the facing (<paramref name="forwardCmPerSecond"/>) and towards the body's left
        /// (<paramref name="leftCmPerSecond"/>), frame f holding the step from f to f + 1 (the last frame repeats the last
        /// step). What the per-frame direction (<see cref="TravelTracker"/>) follows; the whole clip's direction is their
        /// mean. False (and empty arrays) when the clip's legs or motion root cannot be found or it has under 2 frames.
        /// </summary>
        public static bool TryHeadingVelocities(MotionClip clip, out double[] forwardCmPerSecond, out double[] leftCmPerSecond) =>
            TryHeadingVelocities(clip, null, out forwardCmPerSecond, out leftCmPerSecond);

        /// <summary>
        /// <see cref="TryHeadingVelocities(MotionClip, out double[], out double[])"/> from the clip's world positions where
        /// they were computed already (<see cref="ForwardKinematics.WorldPositions"/>; null computes them).
        /// </summary>
        internal static bool TryHeadingVelocities(MotionClip clip, Vec3[]? worldPositions, out double[] forwardCmPerSecond, out double[] leftCmPerSecond)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            forwardCmPerSecond = leftCmPerSecond = Array.Empty<double>();
            if (!TryHeadingSteps(clip, worldPositions, out double[] along, out double[] aside)) return false;
            int n = clip.FrameCount;
            forwardCmPerSecond = new double[n];
            leftCmPerSecond = new double[n];
            for (int f = 0; f < n; f++)
            {
                int step = f < along.Length ? f : along.Length - 1;
                forwardCmPerSecond[f] = along[step] * clip.FrameRate;
                leftCmPerSecond[f] = aside[step] * clip.FrameRate;
            }
            return true;
        }

        // The root's displacement of each step f -> f + 1 in the heading frame (cm), the facing from the hips.
        static bool TryHeadingSteps(MotionClip clip, Vec3[]? worldPositions, out double[] along, out double[] aside)
        {
            along = aside = Array.Empty<double>();
            int root = MotionRoot.Find(clip);
            LegRig? legs = LegDetection.TryDetect(clip.Skeleton);
            if (root < 0 || legs == null || clip.FrameCount < 2) return false;
            Vec3[] world = worldPositions ?? ForwardKinematics.WorldPositions(clip);
            int joints = clip.Skeleton.JointCount, n = clip.FrameCount;
            if (world.Length != n * joints) throw new ArgumentException($"{world.Length} world positions for {n} frames of {joints} joints.", nameof(worldPositions));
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
            HeadingSteps(path, facing, left, out along, out aside);
            return true;
        }

        /// <summary>
        /// The direction of a path of <paramref name="path"/> positions (cm of a human-scale body: Unity's humanoid body position in metres times 100) over <paramref name="durationSeconds"/>, the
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
            HeadingSteps(path, facing, left, out double[] along, out double[] aside);
            return FromSteps(along, aside, durationSeconds, 1, out angleDegrees, out speedCmPerSecond);
        }

        // Each step of the path in the heading at its middle (the mean of both samples' axes), cm.
        static void HeadingSteps(Vec3[] path, Vec3[] facing, Vec3[] left, out double[] along, out double[] aside)
        {
            int steps = Math.Max(0, path.Length - 1);
            along = new double[steps];
            aside = new double[steps];
            for (int f = 0; f < steps; f++)
            {
                Vec3 step = path[f + 1] - path[f];
                along[f] = Component(step, facing[f] + facing[f + 1]);
                aside[f] = Component(step, left[f] + left[f + 1]);
            }
        }

        // The whole path's direction: its net displacement in the heading frame over the duration, classified at the speed
        // a 90 cm leg would have (rigScale: the rig's legs over that).
        static TravelDirection FromSteps(double[] along, double[] aside, double durationSeconds, double rigScale, out double angleDegrees, out double speedCmPerSecond)
        {
            double forward = 0, sideways = 0;
            for (int f = 0; f < along.Length; f++) { forward += along[f]; sideways += aside[f]; }
            speedCmPerSecond = durationSeconds > 0 ? Math.Sqrt(forward * forward + sideways * sideways) / durationSeconds : 0;
            angleDegrees = Math.Atan2(sideways, forward) * 180 / Math.PI;
            return FromAngle(angleDegrees, speedCmPerSecond / rigScale);
        }

        /// <summary>The direction of travel at <paramref name="angleDegrees"/> from the facing (positive to the left) and <paramref name="speedCmPerSecond"/> (cm/s of a 90 cm leg: a clip's speed over its rig scale).</summary>
        public static TravelDirection FromAngle(double angleDegrees, double speedCmPerSecond)
        {
            if (!(speedCmPerSecond >= InPlaceCmPerSecond)) return TravelDirection.InPlace;
            double a = Math.Abs(angleDegrees);
            if (a <= SectorHalfWidthDegrees) return TravelDirection.Forward;
            if (a >= 180 - SectorHalfWidthDegrees) return TravelDirection.Backward;
            return angleDegrees > 0 ? TravelDirection.Left : TravelDirection.Right;
        }

        /// <summary>
        /// The direction of travel at <paramref name="angleDegrees"/> and <paramref name="speedCmPerSecond"/> for a body that was
        /// travelling <paramref name="previous"/>: it changes only when the angle lies inside another sector by
        /// <paramref name="hysteresisDegrees"/> (so an angle wavering on a sector's edge does not flip it), and below
        /// <paramref name="minimumCmPerSecond"/> (standing, turning on the spot) it stays. <see cref="TravelDirection.InPlace"/>
        /// as <paramref name="previous"/> takes any sector at once.
        /// </summary>
        public static TravelDirection FromAngle(double angleDegrees, double speedCmPerSecond, TravelDirection previous, double hysteresisDegrees, double minimumCmPerSecond)
        {
            if (!(speedCmPerSecond >= Math.Max(minimumCmPerSecond, InPlaceCmPerSecond))) return previous;
            TravelDirection candidate = FromAngle(angleDegrees, speedCmPerSecond);
            if (previous == TravelDirection.InPlace || candidate == previous) return candidate;
            double a = Math.Abs(angleDegrees), h = hysteresisDegrees > 0 ? hysteresisDegrees : 0;
            bool inside = candidate switch
            {
                TravelDirection.Forward => a <= SectorHalfWidthDegrees - h,
                TravelDirection.Backward => a >= 180 - SectorHalfWidthDegrees + h,
                _ => a >= SectorHalfWidthDegrees + h && a <= 180 - SectorHalfWidthDegrees - h,
            };
            return inside ? candidate : previous;
        }

        /// <summary>The name used in <c>.sfset</c> files and summaries ("forward", "backward", "left", "right", "inPlace";
        /// the one word table of the modes a set records, <c>SetModeWords</c>). A value outside the enum is "forward".</summary>
        public static string Name(TravelDirection direction) =>
            SetModeWords.Travel.Word(direction >= TravelDirection.Forward && direction <= TravelDirection.InPlace ? direction : TravelDirection.Forward);

        /// <summary>Parses <see cref="Name"/>'s form (exactly); false, and <see cref="TravelDirection.Forward"/>, for anything else.</summary>
        public static bool TryParse(string? name, out TravelDirection direction) =>
            SetModeWords.Travel.TryParse(name, StringComparison.Ordinal, out direction);

        // The horizontal component of step along axis's horizontal direction (0 for a vertical or zero axis).
        static double Component(Vec3 step, Vec3 axis)
        {
            double norm = Math.Sqrt(axis.X * axis.X + axis.Z * axis.Z);
            return norm < 1e-9 ? 0 : (step.X * axis.X + step.Z * axis.Z) / norm;
        }
    }
}

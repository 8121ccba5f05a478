#nullable enable
using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>Gait phase of a clip, from its feet through forward kinematics.</summary>
    public static class GaitAnalysis
    {
        /// <summary>
        /// The gait phase of <paramref name="clip"/>, from the ankle heights of <paramref name="legs"/>; null when the clip
        /// is not a gait (fewer than two alternating swing peaks).
        /// </summary>
        public static GaitPhase? Phase(MotionClip clip, LegRig legs)
        {
            Vec3[] world = ForwardKinematics.WorldPositions(clip);
            return Phase(world, clip.Skeleton.JointCount, clip.FrameCount, clip.FrameRate, legs);
        }

        /// <summary>The gait phase from precomputed world positions (frame-major, <paramref name="joints"/> per frame).</summary>
        public static GaitPhase? Phase(Vec3[] world, int joints, int frames, double frameRate, LegRig legs)
        {
            var left = new double[frames];
            var right = new double[frames];
            // Heights in centimetres of a 90 cm leg, whatever the rig's units (inches, decimetres) or size: the phase's
            // "not walking" threshold (feet never 1 cm apart) is given for that leg.
            double toReference = legs.MeanLengthCm > 0 ? RigScale.ReferenceLegLengthCm / legs.MeanLengthCm : 1;
            for (int f = 0; f < frames; f++)
            {
                left[f] = world[f * joints + legs.Left.Ankle].Y * toReference;
                right[f] = world[f * joints + legs.Right.Ankle].Y * toReference;
            }
            return GaitPhase.FromFootHeights(left, right, frameRate);
        }

        /// <summary>The gait phase, or null when legs cannot be found or the clip is not a gait.</summary>
        public static GaitPhase? TryPhase(MotionClip clip) => TryPhase(clip, out _);

        /// <summary>
        /// <see cref="TryPhase(MotionClip)"/>, also giving the world positions it computed (null when the legs were not
        /// found), so the travel direction of the same clip need not compute them again.
        /// </summary>
        internal static GaitPhase? TryPhase(MotionClip clip, out Vec3[]? worldPositions)
        {
            worldPositions = null;
            LegRig? legs = LegDetection.TryDetect(clip.Skeleton);
            if (legs == null) return null;
            worldPositions = ForwardKinematics.WorldPositions(clip);
            return Phase(worldPositions, clip.Skeleton.JointCount, clip.FrameCount, clip.FrameRate, legs);
        }
    }
}

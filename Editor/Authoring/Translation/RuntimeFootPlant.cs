using System;
using MotionStyle.Authoring.Feet;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>
    /// The one foot plant of <c>apply</c> and <c>apply --runtime</c> on BVH frames, frame by frame in play order, as the Unity style job does on a generic rig
    /// (<c>StyleJob.PlantGenericLeg</c>): the neutral and styled ankle and toe at the same instant go through
    /// <see cref="FootLock.Step"/> with the neutral's contact weight, and the leg is solved by <see cref="FootPlantSolver"/>, the foot keeping its
    /// world orientation turned by the plant's yaw. No look-ahead in the stance: each frame sees only the past. With the
    /// root skate removal, each frame's root first takes what the stance feet's skate asked so far
    /// (<see cref="RootSkateCorrection"/>, as the player's root motion does) and the locked feet's skate is measured after the plant.
    /// </summary>
    static class RuntimeFootPlant
    {
        /// <summary>Plants the feet of <paramref name="styled"/> in place (its values change).</summary>
        /// <param name="styled">The played frames, styled.</param>
        /// <param name="neutral">The same frames without the style (the clip's pose under the same root).</param>
        /// <param name="legs">The legs.</param>
        /// <param name="contactWeight">Per frame and foot (0 left, 1 right), the neutral's contact weight 0..1.</param>
        /// <param name="ikWeight">Per frame, the IK's overall weight 0..1 (the player's, faded with the style's influence).</param>
        /// <param name="seconds">Per frame, the time it is shown at, s (increasing): the plant's releases decay over time.</param>
        /// <param name="removeRootSkate">Take the stance feet's skate out of the root's path too.</param>
        public static void Apply(MotionClip styled, MotionClip neutral, LegRig legs, double[][] contactWeight, double[] ikWeight, double[] seconds, bool removeRootSkate)
        {
            Skeleton skeleton = styled.Skeleton;
            int joints = skeleton.JointCount;
            var p = new Vec3[joints];
            var q = new Quat[joints];
            var np = new Vec3[joints];
            var nq = new Quat[joints];
            var ankleHeight = new double[legs.Count];
            var toeHeight = new double[legs.Count];
            var plant = new BvhFootPlant(legs, FootPlantSettings.Default, removeRootSkate ? MotionRoot.Find(styled) : -1, 1, 0);
            for (int f = 0; f < styled.FrameCount; f++)
            {
                ForwardKinematics.World(skeleton, neutral.Frame(f), np, nq);
                ForwardKinematics.World(skeleton, styled.Frame(f), p, q);
                for (int leg = 0; leg < legs.Count; leg++)
                {
                    LegJoints j = legs[leg];
                    ankleHeight[leg] = np[j.Ankle].Y;
                    toeHeight[leg] = np[j.HasToe ? j.Toe : j.Ankle].Y;
                }
                // The root takes the offset the skate asked so far, as the player's root motion does.
                plant.Step(styled.Values, styled, f, p, q, contactWeight[f], ankleHeight, toeHeight, f > 0 ? seconds[f] - seconds[f - 1] : 0, ikWeight[f]);
            }
        }
    }
}

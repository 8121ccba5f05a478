using System;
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
            var feet = new FootLockState[legs.Count];
            double legLength = legs.MeanLengthCm;
            FootPlantSettings settings = FootPlantSettings.Default;
            int root = removeRootSkate ? MotionRoot.Find(styled) : -1;
            var rootSkate = new RootSkateState();
            for (int f = 0; f < styled.FrameCount; f++)
            {
                ForwardKinematics.World(skeleton, neutral.Frame(f), np, nq);
                ForwardKinematics.World(skeleton, styled.Frame(f), p, q);
                if (root >= 0)
                {
                    // The offset the skate asked so far, as the player's root motion takes it (the neutral's feet give the
                    // plant only their heights, which a horizontal offset leaves alone).
                    RootSkateCorrection.Take(ref rootSkate, f > 0 ? seconds[f] - seconds[f - 1] : 0);
                    RootSkateCorrection.ShiftRoot(styled.Values, skeleton, f, root, RootSkateCorrection.Offset(rootSkate), p, q);
                }
                for (int leg = 0; leg < legs.Count; leg++)
                {
                    LegJoints j = legs[leg];
                    int toe = j.HasToe ? j.Toe : j.Ankle;
                    FootPlantGoal goal = FootLock.Step(ref feet[leg], feet[1 - leg], contactWeight[f][leg], np[j.Ankle], np[toe], p[j.Ankle], p[toe], legLength,
                        f > 0 ? seconds[f] - seconds[f - 1] : 0, ikWeight[f], out double yaw);
                    FootPlantCorrection.SolveLegFrame(styled.Values, styled, f, j, goal, settings, p, q, yaw);
                }
                if (root >= 0) RootSkateCorrection.Measure(ref rootSkate, feet[0], feet[1], ikWeight[f]);
            }
        }
    }
}

using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using UnityEngine;
using UnityEngine.Animations;

namespace MotionStyle.Internal
{
    /// <summary>
    /// One humanoid foot in the neutral pose, read before the style changes the stream: the foot goal, the toe bone
    /// through a <see cref="TransformStreamHandle"/> bound to the avatar's toe (Animator.GetBoneTransform), and the
    /// toe's place in the foot goal's frame, which the styled foot carries rigidly.
    /// </summary>
    /// <remarks>
    /// Reading bound bones of a humanoid in a job is what Animation Rigging's constraints do on humanoid rigs (they bind
    /// Animator.BindStreamTransform handles to the avatar's bones and read their world positions in
    /// ProcessAnimation). TransformStreamHandle.GetPosition is the world position; AnimationHumanStream's
    /// GetGoalPositionFromPose / GetGoalRotationFromPose are the goal's world place from the current pose, and
    /// SetGoalPosition / SetGoalRotation with their weights drive SolveIK (Unity scripting reference,
    /// AnimationHumanStream.SolveIK's example). The toe is read before the muscles change because whether the stream
    /// re-derives bone transforms after SetMuscle within the same job is not documented.
    /// </remarks>
    struct HumanFoot
    {
        public Vec3 Ankle;
        public Vec3 Toe;
        /// <summary>Toe minus foot goal, in the foot goal's frame.</summary>
        public Vec3 ToeInFoot;
        /// <summary>The toe's "down" height for this leg, world units.</summary>
        public double ToeDown;

        /// <summary>The neutral foot; <paramref name="legs"/> holds upper leg, lower leg, foot, toe per leg.</summary>
        public static HumanFoot Neutral(AnimationStream stream, AnimationHumanStream human, AvatarIKGoal goal, Unity.Collections.NativeArray<TransformStreamHandle> legs, int leg)
        {
            int at = leg * StyleJob.JointsPerLeg;
            Vec3 ankle = UnityConversions.ToCore(human.GetGoalPositionFromPose(goal));
            Quat rotation = UnityConversions.ToCore(human.GetGoalRotationFromPose(goal));
            Vec3 toe = UnityConversions.ToCore(legs[at + 3].GetPosition(stream));
            return new HumanFoot
            {
                Ankle = ankle,
                Toe = toe,
                ToeInFoot = rotation.Conjugate().Rotate(toe - ankle),
                ToeDown = ToeDownFor(UnityConversions.ToCore(legs[at].GetPosition(stream)), UnityConversions.ToCore(legs[at + 1].GetPosition(stream)),
                    UnityConversions.ToCore(legs[at + 2].GetPosition(stream))),
            };
        }

        /// <summary>The toe's "down" height in the rig's units: 1 per 90 of leg length, as on BVH (FootTrajectories).</summary>
        public static double ToeDownFor(Vec3 hip, Vec3 knee, Vec3 ankle) => (Vec3.Distance(hip, knee) + Vec3.Distance(knee, ankle)) / 90.0;

        /// <summary>A foot rotation turned by <paramref name="yaw"/> radians about the world vertical.</summary>
        public static Quat Turned(Quat foot, double yaw) => yaw != 0 ? Quat.FromAxisAngle(new Vec3(0, 1, 0), yaw) * foot : foot;
    }
}

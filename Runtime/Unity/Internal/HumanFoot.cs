using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Playback;
using UnityEngine;
using UnityEngine.Animations;

namespace MotionStyle.Internal
{
    /// <summary>
    /// Reads one humanoid foot in the neutral pose, before the style changes the stream, into Core's
    /// <see cref="HumanoidFoot"/> (which does the arithmetic): the foot goal, the toe bone through a
    /// <see cref="TransformStreamHandle"/> bound to the avatar's toe (Animator.GetBoneTransform), and the leg's bones.
    /// </summary>
    /// <remarks>
    /// A humanoid's bones can be read through stream handles in a job: Animation Rigging's constraints bind
    /// Animator.BindStreamTransform handles to the avatar's bones and read their world positions in ProcessAnimation,
    /// and Unity closed a report that writing a humanoid bone's position or scale through a TransformStreamHandle has no
    /// effect as by design ("using a transform stream handle on a humanoid character limits the transform to what a
    /// humanoid can do"; reading worked: github.com/zdirtywork/ByDesign_Unity-Bug-Report-Playable-IN-45608). So the toe
    /// is only read, and the foot is moved through the IK goal: GetGoalPositionFromPose / GetGoalRotationFromPose give
    /// the goal's world place in the current pose, SetGoalPosition / SetGoalRotation with their weights drive SolveIK
    /// (docs.unity3d.com/ScriptReference/Animations.AnimationHumanStream.SolveIK.html, whose example sets a foot goal's
    /// position and rotation). The humanoid foot goal has no toe of its own; the toe pivot is the goal's position and
    /// yaw. The toe is read before the muscles change because whether the stream re-derives bone transforms after
    /// SetMuscle within the same job is not documented.
    /// </remarks>
    static class HumanFoot
    {
        /// <summary>The neutral foot; <paramref name="legs"/> holds upper leg, lower leg, foot, toe per leg.</summary>
        public static HumanoidFoot Neutral(AnimationStream stream, AnimationHumanStream human, AvatarIKGoal goal, Unity.Collections.NativeArray<TransformStreamHandle> legs, int leg)
        {
            int at = leg * StyleJob.JointsPerLeg;
            return HumanoidFoot.Neutral(UnityConversions.ToCore(human.GetGoalPositionFromPose(goal)), UnityConversions.ToCore(human.GetGoalRotationFromPose(goal)),
                UnityConversions.ToCore(legs[at + 3].GetPosition(stream)), UnityConversions.ToCore(legs[at].GetPosition(stream)),
                UnityConversions.ToCore(legs[at + 1].GetPosition(stream)), UnityConversions.ToCore(legs[at + 2].GetPosition(stream)));
        }

        /// <summary>
        /// The neutral foot from its IK goal alone (a humanoid without bone Transforms, Core's <c>LegSource.HumanGoals</c>):
        /// the toe is taken at the ankle (no toe pivot) and the leg as long as the human scale gives.
        /// </summary>
        public static HumanoidFoot FromGoal(AnimationHumanStream human, AvatarIKGoal goal) =>
            HumanoidFoot.FromGoal(UnityConversions.ToCore(human.GetGoalPositionFromPose(goal)), FootPlantRig.GoalsLegLength(human.humanScale));

        /// <summary>The leg's length in the rig's units, from its joints' positions.</summary>
        public static double LengthOf(Vec3 hip, Vec3 knee, Vec3 ankle) => Vec3.Distance(hip, knee) + Vec3.Distance(knee, ankle);

        /// <summary>A foot rotation turned by <paramref name="yaw"/> radians about the world vertical.</summary>
        public static Quat Turned(Quat foot, double yaw) => yaw != 0 ? Quat.TurnedAboutVertical(yaw, foot) : foot;
    }
}

using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Playback;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using UnityEngine;
using UnityEngine.Animations;

namespace MotionStyle.Internal
{
    /// <summary>
    /// The style job: adds the blend of the tabulated SF sets to the neutral pose streaming through it (humanoid
    /// muscles, or generic bones' local rotations), then plants the feet. Holds only native arrays, handles and
    /// scalars; all math is Core's. The main thread writes the weights and the scalars each frame
    /// (<see cref="StylePlayer"/>); the job never allocates.
    /// </summary>
    struct StyleJob : IAnimationJob
    {
        // Style tables (see StyleBlend).
        public NativeArray<StyleSlot> Slots;
        public NativeArray<float> Tables;
        public NativeArray<float> Weights;     // per table slot: the sets' full tables, then their posture-only ones
        public NativeArray<float> SetWeights;  // per set (the main thread's timing; the job does not read it)
        public NativeArray<float> Offsets;
        // Written by the job: the root velocity of the evaluated frame, which the main thread follows the direction of travel by.
        public NativeArray<Vector3> TravelVelocity;
        public int Channels;
        // Movement residuals (one slot per set, default when none), read at the output's own time.
        public NativeArray<ResidualSlot> ResidualSlots;
        public NativeArray<float> ResidualValues;
        public NativeArray<int> ResidualChannels;

        // Humanoid: one muscle per channel.
        public bool Humanoid;
        public NativeArray<MuscleHandle> Muscles;

        // Generic: bones and, per bone, the channels of its rotation vector's x, y, z (-1 when a set has none).
        public NativeArray<TransformStreamHandle> Bones;
        public int BoneCount;
        public NativeArray<int> BoneChannels;
        public NativeArray<Quaternion> BoneReferences;

        // Feet: contact table, lock state per foot, and (generic) hip, knee, ankle, toe per leg.
        public bool FootIk;
        public StyleSlot ContactSlot;
        public NativeArray<float> Contacts;
        public NativeArray<FootLockState> Feet;
        public NativeArray<RootSkateState> RootSkate; // the root's skate correction: measured here, taken by StylePlayer.OnAnimatorMove
        public NativeArray<TransformStreamHandle> Legs;
        public FootPlantSettings PlantSettings;

        // Root height: the channel (-1 none); generic rigs move this bone's local height, humanoids the body's.
        public int HeightChannel;
        public TransformStreamHandle HeightBone;

        // Written by the main thread every frame.
        public float RootMotionScale;
        public bool ScaleStreamVelocity; // write the scaled velocity to the stream (Root Motion: Stream Velocity)
        public double Phase;
        public double ClipTime;     // what timeline tables are read at: the clip's normalised time, or the style's timeline progress (timeline path)
        public double ContactTime;  // the clip's normalised time the pose shows (what the neutral's contacts are read at)
        public double Seconds;
        public float Intensity;
        public float FootIkWeight;
        public double DeltaSeconds;  // since the frame before: the foot plant's releases decay over time

        public bool HumanLegsFromGoals; // a humanoid without bone Transforms: plant from the IK goals alone (Core's FootPlantRig)

        public const int JointsPerLeg = 4;

        public void ProcessRootMotion(AnimationStream stream)
        {
            // The clip plays at the style's cadence (its speed is 1 / cycle ratio), so the root motion it streams covers
            // ground at the cadence's rate; the style's speed needs the stride ratio on top (speed ratio x cycle ratio:
            // elderly 0.66 x 0.95, shorter steps). AnimationStream.velocity is the avatar velocity of the evaluated frame,
            // settable (https://docs.unity3d.com/ScriptReference/Animations.AnimationStream-velocity.html); the feet stay
            // planted because the IK pins them to the neutral's contacts.
            // On humanoids Unity ignores this write (IN-41394, Won't Fix), so by default the player scales Animator.deltaPosition
            // in OnAnimatorMove instead (documented) and this write is the fallback, one switch away (Root Motion: Stream Velocity).
            Vector3 velocity = stream.velocity;
            if (RootMotionScale != 1f && RootMotionScale > 0f)
            {
                velocity *= RootMotionScale;
                if (ScaleStreamVelocity) stream.velocity = velocity;
            }
            // The scaled velocity is the direction the body travels (DirectionFollower, stepped by the player next frame).
            // The reference does not name its space; it is read as the avatar's own frame (+Z its facing, +X its right),
            // the frame a clip's root motion is authored in, and a PlayMode test (StylePlayerDirectionTests) turns the
            // character to check it.
            if (TravelVelocity.IsCreated) TravelVelocity[0] = velocity;
        }

        public void ProcessAnimation(AnimationStream stream)
        {
            if (Channels > 0) MixOffsets();
            if (Humanoid) ProcessHuman(stream);
            else ProcessGeneric(stream);
            if (RootSkate.IsCreated && Feet.IsCreated)
            {
                // The locked feet's skate on this pose, for the root motion to take (Core's RootSkateCorrection).
                RootSkateState root = RootSkate[0];
                RootSkateCorrection.Measure(ref root, FootState(LegRig.LeftIndex), FootState(LegRig.RightIndex), FootIk ? FootIkWeight : 0);
                RootSkate[0] = root;
            }
        }

        // This frame's blended offsets into Offsets (Core's StyleBlend, the float arrays read by address: NativeFloats).
        public void MixOffsets() =>
            StyleBlend.Mix(new NativeBuffer<StyleSlot>(Slots), NativeFloats.ForReading(Tables), NativeFloats.ForReading(Weights), Channels,
                Phase, ClipTime, Intensity, NativeFloats.ForWriting(Offsets),
                new NativeBuffer<ResidualSlot>(ResidualSlots), NativeFloats.ForReading(ResidualValues), new NativeBuffer<int>(ResidualChannels), Seconds);

        void ProcessHuman(AnimationStream stream)
        {
            AnimationHumanStream human = stream.AsHuman();
            bool ik = FootIk && FootIkWeight > 0;
            HumanoidFoot left = default, right = default;
            if (ik)
            {
                left = HumanLegsFromGoals ? HumanFoot.FromGoal(human, AvatarIKGoal.LeftFoot) : HumanFoot.Neutral(stream, human, AvatarIKGoal.LeftFoot, Legs, LegRig.LeftIndex);
                right = HumanLegsFromGoals ? HumanFoot.FromGoal(human, AvatarIKGoal.RightFoot) : HumanFoot.Neutral(stream, human, AvatarIKGoal.RightFoot, Legs, LegRig.RightIndex);
            }
            for (int c = 0; c < Channels; c++)
            {
                float offset = Offsets[c];
                if (offset == 0f || c == HeightChannel) continue;
                MuscleHandle muscle = Muscles[c];
                human.SetMuscle(muscle, human.GetMuscle(muscle) + offset);
            }
            if (HeightChannel >= 0 && Offsets[HeightChannel] != 0f)
            {
                // RootT.y is the body centre of mass height; the stream's body position relative to the root is the same
                // quantity (https://docs.unity3d.com/ScriptReference/Animations.AnimationHumanStream-bodyLocalPosition.html).
                Vector3 body = human.bodyLocalPosition;
                body.y += Offsets[HeightChannel];
                human.bodyLocalPosition = body;
            }
            if (!ik) return;
            PlantHumanFoot(human, AvatarIKGoal.LeftFoot, LegRig.LeftIndex, left);
            PlantHumanFoot(human, AvatarIKGoal.RightFoot, LegRig.RightIndex, right);
            human.SolveIK();
        }

        // Goal and stream positions are world space (AnimationHumanStream.GetGoalPositionFromPose,
        // TransformStreamHandle.GetPosition: "in world space", Unity scripting reference), so FootLock's world-space hold
        // pins a stance foot while scaled root motion moves the character. The styled toe is the neutral's, carried
        // rigidly with the foot goal (the foot is one bone), so the toe is read only from the unmodified stream.
        void PlantHumanFoot(AnimationHumanStream human, AvatarIKGoal goal, int foot, in HumanoidFoot neutral)
        {
            FootPlantGoal plant = HumanoidFoot.Plant(ref FootState(foot), FootState(1 - foot), ContactWeight(foot), neutral,
                UnityConversions.ToCore(human.GetGoalPositionFromPose(goal)), UnityConversions.ToCore(human.GetGoalRotationFromPose(goal)),
                DeltaSeconds, FootIkWeight, out Quat goalRotation);
            float w = (float)plant.ContactWeight;
            human.SetGoalPosition(goal, UnityConversions.ToUnity(plant.AnkleTarget));
            human.SetGoalWeightPosition(goal, w);
            // The styled foot's orientation turned by the plant's yaw (heel held while the toe carries): the solver
            // would otherwise turn it toward the clip's goal.
            human.SetGoalRotation(goal, UnityConversions.ToUnity(goalRotation));
            human.SetGoalWeightRotation(goal, w);
        }

        void ProcessGeneric(AnimationStream stream)
        {
            bool ik = FootIk && FootIkWeight > 0;
            Vector3 neutralLeft = default, neutralRight = default, neutralLeftToe = default, neutralRightToe = default;
            if (ik)
            {
                neutralLeft = Legs[LegRig.LeftIndex * JointsPerLeg + 2].GetPosition(stream);
                neutralRight = Legs[LegRig.RightIndex * JointsPerLeg + 2].GetPosition(stream);
                neutralLeftToe = Legs[LegRig.LeftIndex * JointsPerLeg + 3].GetPosition(stream);
                neutralRightToe = Legs[LegRig.RightIndex * JointsPerLeg + 3].GetPosition(stream);
            }
            for (int b = 0; b < BoneCount; b++)
            {
                double x = Component(b, 0), y = Component(b, 1), z = Component(b, 2);
                if (x == 0 && y == 0 && z == 0) continue;
                TransformStreamHandle bone = Bones[b];
                Quat local = UnityConversions.ToCore(bone.GetLocalRotation(stream));
                Quat styled = RotationOffset.Apply(UnityConversions.ToCore(BoneReferences[b]), local, new Vec3(x, y, z));
                bone.SetLocalRotation(stream, UnityConversions.ToUnity(styled));
            }
            if (HeightChannel >= 0 && Offsets[HeightChannel] != 0f)
            {
                Vector3 local = HeightBone.GetLocalPosition(stream);
                local.y += Offsets[HeightChannel];
                HeightBone.SetLocalPosition(stream, local);
            }
            if (!ik) return;
            PlantGenericLeg(stream, LegRig.LeftIndex, neutralLeft, neutralLeftToe);
            PlantGenericLeg(stream, LegRig.RightIndex, neutralRight, neutralRightToe);
        }

        double Component(int bone, int axis)
        {
            int c = BoneChannels[bone * 3 + axis];
            return c >= 0 ? Offsets[c] : 0.0;
        }

        void PlantGenericLeg(AnimationStream stream, int leg, Vector3 neutralAnkle, Vector3 neutralToe)
        {
            int at = leg * JointsPerLeg;
            TransformStreamHandle hip = Legs[at], knee = Legs[at + 1], ankle = Legs[at + 2], toe = Legs[at + 3];
            hip.GetGlobalTR(stream, out Vector3 hipPosition, out Quaternion hipRotation);
            knee.GetGlobalTR(stream, out Vector3 kneePosition, out Quaternion kneeRotation);
            ankle.GetGlobalTR(stream, out Vector3 anklePosition, out Quaternion ankleRotation);
            Vector3 toePosition = toe.GetPosition(stream);
            var pose = new LegPose
            {
                HipPosition = UnityConversions.ToCore(hipPosition),
                KneePosition = UnityConversions.ToCore(kneePosition),
                AnklePosition = UnityConversions.ToCore(anklePosition),
                ToePosition = UnityConversions.ToCore(toePosition),
                HipRotation = UnityConversions.ToCore(hipRotation),
                KneeRotation = UnityConversions.ToCore(kneeRotation),
                AnkleRotation = UnityConversions.ToCore(ankleRotation),
            };
            double legLength = HumanFoot.LengthOf(pose.HipPosition, pose.KneePosition, pose.AnklePosition, out double upper, out double lower);
            FootPlantGoal goal = FootLock.Step(ref FootState(leg), FootState(1 - leg), ContactWeight(leg), UnityConversions.ToCore(neutralAnkle), UnityConversions.ToCore(neutralToe),
                pose.AnklePosition, pose.ToePosition, legLength, DeltaSeconds, FootIkWeight, out double yaw);
            if (!(goal.ContactWeight > 0)) return;
            pose.AnkleRotation = HumanFoot.Turned(pose.AnkleRotation, yaw);
            FootPlantSolver.Solve(pose, goal, PlantSettings, upper, lower, out LegCorrection corrected);
            hip.SetRotation(stream, UnityConversions.ToUnity(corrected.HipRotation));
            knee.SetRotation(stream, UnityConversions.ToUnity(corrected.KneeRotation));
            // Hip and knee moved the ankle's parent: restore the foot's animated world orientation (turned by the plant's yaw).
            ankle.SetRotation(stream, UnityConversions.ToUnity(pose.AnkleRotation));
        }

        // A foot's lock state where it lives: FootLockState is a few hundred bytes, and the NativeArray indexer copies it
        // out and back (the other foot's too) per foot per frame, each copy a memcpy on Mono and, in the Editor, a safety
        // check. UnsafeUtility.ArrayElementAsRef is Unity's documented reference to an element of a native buffer.
        unsafe ref FootLockState FootState(int foot)
        {
            if ((uint)foot >= (uint)Feet.Length) throw new System.IndexOutOfRangeException();
            return ref UnsafeUtility.ArrayElementAsRef<FootLockState>(Feet.GetUnsafePtr(), foot);
        }

        double ContactWeight(int foot)
        {
            double coordinate = ContactSlot.Coordinate == TableCoordinate.GaitPhase ? Phase : ContactTime;
            return TableSampling.Sample(ContactSlot, new NativeBuffer<float>(Contacts), ContactTable.Channels, foot, coordinate);
        }
    }
}

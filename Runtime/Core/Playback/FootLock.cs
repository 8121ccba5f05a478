using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>One foot's plant between frames. Plain, blittable fields, so a Unity job can keep it in a native array.</summary>
    public struct FootLockState
    {
        /// <summary>Planted minus animated ankle, world units, held while a released foot's weight fades out.</summary>
        public Vec3 Anchor;
        /// <summary>1 while the foot is locked (from full contact until its weight has faded to 0), else 0.</summary>
        public int Locked;
        // The stance in progress (the rule the offline schedule steps too), the animated points of the frame before,
        // and the foot's turn when the stance ended.
        internal StanceState Stance;
        internal Vec3 PreviousAnkle, PreviousToe;
        internal int HasPrevious, InStance;
        internal double HeldYaw;
        // Floor levels of the ankle and toe joints, learned from the neutral (HasFloor 1 once they hold one).
        internal double AnkleFloor, ToeFloor;
        internal int HasFloor;
    }

    /// <summary>
    /// Where a styled foot is planted, frame by frame, by the offline plant's rules stepped causally: while the
    /// neutral's contact weight is full, the point in contact (heel, then the toe once it carries the foot) is held
    /// where it was in world space, the foot turned about the pinned toe so a lowered heel keeps its place
    /// (<see cref="StanceStep"/>, the same code as the offline <c>PlantSchedule</c>); after the stance the last offset is
    /// held while the weight eases out; before it only the weight eases in; and a foot below its floor (learned from the
    /// neutral's stance) is lifted onto it at full weight. Held in world space rather than following the neutral's foot because the style changes the
    /// stride (elderly: 0.63 of the neutral's). The contact weights are the neutral's, known ahead for the whole clip
    /// (<see cref="ContactTable"/>), so the fades are scheduled as offline. What differs from offline is only what needs
    /// look-ahead: a fade-in that overlaps an earlier stance's fade-out keeps the held offset instead of blending toward
    /// zero, and there is no root skate removal. Feed the goal to <see cref="FootPlantSolver"/> (turning the foot by
    /// <c>footYaw</c> about the vertical first) or to a humanoid IK goal. Allocation-free.
    /// </summary>
    public static class FootLock
    {
        /// <summary>Contact weight at or above which a foot counts as fully planted and locks.</summary>
        public const double LockWeight = 0.999;

        /// <summary>Advances one foot by one frame and returns its plant goal.</summary>
        /// <param name="state">The foot's plant, updated.</param>
        /// <param name="contactWeight">The neutral's contact weight now, 0..1 (<see cref="ContactTable"/>).</param>
        /// <param name="neutralAnkle">The ankle's world position in the neutral pose now.</param>
        /// <param name="neutralToe">The toe's world position in the neutral pose now (the ankle's when the rig has no toe).</param>
        /// <param name="ankle">The ankle's world position in the styled pose now.</param>
        /// <param name="toe">The toe's world position in the styled pose now.</param>
        /// <param name="toeDown">Toe height above its floor below which the toe carries the foot, world units: 1/90 of the leg's length.</param>
        /// <param name="ikWeight">Overall weight of the correction, 0..1.</param>
        /// <param name="footYaw">Turn of the foot about the world vertical, radians, already scaled by the returned weight.</param>
        public static FootPlantGoal Step(ref FootLockState state, double contactWeight, Vec3 neutralAnkle, Vec3 neutralToe, Vec3 ankle, Vec3 toe,
            double toeDown, double ikWeight, out double footYaw)
        {
            double w = contactWeight > 0 ? (contactWeight < 1 ? contactWeight : 1) : 0;
            bool hasPrevious = state.HasPrevious != 0;
            Vec3 offset = Vec3.Zero;
            double yaw = 0;
            if (w >= LockWeight) LearnFloor(ref state, neutralAnkle, neutralToe);
            double lift = state.HasFloor != 0 ? StanceStep.Penetration(ankle, toe, state.AnkleFloor, state.ToeFloor) : 0;
            if (w >= LockWeight)
            {
                if (state.InStance == 0) state.Stance = new StanceState();
                StanceStep.Step(ref state.Stance, ankle, toe, state.PreviousAnkle, state.PreviousToe, hasPrevious,
                    state.AnkleFloor, state.ToeFloor, toeDown, lift, out offset, out yaw);
                state.Anchor = offset;
                state.HeldYaw = yaw;
                state.Locked = 1;
                state.InStance = 1;
                w = 1;
            }
            else
            {
                state.InStance = 0;
                if (w <= 0) state.Locked = 0;
                if (state.Locked != 0) { offset = state.Anchor; yaw = state.HeldYaw; }
                // A fading or free foot in the floor: solved at full weight toward where its fade was heading plus the
                // lift (PlantSchedule.LiftFreeFrames says why: the IK blends rotations, so a lift divided by a low weight
                // leaves the foot in the floor).
                Vec3 fading = offset * w;
                if (lift > 0 && fading.Y < lift) { offset = new Vec3(fading.X, lift, fading.Z); w = 1; }
            }
            state.PreviousAnkle = ankle;
            state.PreviousToe = toe;
            state.HasPrevious = 1;
            double k = ikWeight > 0 ? (ikWeight < 1 ? ikWeight : 1) : 0;
            footYaw = yaw * w * k;
            return new FootPlantGoal { AnkleTarget = ankle + offset, ContactWeight = w * k };
        }

        // Each point's floor is the lowest the neutral's point has stood while its contact was full: the job's world
        // heights carry the character's placement and the rig's units, so the floors the binding baked (cm, in the
        // neutral clip's own space) are not comparable; the neutral's own stance is, in any units.
        static void LearnFloor(ref FootLockState state, Vec3 neutralAnkle, Vec3 neutralToe)
        {
            if (state.HasFloor == 0 || neutralAnkle.Y < state.AnkleFloor) state.AnkleFloor = neutralAnkle.Y;
            if (state.HasFloor == 0 || neutralToe.Y < state.ToeFloor) state.ToeFloor = neutralToe.Y;
            state.HasFloor = 1;
        }
    }
}

using System.Runtime.CompilerServices;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>One foot's plant between frames. Plain, blittable fields, so a Unity job can keep it in a native array.</summary>
    /// <remarks>The horizontal offsets (their Y is zero) as X and Z scalars: Mono's JIT (Unity's) builds, zeroes and copies
    /// a Vec3 temporary for each whole-vector assignment.</remarks>
    public struct FootLockState
    {
        /// <summary>Planted minus animated ankle applied this frame, world units.</summary>
        public Vec3 Anchor;
        /// <summary>1 while the foot is locked (the neutral's contact full and the lock within its unlock radius), else 0.</summary>
        public int Locked;
        // The stance in progress (the rule the offline plant steps too), the animated points of the frame before, whether
        // this contact was let go by the unlock radius, and where the lock began (the foot's place then, less its animation).
        internal StanceState Stance;
        internal Vec3 PreviousAnkle, PreviousToe;
        internal int HasPrevious, Unlocked;
        internal double BaseX, BaseZ, BaseYaw;
        // The offset and turn left over from the last release, decaying (Inertialization), with their velocities; the
        // applied offset and turn of the frame before, and their change over that frame and its seconds (0 s, no change, on
        // a first frame): the velocities a release starts from, divided out only when one does.
        internal double ResidualX, ResidualZ, ResidualVelocityX, ResidualVelocityZ, ResidualYaw, ResidualYawVelocity;
        internal double PreviousOffsetX, PreviousOffsetZ, PreviousYaw;
        internal double LastChangeX, LastChangeZ, LastChangeYaw, LastChangeSeconds;
        // Floor levels of the ankle and toe: the neutral's lowest in its last full contact, and in the one under way.
        internal double LastAnkleFloor, LastToeFloor, StanceAnkleFloor, StanceToeFloor;
        internal int HasLastFloor, InFloorStance;
        // This frame's horizontal step of the locked point in contact (none on a lock's first frame: that step is the
        // landing): the skate the root correction (RootSkateCorrection.Measure) takes out of the root.
        internal double ContactStepX, ContactStepZ;
        internal int HasContactStep;
        // The contact weight of the frame before: where between the frames the weight reached LockWeight.
        internal double PreviousWeight;
    }

    /// <summary>
    /// Where a styled foot is planted, frame by frame and causally: the one plant of the runtime's job and of the offline
    /// <c>apply</c> (<c>FootPlantCorrection</c> steps it over a clip). The approach is the contact lock of Holden's
    /// Motion-Matching demo (orangeduck, <c>controller.cpp</c> <c>contact_update</c>): a lock that lets go beyond an unlock
    /// radius, and the foot's offset inertialised when it does; here on the neutral's contact weights.
    /// <list type="bullet">
    /// <item>Lock: while the neutral's contact weight is full, the point in contact (heel, then the toe once it carries
    /// the foot) is held where the foot was when the lock began, the foot turned about the pinned toe so a lowered heel
    /// keeps its place (<see cref="StanceStep"/>). A lock begins where the foot was when the weight reached the lock's
    /// level between the frames, what is left of the last release included, and stops it there.</item>
    /// <item>Release: at the contact's end, or when the animation has moved beyond the unlock radius, the lock's offset is
    /// inertialised: it keeps its position and its velocity (the foot leaves from the lock's rest) and decays by a
    /// critically damped spring (<see cref="Inertialization"/>), the same curve in time at any frame rate.</item>
    /// <item>Floors: each point's floor is the neutral's own lowest in its last stance (so it follows the ground up and
    /// down), one ground for both feet where they stood within a hundredth of the leg; a foot below it is lifted onto it.</item>
    /// <item>Weight: 1 while locked or lifting; while a residual decays, the IK's weight shrinks with it below the toe's
    /// down height (the IK blends rotations, so the target stays within that height), and the correction fades out.</item>
    /// </list>
    /// Feed the goal to <see cref="FootPlantSolver"/> (turning the foot by <c>footYaw</c> about the vertical first) or to
    /// a humanoid IK goal. Allocation-free.
    /// </summary>
    public static class FootLock
    {
        /// <summary>
        /// Contact weight at or above which a foot counts as planted and locks: the neutral's contact weights are sampled
        /// between frames, and the first eased sample beside a stance (0.1 s at 30 fps) is 0.84, so a pose shown within about
        /// half a frame of the stance counts as in it (the nearest-frame rule the offline contacts map by). At 0.999 a run's
        /// short stances, sampled between frames, were hardly locked (skate after 2.7 cm/frame instead of 0.0).
        /// </summary>
        public const double LockWeight = 0.9;
        /// <summary>Half-life of a released offset, seconds: a tenth of a second, of the order of the demo's IK blending.</summary>
        internal const double ReleaseHalflifeSeconds = 0.1;
        /// <summary>Distance from the lock at which the animation pulls the foot free, as a fraction of the leg's length.</summary>
        internal const double UnlockRadiusFraction = 0.25;
        /// <summary>Floors of the two feet closer than this fraction of the leg's length are one ground (the higher holds).</summary>
        internal const double SameGroundFraction = 0.01;
        static readonly double ReleaseRate = Inertialization.Rate(ReleaseHalflifeSeconds);
        // A residual below this fraction of the leg (0.05 cm for a 90 cm leg, a twentieth of the toe's down height, where the
        // IK's weight has shrunk to 0.05) counts as decayed: the solve stops there instead of following the exponential's tail.
        const double SettledFraction = 1.0 / 1800;

        /// <summary>Forgets the foot's plant (a rebind to another clip): the next frame starts free, with no floor yet.</summary>
        internal static void Reset(ref FootLockState state) => state = default;

        /// <summary>Advances one foot by one frame and returns its plant goal.</summary>
        /// <param name="state">The foot's plant, updated.</param>
        /// <param name="otherFoot">The other foot's plant (read only: the two feet share a floor where they stood at one level).</param>
        /// <param name="contactWeight">The neutral's contact weight now, 0..1 (<see cref="ContactTable"/>).</param>
        /// <param name="neutralAnkle">The ankle's world position in the neutral pose now.</param>
        /// <param name="neutralToe">The toe's world position in the neutral pose now (the ankle's when the rig has no toe).</param>
        /// <param name="ankle">The ankle's world position in the styled pose now.</param>
        /// <param name="toe">The toe's world position in the styled pose now.</param>
        /// <param name="legLength">Hip to knee to ankle, world units: the plant's distances are fractions of it.</param>
        /// <param name="dt">Seconds since the frame before (0 on the first).</param>
        /// <param name="ikWeight">Overall weight of the correction, 0..1.</param>
        /// <param name="footYaw">Turn of the foot about the world vertical, radians, scaled by <paramref name="ikWeight"/>.</param>
        public static FootPlantGoal Step(ref FootLockState state, in FootLockState otherFoot, double contactWeight, in Vec3 neutralAnkle, in Vec3 neutralToe,
            in Vec3 ankle, in Vec3 toe, double legLength, double dt, double ikWeight, out double footYaw)
        {
            // In scalars, the points passed by reference: Mono's JIT (Unity's editor and Mono players) copies every Vec3
            // argument and temporary through memory and zeroes each temporary on entry; Math.Max is a call there.
            // The clamps as statements: a conditional expression costs Mono one more store and load of its result.
            double w = contactWeight, step = dt;
            if (!(w > 0)) w = 0;
            else if (w > 1) w = 1;
            if (!(step > 0)) step = 0;
            bool full = w >= LockWeight;
            if (!(w > 0)) state.Unlocked = 0;
            bool hasFloor = Floors(ref state, full, neutralAnkle.Y, neutralToe.Y, out double ankleFloor, out double toeFloor);
            if (hasFloor && otherFoot.HasLastFloor != 0)
            {
                // One ground for both feet where they stood within a hundredth of the leg of each other (a rig's feet differ
                // by a millimetre or two: the contact detector's floor is one level over both feet); further apart they
                // stand at two levels (a stair) and each keeps its own.
                double sameGround = SameGroundFraction * legLength;
                if (System.Math.Abs(otherFoot.LastAnkleFloor - ankleFloor) < sameGround && otherFoot.LastAnkleFloor > ankleFloor) ankleFloor = otherFoot.LastAnkleFloor;
                if (System.Math.Abs(otherFoot.LastToeFloor - toeFloor) < sameGround && otherFoot.LastToeFloor > toeFloor) toeFloor = otherFoot.LastToeFloor;
            }
            double lift = hasFloor ? StanceStep.Penetration(ankle, toe, ankleFloor, toeFloor) : 0;
            double toeDown = FootTrajectories.ToeDownForLegLength(legLength);
            bool lockNow = full && state.Unlocked == 0;
            if (state.Locked != 0 && !lockNow) ReleaseAsLastFrame(ref state);
            if (state.Locked == 0 && Moving(state, 0))
            {
                Inertialization.Decay(ref state.ResidualX, ref state.ResidualZ, ref state.ResidualVelocityX, ref state.ResidualVelocityZ,
                    ref state.ResidualYaw, ref state.ResidualYawVelocity, ReleaseRate, step);
            }
            // The applied offset's Y is the lift on every path (a lock's base and a residual are horizontal).
            double offsetX, offsetZ, yaw;
            if (lockNow)
            {
                if (state.Locked == 0) BeginLock(ref state, w, ankle, toe, ankleFloor, toeFloor);
                double slidX = state.Stance.Slid.X, slidZ = state.Stance.Slid.Z;
                state.HasContactStep = state.Stance.Started != 0 && state.HasPrevious != 0 ? 1 : 0;
                StanceStep.Step(ref state.Stance, ankle, toe, state.PreviousAnkle, state.PreviousToe, state.HasPrevious != 0,
                    ankleFloor, toeFloor, toeDown, out double stanceX, out double stanceZ, out double stanceYaw);
                state.ContactStepX = state.Stance.Slid.X - slidX;
                state.ContactStepZ = state.Stance.Slid.Z - slidZ;
                offsetX = stanceX + state.BaseX;
                offsetZ = stanceZ + state.BaseZ;
                yaw = stanceYaw + state.BaseYaw;
                double radius = UnlockRadiusFraction * legLength;
                if (offsetX * offsetX + offsetZ * offsetZ > radius * radius) LetGo(ref state, offsetX, offsetZ, yaw, step);
            }
            else
            {
                state.HasContactStep = 0;
                offsetX = state.ResidualX;
                offsetZ = state.ResidualZ;
                yaw = state.ResidualYaw;
            }
            if (state.Locked == 0 && !Moving(state, SettledFraction * legLength))
            {
                // Decayed below SettledFraction of the leg: done (an exponential never reaches zero by itself).
                Settle(ref state);
                offsetX = 0;
                offsetZ = 0;
                yaw = 0;
            }
            double targetX = offsetX, targetZ = offsetZ;
            double weight = 1;
            if (state.Locked == 0 && !(lift > 0))
            {
                // A decaying residual: the IK blends rotations, so a small offset is reached by a weight that shrinks with
                // it toward a target at most the toe's down height away (where that blend is nearly linear), and the
                // correction fades out with the residual instead of switching off. The lift is 0 here, and so the target's Y.
                // weight = Math.Max(w, Math.Min(reach, 1)) in statements (both are calls on Mono); w is not NaN.
                weight = System.Math.Sqrt(offsetX * offsetX + offsetZ * offsetZ) / toeDown;
                if (!(weight < 1)) weight = 1;
                if (w > weight) weight = w;
                if (weight > 0)
                {
                    double scale = 1 / weight;
                    targetX = offsetX * scale;
                    targetZ = offsetZ * scale;
                }
                else targetX = targetZ = 0;
            }
            Change(state, offsetX, offsetZ, yaw, step, out state.LastChangeX, out state.LastChangeZ, out state.LastChangeYaw, out state.LastChangeSeconds);
            state.PreviousAnkle = ankle;
            state.PreviousToe = toe;
            state.HasPrevious = 1;
            state.PreviousOffsetX = offsetX;
            state.PreviousOffsetZ = offsetZ;
            state.PreviousYaw = yaw;
            state.PreviousWeight = w;
            state.Anchor = new Vec3(offsetX, lift, offsetZ);
            double k = ikWeight > 0 ? (ikWeight < 1 ? ikWeight : 1) : 0;
            footYaw = yaw * k;
            return new FootPlantGoal { AnkleTarget = new Vec3(ankle.X + targetX, ankle.Y + lift, ankle.Z + targetZ), ContactWeight = weight * k };
        }

        // The applied offset's horizontal change and the turn's since the frame before, over seconds (none, 0 s, on the
        // first frame); Rate divides them into the velocities, only when a lock lets go (three divisions per foot per frame
        // otherwise, on Mono each on the frame's dependency chain).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Change(in FootLockState state, double offsetX, double offsetZ, double yaw, double step,
            out double dx, out double dz, out double dyaw, out double seconds)
        {
            if (state.HasPrevious == 0 || !(step > 0)) { dx = 0; dz = 0; dyaw = 0; seconds = 0; return; }
            dx = offsetX - state.PreviousOffsetX;
            dz = offsetZ - state.PreviousOffsetZ;
            dyaw = yaw - state.PreviousYaw;
            seconds = step;
        }

        static double Rate(double change, double seconds) => seconds > 0 ? change / seconds : 0;

        // The rare steps, out of line (Mono zeroes a method's locals on every call).

        // A new lock holds the foot where it was when the weight reached LockWeight, between the frame before and this one
        // (linearly), what is left of the last release included: the foot stops where it touches down (no velocity is
        // carried into a lock), and where does not depend on where the frames fall. Held where it is now, a styled foot
        // still sliding when the neutral's contact began stepped 1-2 cm into the lock's first frame (the largest planted
        // steps left, 1.3-2.2 cm/frame at 30 fps on held-out walks).
        static void BeginLock(ref FootLockState state, double w, in Vec3 ankle, in Vec3 toe, double ankleFloor, double toeFloor)
        {
            state.Stance = default;
            LockStepBack(state, w, ankle, toe, ankleFloor, toeFloor, out double backX, out double backZ);
            state.BaseX = state.ResidualX - backX;
            state.BaseZ = state.ResidualZ - backZ;
            state.BaseYaw = state.ResidualYaw;
            Settle(ref state);
            state.Locked = 1;
        }

        // The animation has left the lock behind: let go here, from the lock's motion, as at a contact's end; a step that
        // breaks a lock (a jump of the character, not a slide) is not skate for the root to follow.
        static void LetGo(ref FootLockState state, double offsetX, double offsetZ, double yaw, double step)
        {
            state.Unlocked = 1;
            state.HasContactStep = 0;
            Change(state, offsetX, offsetZ, yaw, step, out double dx, out double dz, out double dyaw, out double seconds);
            Release(ref state, offsetX, offsetZ, yaw, Rate(dx, seconds), Rate(dz, seconds), Rate(dyaw, seconds));
        }

        // The contact has ended: let go from the lock as the frame before applied it.
        static void ReleaseAsLastFrame(ref FootLockState state)
        {
            double seconds = state.LastChangeSeconds;
            Release(ref state, state.PreviousOffsetX, state.PreviousOffsetZ, state.PreviousYaw,
                Rate(state.LastChangeX, seconds), Rate(state.LastChangeZ, seconds), Rate(state.LastChangeYaw, seconds));
        }

        // The lock's offset and turn become the residual, with the lock's own velocities: the foot leaves from where, and
        // as fast as (at rest, bar the roll), the lock held it, and the residual's decay carries it onto its animation.
        static void Release(ref FootLockState state, double offsetX, double offsetZ, double yaw, double vx, double vz, double yawRate)
        {
            state.ResidualX = offsetX;
            state.ResidualZ = offsetZ;
            state.ResidualVelocityX = vx;
            state.ResidualVelocityZ = vz;
            state.ResidualYaw = yaw;
            state.ResidualYawVelocity = yawRate;
            state.Locked = 0;
        }

        // No residual left (a new lock takes it into its base; a decayed one is done).
        static void Settle(ref FootLockState state)
        {
            state.ResidualX = 0;
            state.ResidualZ = 0;
            state.ResidualVelocityX = 0;
            state.ResidualVelocityZ = 0;
            state.ResidualYaw = 0;
            state.ResidualYawVelocity = 0;
        }

        // The part of the lower point's horizontal step since the frame before that came after the weight reached LockWeight
        // (none on the first frame, or when the weight was already there: a lock let go by its radius does not relock).
        static void LockStepBack(in FootLockState state, double w, in Vec3 ankle, in Vec3 toe, double ankleFloor, double toeFloor, out double backX, out double backZ)
        {
            double before = state.PreviousWeight;
            if (state.HasPrevious == 0 || !(before < LockWeight && w > before)) { backX = 0; backZ = 0; return; }
            double after = 1 - (LockWeight - before) / (w - before);
            bool toeLower = toe.Y - toeFloor < ankle.Y - ankleFloor;
            double dx = toeLower ? toe.X - state.PreviousToe.X : ankle.X - state.PreviousAnkle.X;
            double dz = toeLower ? toe.Z - state.PreviousToe.Z : ankle.Z - state.PreviousAnkle.Z;
            backX = dx * after;
            backZ = dz * after;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static bool Moving(in FootLockState state, double settled) =>
            state.ResidualX * state.ResidualX + state.ResidualZ * state.ResidualZ > settled * settled
            || System.Math.Abs(state.ResidualYaw) > (settled > 0 ? 1e-4 : 0);

        // Each point's floor is the neutral point's lowest while its contact was full, in its last full contact, so it
        // follows the ground up as well as down; during a contact, the lower of that and this contact's lowest so far.
        // The job's world heights carry the character's placement and the rig's units; the neutral's own stance is
        // comparable in any units, so no threshold is needed here.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static bool Floors(ref FootLockState state, bool full, double neutralAnkleY, double neutralToeY, out double ankleFloor, out double toeFloor)
        {
            if (full)
            {
                if (state.InFloorStance == 0)
                {
                    state.StanceAnkleFloor = neutralAnkleY;
                    state.StanceToeFloor = neutralToeY;
                    state.InFloorStance = 1;
                }
                else
                {
                    if (neutralAnkleY < state.StanceAnkleFloor) state.StanceAnkleFloor = neutralAnkleY;
                    if (neutralToeY < state.StanceToeFloor) state.StanceToeFloor = neutralToeY;
                }
            }
            else if (state.InFloorStance != 0)
            {
                state.LastAnkleFloor = state.StanceAnkleFloor;
                state.LastToeFloor = state.StanceToeFloor;
                state.HasLastFloor = 1;
                state.InFloorStance = 0;
            }
            ankleFloor = state.LastAnkleFloor;
            toeFloor = state.LastToeFloor;
            if (state.InFloorStance != 0)
            {
                bool last = state.HasLastFloor != 0;
                ankleFloor = last && state.LastAnkleFloor < state.StanceAnkleFloor ? state.LastAnkleFloor : state.StanceAnkleFloor;
                toeFloor = last && state.LastToeFloor < state.StanceToeFloor ? state.LastToeFloor : state.StanceToeFloor;
            }
            return state.HasLastFloor != 0 || state.InFloorStance != 0;
        }
    }
}

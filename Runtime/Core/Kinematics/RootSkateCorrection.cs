using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>The root skate correction between frames. Plain, blittable fields (a Unity job keeps it in a native array).</summary>
    /// <remarks>Horizontal offsets as X and Z scalars: Mono's JIT (Unity's) builds, zeroes and copies a Vec3 temporary for
    /// each whole-vector assignment.</remarks>
    internal struct RootSkateState
    {
        /// <summary>World offset the stance feet's skate asks of the root (horizontal, accumulated).</summary>
        internal double DesiredX, DesiredZ;
        /// <summary>World offset given to the root so far (Desired as it was at the last take).</summary>
        internal double AppliedX, AppliedZ;
        /// <summary>What was given since the last measure: the feet measured then moved by it as well as by their skate.</summary>
        internal double ShownX, ShownZ;
    }

    /// <summary>
    /// Etemad and Arya's footskate remedy, frame by frame and causal: the skate of the stance feet is subtracted from the
    /// root's path. The one root correction of <c>apply</c>, <c>apply --runtime</c>, <c>FootPlantCorrection</c> and
    /// the Unity player (whose root motion takes it in <c>OnAnimatorMove</c>). Allocation-free.
    /// </summary>
    /// <remarks>
    /// Each frame has two calls. <see cref="Take"/>, where the root moves (the player's root motion, a BVH frame's root
    /// channels), before the pose is planted: the root is given what the skate measured so far asks. <see cref="Measure"/>,
    /// after <see cref="FootLock"/> has stepped both feet on the pose so moved: the step of each locked foot's point in contact (heel, then toe), less what the root was given meanwhile, is that foot's skate,
    /// averaged over the feet in double support and accumulated (so within a stance the root follows the skate and between
    /// stances it holds, no jump back). A touch-down frame's step is the landing, not skate: a lock's first frame has none.
    /// The skate measured in one frame is taken in the next: the player's root motion (<c>OnAnimatorMove</c>) comes before
    /// the pose pass that plants the feet, so every path takes it one frame late, the same way (the lock holds what is left).
    /// No step limit: the whole-clip correction kept a corrected root step within the clip's largest, which a causal step
    /// only knows as the largest so far; held to that, a walk starting from standing kept part of its correction back
    /// (dataset-2 corpus 2.46 -> 2.51 cm). A step that breaks a lock (beyond its unlock radius: a jump, not a slide) is not
    /// measured (<see cref="FootLock"/>).
    /// </remarks>
    internal static class RootSkateCorrection
    {
        /// <summary>Forgets the correction (a rebind to another clip): the root's offset starts again from zero.</summary>
        public static void Reset(ref RootSkateState state) => state = default;

        /// <summary>
        /// The root's extra step this frame, world units (horizontal), <paramref name="dt"/> seconds after the last.
        /// <paramref name="decaySeconds"/> above 0 lets the
        /// asked offset relax toward the uncorrected path with that time constant (<c>CorrectionOptions.RootOffsetDecaySeconds</c>).
        /// </summary>
        public static Vec3 Take(ref RootSkateState state, double dt, double decaySeconds = 0)
        {
            if (!(dt > 0)) return default;
            if (decaySeconds > 0)
            {
                double decay = Math.Exp(-dt / decaySeconds);
                state.DesiredX *= decay;
                state.DesiredZ *= decay;
            }
            double wx = state.DesiredX - state.AppliedX, wz = state.DesiredZ - state.AppliedZ;
            if (wx == 0 && wz == 0) return default;
            state.AppliedX = state.DesiredX;
            state.AppliedZ = state.DesiredZ;
            state.ShownX += wx;
            state.ShownZ += wz;
            return new Vec3(wx, 0, wz);
        }

        /// <summary>
        /// Accumulates this frame's skate of the locked feet (<see cref="FootLockState"/> after <see cref="FootLock.Step"/>),
        /// scaled by <paramref name="weight"/> (0..1: the correction's share, times the IK's weight at run time).
        /// </summary>
        public static void Measure(ref RootSkateState state, in FootLockState left, in FootLockState right, double weight)
        {
            double shownX = state.ShownX, shownZ = state.ShownZ;
            state.ShownX = 0;
            state.ShownZ = 0;
            int planted = left.HasContactStep + right.HasContactStep;
            if (planted == 0 || !(weight > 0)) return;
            double x = 0, z = 0;
            if (left.HasContactStep != 0) { x += left.ContactStepX; z += left.ContactStepZ; }
            if (right.HasContactStep != 0) { x += right.ContactStepX; z += right.ContactStepZ; }
            // The feet were measured on a pose the root had moved by what was shown: their own skate is the rest.
            double k = planted == 2 ? 0.5 : 1, share = weight < 1 ? weight : 1;
            state.DesiredX -= (x * k - shownX) * share;
            state.DesiredZ -= (z * k - shownZ) * share;
        }

        /// <summary>The root's offset so far, world units: what the BVH paths add to the root's channels each frame.</summary>
        public static Vec3 Offset(in RootSkateState state) => new Vec3(state.AppliedX, 0, state.AppliedZ);

        /// <summary>
        /// Moves the root of frame <paramref name="f"/> by the world offset <paramref name="offset"/>: its position channels in
        /// <paramref name="values"/> (expressed in the root's parent frame; an axis without a channel is dropped) and the
        /// frame's world <paramref name="positions"/> (every joint under the root moves with it).
        /// </summary>
        public static void ShiftRoot(double[] values, Skeleton skeleton, int f, int root, Vec3 offset, Vec3[] positions, Quat[] rotations)
        {
            if (offset.X == 0 && offset.Y == 0 && offset.Z == 0) return;
            int parent = skeleton.Joints[root].Parent;
            Vec3 local = parent >= 0 ? rotations[parent].Conjugate().Rotate(offset) : offset;
            int b = f * skeleton.ChannelCount;
            int cx = skeleton.PositionChannel(root, 0), cy = skeleton.PositionChannel(root, 1), cz = skeleton.PositionChannel(root, 2);
            if (cx >= 0) values[b + cx] += local.X;
            if (cy >= 0) values[b + cy] += local.Y;
            if (cz >= 0) values[b + cz] += local.Z;
            for (int j = 0; j < positions.Length; j++) positions[j] += offset;
        }
    }
}

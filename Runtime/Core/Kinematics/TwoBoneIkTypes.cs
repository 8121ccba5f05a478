using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// One two-bone chain (root - mid - tip, e.g. hip - knee - ankle) in world space, and where its tip should go.
    /// Plain fields so a Unity animation job can fill it without allocating; Unity's float3 and quaternion convert
    /// component by component (w, x, y, z) to <see cref="Vec3"/> and <see cref="Quat"/>.
    /// </summary>
    internal struct TwoBoneIkInput
    {
        /// <summary>Root joint (hip) world position, cm.</summary>
        public Vec3 RootPosition;
        /// <summary>Mid joint (knee) world position, cm.</summary>
        public Vec3 MidPosition;
        /// <summary>Tip joint (ankle) world position, cm.</summary>
        public Vec3 TipPosition;
        /// <summary>Root joint world rotation.</summary>
        public Quat RootRotation;
        /// <summary>Mid joint world rotation.</summary>
        public Quat MidRotation;
        /// <summary>Where the tip should go, world, cm.</summary>
        public Vec3 Target;
        /// <summary>A world point the mid joint should bend toward (the knee's side), cm; used when <see cref="PoleWeight"/> is above 0.</summary>
        public Vec3 PoleHint;
        /// <summary>0: keep the chain's current bend plane; 1: turn the bend plane to contain <see cref="PoleHint"/>.</summary>
        public double PoleWeight;
        /// <summary>0 returns the input pose, 1 the full solve; in between, the rotation changes are interpolated
        /// (normalised lerp from no change), so the tip moves along a smooth arc toward the target.</summary>
        public double Weight;
        /// <summary>
        /// Soft limit near full extension, as a fraction of the chain's length (e.g. 0.02): within that distance of
        /// full reach the tip eases toward the limit instead of hitting it, so the knee never snaps straight.
        /// 0 clamps hard.
        /// </summary>
        public double SoftFraction;
    }

    /// <summary>The solved chain: new world rotations of root and mid joints, and where the joints end up.</summary>
    internal struct TwoBoneIkResult
    {
        /// <summary>New root joint (hip) world rotation.</summary>
        public Quat RootRotation;
        /// <summary>New mid joint (knee) world rotation.</summary>
        public Quat MidRotation;
        /// <summary>New mid joint world position, cm.</summary>
        public Vec3 MidPosition;
        /// <summary>New tip joint world position, cm (the target, unless out of reach or softened).</summary>
        public Vec3 TipPosition;
    }
}

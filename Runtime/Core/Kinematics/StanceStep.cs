using System;
using System.Runtime.CompilerServices;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>One foot's progress through a stance, between frames. Plain, blittable fields (a Unity job keeps it in a native array).</summary>
    internal struct StanceState
    {
        /// <summary>Horizontal distance the point in contact has slid since the stance began, world units (Y zero).</summary>
        public Vec3 Slid;
        /// <summary>Where the heel was pinned when it came down while the toe carried the foot.</summary>
        public Vec3 HeelPin;
        /// <summary>1 once <see cref="HeelPin"/> holds a place.</summary>
        public int HeelPinned;
        /// <summary>1 once the toe carries the foot (it then does to the stance's end).</summary>
        public int ToeCarries;
        /// <summary>1 after the stance's first frame.</summary>
        public int Started;
    }

    /// <summary>
    /// The stance rule of the foot plant (<c>FootLock</c>, stepped by the runtime's job and over a clip by
    /// <c>FootPlantCorrection</c>), one frame at a time and causal (it sees this frame and the one before): each point in contact (heel, later toe) is held where it was while it
    /// carries the foot, and once the toe carries the foot with the heel down too, the foot is turned about the pinned
    /// toe so the heel keeps where it came down.
    /// </summary>
    internal static class StanceStep
    {
        /// <summary>
        /// Advances a stance by one frame. <paramref name="previousAnkle"/> and <paramref name="previousToe"/> are the
        /// animated points one frame earlier (ignored when <paramref name="hasPrevious"/> is false); floors and
        /// <paramref name="toeDown"/> as in <see cref="FootTrajectories"/>. Writes (<paramref name="offsetX"/>,
        /// <paramref name="offsetZ"/>), the horizontal offset of the planted from the animated ankle, and <paramref name="yaw"/>,
        /// the foot's turn about the world vertical, radians; <paramref name="s"/> carries the stance to the next frame.
        /// In scalars, the points passed by reference: Mono's JIT (Unity's editor and Mono players) copies every Vec3
        /// argument and temporary through memory and zeroes each temporary on entry.
        /// </summary>
        public static void Step(ref StanceState s, in Vec3 ankle, in Vec3 toe, in Vec3 previousAnkle, in Vec3 previousToe, bool hasPrevious,
            double ankleFloor, double toeFloor, double toeDown, out double offsetX, out double offsetZ, out double yaw)
        {
            // Once the toe carries the foot it carries it to the contact's end: a styled ankle dipping back below
            // the toe's level (a shuffling foot rocks) handed the foot back to the heel for a frame or two, and the
            // foot's turn about the toe snapped back, swinging the heel at 25 cm/s (elderly on dataset-2 neutrals).
            if (s.ToeCarries == 0 && ToeIsLower(ankle, toe, previousToe, hasPrevious, ankleFloor, toeFloor, toeDown)) s.ToeCarries = 1;
            bool toeCarries = s.ToeCarries != 0;
            if (s.Started != 0 && hasPrevious)
            {
                double dx = toeCarries ? toe.X - previousToe.X : ankle.X - previousAnkle.X;
                double dz = toeCarries ? toe.Z - previousToe.Z : ankle.Z - previousAnkle.Z;
                s.Slid = new Vec3(s.Slid.X + dx, 0, s.Slid.Z + dz);
            }
            s.Started = 1;
            double slidX = s.Slid.X, slidZ = s.Slid.Z;
            double heelDown = toeCarries ? HeelDownWeight(ankle.Y - ankleFloor, toeDown) : 0;
            if (heelDown <= 0)
            {
                s.HeelPinned = 0;
                offsetX = -slidX;
                offsetZ = -slidZ;
                yaw = 0;
                return;
            }
            // Both points down, the toe carrying: turn the foot about the pinned toe so the heel keeps its place.
            double footX = toe.X - ankle.X, footZ = toe.Z - ankle.Z;
            double pinnedToeX = toe.X - slidX, pinnedToeZ = toe.Z - slidZ;
            if (s.HeelPinned == 0) { s.HeelPin = new Vec3(ankle.X - slidX, ankle.Y, ankle.Z - slidZ); s.HeelPinned = 1; }
            double turn = heelDown * YawFromTo(footX, footZ, pinnedToeX - s.HeelPin.X, pinnedToeZ - s.HeelPin.Z);
            Trig.SinCos(turn, out double sin, out double cos); // Trig: Mono's Math.Sin/Cos are x87 instructions (30-80 ns each)
            // The target ankle: the pinned toe less the foot vector turned by the yaw about +Y (right-handed: +X goes
            // to -Z at 90 degrees).
            offsetX = pinnedToeX - (footX * cos + footZ * sin) - ankle.X;
            offsetZ = pinnedToeZ - (-footX * sin + footZ * cos) - ankle.Z;
            yaw = turn;
        }

        /// <summary>True when the toe rather than the ankle is the point in contact (see <see cref="FootTrajectories"/>).</summary>
        public static bool ToeIsLower(in Vec3 ankle, in Vec3 toe, in Vec3 previousToe, bool hasPrevious, double ankleFloor, double toeFloor, double toeDown)
        {
            double toeHeight = toe.Y - toeFloor;
            if (toeHeight < ankle.Y - ankleFloor) return true;
            // A toe that is down and not rising carries the foot; a rising toe is the foot pivoting up about its heel.
            bool rising = hasPrevious && toe.Y > previousToe.Y;
            return toeHeight < toeDown && !rising;
        }

        /// <summary>How far the foot's lower point is below its floor level (0 when above).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double Penetration(in Vec3 ankle, in Vec3 toe, double ankleFloor, double toeFloor)
        {
            // Not Math.Max: a call on Mono. Equal to Math.Max(0, Math.Max(a, t)) for non-NaN heights, +0 when not below.
            double a = ankleFloor - ankle.Y, t = toeFloor - toe.Y, deeper = a > t ? a : t;
            return deeper > 0 ? deeper : 0;
        }

        // 1 while the heel is within the toe's "down" height of its floor, easing to 0 at twice that: the turn fades in
        // as the heel lands and out as it lifts, so the foot never jumps between pinning one point and both.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double HeelDownWeight(double heelHeight, double downHeight) =>
            downHeight > 0 ? Ease(2 - heelHeight / downHeight) : 0;

        // Signed angle (radians) about +Y turning the horizontal vector (ax, az) onto (bx, bz); 0 when either is zero.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double YawFromTo(double ax, double az, double bx, double bz)
        {
            double cross = az * bx - ax * bz, dot = ax * bx + az * bz;
            return cross == 0 && dot == 0 ? 0 : Trig.Atan2(cross, dot);
        }

        /// <summary>Smoothstep: zero slope at both ends, so the IK's influence starts and stops without a kink.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double Ease(double t) => t <= 0 ? 0 : t >= 1 ? 1 : t * t * (3 - 2 * t);
    }
}

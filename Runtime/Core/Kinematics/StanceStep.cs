using System;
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
    /// <see cref="FootPlantCorrection"/>), one frame at a time and causal (it sees this frame and the one before): each point in contact (heel, later toe) is held where it was while it
    /// carries the foot, and once the toe carries the foot with the heel down too, the foot is turned about the pinned
    /// toe so the heel keeps where it came down.
    /// </summary>
    internal static class StanceStep
    {
        /// <summary>
        /// Advances a stance by one frame. <paramref name="previousAnkle"/> and <paramref name="previousToe"/> are the
        /// animated points one frame earlier (ignored when <paramref name="hasPrevious"/> is false); floors and
        /// <paramref name="toeDown"/> as in <see cref="FootTrajectories"/>. Writes <paramref name="offset"/>, planted minus
        /// animated ankle (its Y is <paramref name="lift"/>), and <paramref name="yaw"/>, the foot's turn about the world
        /// vertical, radians; <paramref name="s"/> carries the stance to the next frame.
        /// </summary>
        public static void Step(ref StanceState s, Vec3 ankle, Vec3 toe, Vec3 previousAnkle, Vec3 previousToe, bool hasPrevious,
            double ankleFloor, double toeFloor, double toeDown, double lift, out Vec3 offset, out double yaw)
        {
            // Once the toe carries the foot it carries it to the contact's end: a styled ankle dipping back below
            // the toe's level (a shuffling foot rocks) handed the foot back to the heel for a frame or two, and the
            // foot's turn about the toe snapped back, swinging the heel at 25 cm/s (elderly on dataset-2 neutrals).
            if (s.ToeCarries == 0 && ToeIsLower(ankle, toe, previousToe, hasPrevious, ankleFloor, toeFloor, toeDown)) s.ToeCarries = 1;
            bool toeCarries = s.ToeCarries != 0;
            if (s.Started != 0 && hasPrevious)
            {
                Vec3 d = toeCarries ? toe - previousToe : ankle - previousAnkle;
                s.Slid += new Vec3(d.X, 0, d.Z);
            }
            s.Started = 1;
            Vec3 slid = s.Slid;
            offset = new Vec3(-slid.X, lift, -slid.Z);
            yaw = 0;
            double heelDown = toeCarries ? HeelDownWeight(ankle.Y - ankleFloor, toeDown) : 0;
            if (heelDown <= 0) { s.HeelPinned = 0; return; }
            // Both points down, the toe carrying: turn the foot about the pinned toe so the heel keeps its place.
            Vec3 footVector = toe - ankle;
            Vec3 pinnedToe = toe + new Vec3(-slid.X, 0, -slid.Z);
            if (s.HeelPinned == 0) { s.HeelPin = ankle + new Vec3(-slid.X, 0, -slid.Z); s.HeelPinned = 1; }
            double turn = heelDown * YawFromTo(footVector, pinnedToe - s.HeelPin);
            Vec3 target = pinnedToe - RotateAboutVertical(footVector, turn);
            offset = new Vec3(target.X - ankle.X, lift, target.Z - ankle.Z);
            yaw = turn;
        }

        /// <summary>True when the toe rather than the ankle is the point in contact (see <see cref="FootTrajectories"/>).</summary>
        public static bool ToeIsLower(Vec3 ankle, Vec3 toe, Vec3 previousToe, bool hasPrevious, double ankleFloor, double toeFloor, double toeDown)
        {
            double toeHeight = toe.Y - toeFloor;
            if (toeHeight < ankle.Y - ankleFloor) return true;
            // A toe that is down and not rising carries the foot; a rising toe is the foot pivoting up about its heel.
            bool rising = hasPrevious && toe.Y > previousToe.Y;
            return toeHeight < toeDown && !rising;
        }

        /// <summary>How far the foot's lower point is below its floor level (0 when above).</summary>
        public static double Penetration(Vec3 ankle, Vec3 toe, double ankleFloor, double toeFloor) =>
            Math.Max(0, Math.Max(ankleFloor - ankle.Y, toeFloor - toe.Y));

        // 1 while the heel is within the toe's "down" height of its floor, easing to 0 at twice that: the turn fades in
        // as the heel lands and out as it lifts, so the foot never jumps between pinning one point and both.
        static double HeelDownWeight(double heelHeight, double downHeight) =>
            downHeight > 0 ? Ease(2 - heelHeight / downHeight) : 0;

        // Signed angle (radians) about +Y turning the horizontal part of a onto that of b; 0 when either is vertical.
        static double YawFromTo(Vec3 a, Vec3 b)
        {
            double cross = a.Z * b.X - a.X * b.Z, dot = a.X * b.X + a.Z * b.Z;
            return cross == 0 && dot == 0 ? 0 : Trig.Atan2(cross, dot);
        }

        /// <summary>v turned by <paramref name="angle"/> radians about +Y (right-handed: +X goes to -Z at 90 degrees).</summary>
        public static Vec3 RotateAboutVertical(Vec3 v, double angle)
        {
            Trig.SinCos(angle, out double s, out double c); // Trig: Mono's Math.Sin/Cos are x87 instructions (30-80 ns each)
            return new Vec3(v.X * c + v.Z * s, v.Y, -v.X * s + v.Z * c);
        }

        /// <summary>Smoothstep: zero slope at both ends, so the IK's influence starts and stops without a kink.</summary>
        public static double Ease(double t) => t <= 0 ? 0 : t >= 1 ? 1 : t * t * (3 - 2 * t);
    }
}

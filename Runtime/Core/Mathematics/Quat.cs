#nullable enable
using System;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Mathematics
{
    /// <summary>A unit quaternion (W + Xi + Yj + Zk) in double precision; rotations act on column vectors.</summary>
    public readonly struct Quat : IEquatable<Quat>
    {
        /// <summary>Scalar part.</summary>
        public readonly double W;
        /// <summary>Vector part, X.</summary>
        public readonly double X;
        /// <summary>Vector part, Y.</summary>
        public readonly double Y;
        /// <summary>Vector part, Z.</summary>
        public readonly double Z;

        /// <summary>Creates a quaternion from its components (not normalised).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public Quat(double w, double x, double y, double z) { W = w; X = x; Y = y; Z = z; }

        /// <summary>The identity rotation.</summary>
        public static Quat Identity => new Quat(1, 0, 0, 0);

        /// <summary>Rotation of <paramref name="angleRadians"/> about a unit <paramref name="axis"/>.</summary>
        public static Quat FromAxisAngle(Vec3 axis, double angleRadians)
        {
            double half = 0.5 * angleRadians;
            double s = Math.Sin(half);
            return new Quat(Math.Cos(half), axis.X * s, axis.Y * s, axis.Z * s);
        }

        /// <summary>
        /// <paramref name="rotation"/> turned about the vertical (+Y) by <paramref name="yawRadians"/>:
        /// <c>FromAxisAngle(Vec3.Up, yaw) * rotation</c> written out, its sine and cosine <see cref="Trig"/>'s. A foot
        /// plant turns each planted foot every frame, and Mono's <see cref="Math.Sin"/> and <see cref="Math.Cos"/> are x87
        /// code (30-80 ns each); Trig's give the same bits on every runtime, within 1 ulp of Math's.
        /// </summary>
        internal static Quat TurnedAboutVertical(double yawRadians, in Quat rotation)
        {
            Trig.SinCos(0.5 * yawRadians, out double s, out double c);
            return new Quat(c * rotation.W - s * rotation.Y, c * rotation.X + s * rotation.Z,
                c * rotation.Y + s * rotation.W, c * rotation.Z - s * rotation.X);
        }

        /// <summary>Hamilton product: applying <paramref name="b"/> first, then <paramref name="a"/>.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quat operator *(Quat a, Quat b) => new Quat(
            a.W * b.W - a.X * b.X - a.Y * b.Y - a.Z * b.Z,
            a.W * b.X + a.X * b.W + a.Y * b.Z - a.Z * b.Y,
            a.W * b.Y - a.X * b.Z + a.Y * b.W + a.Z * b.X,
            a.W * b.Z + a.X * b.Y - a.Y * b.X + a.Z * b.W);

        /// <summary>The inverse of a unit quaternion.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public Quat Conjugate() => new Quat(W, -X, -Y, -Z);

        /// <summary>The same rotation with the opposite sign.</summary>
        public Quat Negated() => new Quat(-W, -X, -Y, -Z);

        /// <summary>4-D dot product; its sign tells whether two quaternions lie in the same hemisphere.</summary>
        public static double Dot(Quat a, Quat b) => a.W * b.W + a.X * b.X + a.Y * b.Y + a.Z * b.Z;

        /// <summary>Unit-length copy; a zero quaternion becomes the identity.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public Quat Normalized()
        {
            double n = Math.Sqrt(W * W + X * X + Y * Y + Z * Z);
            return n > 1e-300 ? new Quat(W / n, X / n, Y / n, Z / n) : Identity;
        }

        /// <summary>Rotates a vector.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public Vec3 Rotate(Vec3 v)
        {
            // t = 2 q_v x v; v' = v + w t + q_v x t
            double tx = 2 * (Y * v.Z - Z * v.Y);
            double ty = 2 * (Z * v.X - X * v.Z);
            double tz = 2 * (X * v.Y - Y * v.X);
            return new Vec3(
                v.X + W * tx + (Y * tz - Z * ty),
                v.Y + W * ty + (Z * tx - X * tz),
                v.Z + W * tz + (X * ty - Y * tx));
        }

        /// <summary>Rotation vector (axis times angle, radians) of the shortest equivalent rotation.</summary>
        public Vec3 Log()
        {
            Quat q = W < 0 ? Negated() : this;
            double s = Math.Sqrt(q.X * q.X + q.Y * q.Y + q.Z * q.Z);
            if (s < 1e-12)
                return new Vec3(2 * q.X, 2 * q.Y, 2 * q.Z);
            double angle = 2 * Math.Atan2(s, q.W);
            double k = angle / s;
            return new Vec3(q.X * k, q.Y * k, q.Z * k);
        }

        /// <summary>Rotation vector without folding to the shortest rotation: keeps continuity when the
        /// caller has already made quaternion signs continuous (angles up to 2 pi).</summary>
        public Vec3 LogContinuous()
        {
            double s = Math.Sqrt(X * X + Y * Y + Z * Z);
            if (s < 1e-12)
                return new Vec3(2 * X, 2 * Y, 2 * Z) * Math.Sign(W == 0 ? 1 : W);
            double angle = 2 * Math.Atan2(s, W);
            double k = angle / s;
            return new Vec3(X * k, Y * k, Z * k);
        }

        /// <summary>The rotation whose rotation vector (radians) is <paramref name="v"/>.</summary>
        public static Quat Exp(Vec3 v)
        {
            double angle = v.Length;
            if (angle < 1e-12)
                return new Quat(1, 0.5 * v.X, 0.5 * v.Y, 0.5 * v.Z).Normalized();
            double s = Math.Sin(0.5 * angle) / angle;
            return new Quat(Math.Cos(0.5 * angle), v.X * s, v.Y * s, v.Z * s);
        }

        /// <summary>Spherical interpolation along the shorter arc, t in [0, 1].</summary>
        public static Quat Slerp(Quat a, Quat b, double t)
        {
            if (Dot(a, b) < 0) b = b.Negated();
            Vec3 delta = (a.Conjugate() * b).Log();
            return (a * Exp(delta * t)).Normalized();
        }

        /// <summary>Angle of the rotation taking <paramref name="a"/> to <paramref name="b"/>, radians, in [0, pi].</summary>
        public static double AngleBetween(Quat a, Quat b) => (a.Conjugate() * b).Log().Length;

        /// <summary>Shortest rotation taking direction <paramref name="from"/> to direction <paramref name="to"/>.</summary>
        public static Quat FromTo(Vec3 from, Vec3 to) => FromToUnit(from.Normalized(), to.Normalized());

        /// <summary>
        /// <see cref="FromTo"/> for unit vectors (not normalised again, for the IK's inner loop). Opposite directions turn
        /// half a circle about an axis perpendicular to <paramref name="from"/>.
        /// </summary>
        internal static Quat FromToUnit(Vec3 from, Vec3 to)
        {
            double d = Vec3.Dot(from, to);
            if (d < -1 + 1e-12)
            {
                Vec3 axis = Vec3.Cross(from, Vec3.UnitX);
                if (axis.LengthSquared < 1e-12) axis = Vec3.Cross(from, Vec3.Up);
                return FromAxisAngle(axis.Normalized(), Math.PI);
            }
            Vec3 c = Vec3.Cross(from, to);
            return new Quat(1 + d, c.X, c.Y, c.Z).Normalized();
        }

        /// <summary>True when every component is finite.</summary>
        public bool IsFinite => !(double.IsNaN(W) || double.IsInfinity(W) || double.IsNaN(X) || double.IsInfinity(X) ||
                                  double.IsNaN(Y) || double.IsInfinity(Y) || double.IsNaN(Z) || double.IsInfinity(Z));

        /// <inheritdoc />
        public bool Equals(Quat other) => W == other.W && X == other.X && Y == other.Y && Z == other.Z;
        /// <inheritdoc />
        public override bool Equals(object? obj) => obj is Quat other && Equals(other);
        /// <inheritdoc />
        public override int GetHashCode() => HashCode.Combine(W, X, Y, Z);
        /// <inheritdoc />
        public override string ToString() => FormattableString.Invariant($"({W:G6}; {X:G6}, {Y:G6}, {Z:G6})");
    }
}

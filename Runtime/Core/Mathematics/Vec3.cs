#nullable enable
using System;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Mathematics
{
    /// <summary>A 3-vector in double precision (centimetres for positions; Y is up).</summary>
    /// <remarks>Hand-written rather than System.Numerics.Vector3: analysis needs double precision so
    /// that BVH values round-trip and FK errors stay far below the printed precision.</remarks>
    public readonly struct Vec3 : IEquatable<Vec3>
    {
        /// <summary>X component.</summary>
        public readonly double X;
        /// <summary>Y component (up).</summary>
        public readonly double Y;
        /// <summary>Z component.</summary>
        public readonly double Z;

        /// <summary>Creates a vector.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public Vec3(double x, double y, double z) { X = x; Y = y; Z = z; }

        /// <summary>The zero vector.</summary>
        public static Vec3 Zero => default;
        /// <summary>The world up axis (0, 1, 0).</summary>
        public static Vec3 Up => new Vec3(0, 1, 0);
        /// <summary>Unit X.</summary>
        public static Vec3 UnitX => new Vec3(1, 0, 0);
        /// <summary>Unit Z.</summary>
        public static Vec3 UnitZ => new Vec3(0, 0, 1);

        /// <summary>Euclidean length.</summary>
        public double Length { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => Math.Sqrt(X * X + Y * Y + Z * Z); }
        /// <summary>Squared length.</summary>
        public double LengthSquared { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => X * X + Y * Y + Z * Z; }

        /// <summary>This vector scaled to unit length; the zero vector stays zero.</summary>
        public Vec3 Normalized()
        {
            double length = Length;
            return length > 1e-300 ? this / length : Zero;
        }

        /// <summary>Dot product.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double Dot(Vec3 a, Vec3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;
        /// <summary>Cross product (right-handed).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 Cross(Vec3 a, Vec3 b) =>
            new Vec3(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);
        /// <summary>Linear interpolation, t in [0, 1] (not clamped).</summary>
        public static Vec3 Lerp(Vec3 a, Vec3 b, double t) => a + (b - a) * t;
        /// <summary>Distance between two points.</summary>
        public static double Distance(Vec3 a, Vec3 b) => (a - b).Length;

        /// <summary>Sum.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 operator +(Vec3 a, Vec3 b) => new Vec3(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
        /// <summary>Difference.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 operator -(Vec3 a, Vec3 b) => new Vec3(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
        /// <summary>Negation.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 operator -(Vec3 a) => new Vec3(-a.X, -a.Y, -a.Z);
        /// <summary>Scale.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 operator *(Vec3 a, double s) => new Vec3(a.X * s, a.Y * s, a.Z * s);
        /// <summary>Scale.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 operator *(double s, Vec3 a) => new Vec3(a.X * s, a.Y * s, a.Z * s);
        /// <summary>Division by a scalar.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 operator /(Vec3 a, double s) => new Vec3(a.X / s, a.Y / s, a.Z / s);

        /// <summary>True when every component is finite.</summary>
        public bool IsFinite => !(double.IsNaN(X) || double.IsInfinity(X) || double.IsNaN(Y) || double.IsInfinity(Y) || double.IsNaN(Z) || double.IsInfinity(Z));

        /// <inheritdoc />
        public bool Equals(Vec3 other) => X == other.X && Y == other.Y && Z == other.Z;
        /// <inheritdoc />
        public override bool Equals(object? obj) => obj is Vec3 other && Equals(other);
        /// <inheritdoc />
        public override int GetHashCode() => HashCode.Combine(X, Y, Z);
        /// <inheritdoc />
        public override string ToString() => FormattableString.Invariant($"({X:G6}, {Y:G6}, {Z:G6})");
    }
}

using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Adds a style offset to a joint's local rotation in the log-map DOF encoding: the DOFs are the rotation vector
    /// (degrees) of <c>reference^-1 * local</c>, so the styled rotation is
    /// <c>reference * exp(log(reference^-1 * local) + offset)</c>, exactly the encoder's inverse. Allocation-free.
    /// </summary>
    /// <remarks>
    /// It runs per bone per frame, so the <see cref="Quat"/> members it composes (Conjugate, *, Log, Exp, Dot, Negated)
    /// are written out here on plain doubles, without the struct calls and temporaries Mono's JIT (Unity's) does not
    /// inline, and the log and exponential are <see cref="Trig"/>'s atan, sine and cosine polynomials evaluated on squares
    /// (Mono's <c>Math.Atan2</c>, <c>Sin</c>, <c>Cos</c> and <c>Sqrt</c> are x87 code, 2-3x the rest of a bone; the
    /// polynomials give the same bits on every runtime). It differs from the composition by at most 6.9e-16 per component
    /// (1.6e-13 degrees): <c>RotationOffsetTests</c> bound it on every branch.
    /// </remarks>
    public static class RotationOffset
    {
        const double DegToRad = System.Math.PI / 180;

        /// <summary>The styled local rotation.</summary>
        /// <param name="reference">The joint's reference rotation the DOFs are measured from (identity when none).</param>
        /// <param name="local">The neutral local rotation.</param>
        /// <param name="offsetDegrees">Offset of the three rotation-vector DOFs, degrees.</param>
        public static Quat Apply(in Quat reference, in Quat local, in Vec3 offsetDegrees)
        {
            double offsetX = offsetDegrees.X, offsetY = offsetDegrees.Y, offsetZ = offsetDegrees.Z;
            if (offsetX == 0 && offsetY == 0 && offsetZ == 0) return local;
            // q = reference.Conjugate() * local (Hamilton product, the conjugate's negated vector part folded into the
            // signs: the same bits). The components are read in place: Mono keeps every local in memory anyway.
            double qw = reference.W * local.W + reference.X * local.X + reference.Y * local.Y + reference.Z * local.Z;
            double qx = reference.W * local.X - reference.X * local.W - reference.Y * local.Z + reference.Z * local.Y;
            double qy = reference.W * local.Y + reference.X * local.Z - reference.Y * local.W - reference.Z * local.X;
            double qz = reference.W * local.Z - reference.X * local.Y + reference.Y * local.X - reference.Z * local.W;
            // v = q.Log(), the shortest rotation's vector: q's vector part times k = angle / s, s = |q.xyz|, angle <= pi
            // (qw >= 0). tan(angle / 4) = s / d, d = |q| + qw; up to 94.5 degrees it is inside atan's unreduced series
            // (t < 0.4375) and k = 4 atan(t) / s = 4 (atan(t) / t) / d, a polynomial in t^2 = s^2 / d^2. Beyond, one more
            // half-angle step, tan(x / 2) = tan x / (1 + sqrt(1 + tan^2 x)): tan(angle / 8) = s / d2, d2 = d +
            // sqrt(d^2 + s^2), at most tan(pi / 8), and k = 8 (atan(t) / t) / d2. No arc tangent call, no s (2 at 0).
            if (qw < 0) { qw = -qw; qx = -qx; qy = -qy; qz = -qz; }
            double ss = qx * qx + qy * qy + qz * qz;
            // |q| of a quaternion normalised in float (Unity's) or double: sqrt(1 + e) = 1 + e / 2 - e^2 / 8 to 5e-20
            // when |e| < 2^-20 (Mono's square root is x87 through memory; a third of a bone's time without this).
            double e = ss + qw * qw - 1;
            double d = (e < 9.5367431640625e-7 && e > -9.5367431640625e-7 ? 1 + e * (0.5 - 0.125 * e) : System.Math.Sqrt(ss + qw * qw)) + qw;
            double inverse = 1 / d, t2 = ss / (d * d), k; // two divisions side by side: t2 is on the chain, inverse not yet
            if (t2 < 0.19140625) k = 4 * inverse * Trig.AtanOverXOfSquare(t2); // 0.4375^2
            else
            {
                double d2 = d + System.Math.Sqrt(d * d + ss);
                k = d2 > 0 ? 8 * Trig.AtanOverXOfSquare(ss / (d2 * d2)) / d2 : 2; // 0 only for a zero quaternion
            }
            // u = v + offset in radians; e = Quat.Exp(u) = (cos(a / 2), u sin(a / 2) / a), a = |u|. Up to a = pi the
            // quarter angle g = a / 4 is in the sine and cosine kernels' range: sin(a / 2) / a = (sin g / g) cos g / 2 and
            // cos(a / 2) = 1 - 2 g^2 (sin g / g)^2, polynomials in g^2 = a^2 / 16 (no square root; exact at a = 0).
            // |u|^2 = k^2 |q.xyz|^2 + 2 k (q.xyz . o) + |o|^2, o the offset in radians: all but k known before k is, so
            // the exponential's polynomials start one multiply-add after it rather than after u and its three squares.
            double ox = offsetX * DegToRad, oy = offsetY * DegToRad, oz = offsetZ * DegToRad;
            double qo = qx * ox + qy * oy + qz * oz, oo = ox * ox + oy * oy + oz * oz;
            double ux = qx * k + ox, uy = qy * k + oy, uz = qz * k + oz;
            double angleSq = k * (k * ss + 2 * qo) + oo, sinOver, ew;
            if (angleSq <= System.Math.PI * System.Math.PI)
            {
                double g2 = 0.0625 * angleSq, sinc = Trig.SinOverXOfSquare(g2);
                sinOver = 0.5 * sinc * Trig.CosOfSquare(g2);
                ew = 1 - 2 * g2 * sinc * sinc;
            }
            else
            {
                double angle = System.Math.Sqrt(angleSq);
                Trig.SinCos(0.5 * angle, out double sinHalf, out ew);
                sinOver = sinHalf / angle;
            }
            double ex = ux * sinOver, ey = uy * sinOver, ez = uz * sinOver;
            // styled = reference * e, kept in the input's hemisphere so interpolation downstream takes the short way.
            double w = reference.W * ew - reference.X * ex - reference.Y * ey - reference.Z * ez;
            double x = reference.W * ex + reference.X * ew + reference.Y * ez - reference.Z * ey;
            double y = reference.W * ey - reference.X * ez + reference.Y * ew + reference.Z * ex;
            double z = reference.W * ez + reference.X * ey - reference.Y * ex + reference.Z * ew;
            return w * local.W + x * local.X + y * local.Y + z * local.Z < 0 ? new Quat(-w, -x, -y, -z) : new Quat(w, x, y, z);
        }
    }
}

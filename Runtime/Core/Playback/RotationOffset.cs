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
    /// are written out here on plain doubles, operation for operation in the same order: the same bits, without the
    /// struct calls and temporaries Mono's JIT (Unity's) does not inline (5x faster there, the same on CoreCLR).
    /// <c>RotationOffsetTests</c> checks it against the composition bit for bit.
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
            double rw = reference.W, rx = reference.X, ry = reference.Y, rz = reference.Z;
            double lw = local.W, lx = local.X, ly = local.Y, lz = local.Z;
            // q = reference.Conjugate() * local (Hamilton product, conjugate's vector part negated).
            double cx = -rx, cy = -ry, cz = -rz;
            double qw = rw * lw - cx * lx - cy * ly - cz * lz;
            double qx = rw * lx + cx * lw + cy * lz - cz * ly;
            double qy = rw * ly - cx * lz + cy * lw + cz * lx;
            double qz = rw * lz + cx * ly - cy * lx + cz * lw;
            // v = q.Log(), the shortest rotation's vector: q's vector part times k (2 for a tiny angle, where 2 * x = x * 2).
            if (qw < 0) { qw = -qw; qx = -qx; qy = -qy; qz = -qz; }
            double s = System.Math.Sqrt(qx * qx + qy * qy + qz * qz);
            double k = s < 1e-12 ? 2 : 2 * System.Math.Atan2(s, qw) / s;
            // u = v + offset in radians; e = Quat.Exp(u).
            double ux = qx * k + offsetX * DegToRad, uy = qy * k + offsetY * DegToRad, uz = qz * k + offsetZ * DegToRad;
            double angle = System.Math.Sqrt(ux * ux + uy * uy + uz * uz);
            if (angle < 1e-12) return Styled(reference, local, Quat.Exp(new Vec3(ux, uy, uz)));
            double sinOver = System.Math.Sin(0.5 * angle) / angle, ew = System.Math.Cos(0.5 * angle);
            double ex = ux * sinOver, ey = uy * sinOver, ez = uz * sinOver;
            // styled = reference * e, kept in the input's hemisphere so interpolation downstream takes the short way.
            double w = rw * ew - rx * ex - ry * ey - rz * ez;
            double x = rw * ex + rx * ew + ry * ez - rz * ey;
            double y = rw * ey - rx * ez + ry * ew + rz * ex;
            double z = rw * ez + rx * ey - ry * ex + rz * ew;
            return w * lw + x * lx + y * ly + z * lz < 0 ? new Quat(-w, -x, -y, -z) : new Quat(w, x, y, z);
        }

        // The end of Apply on the members, for the rare tiny-angle exponential.
        static Quat Styled(in Quat reference, in Quat local, Quat e)
        {
            Quat styled = reference * e;
            return Quat.Dot(styled, local) < 0 ? styled.Negated() : styled;
        }
    }
}

using System;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// Analytic two-bone IK (law of cosines), in the manner of Unity Animation Rigging's TwoBoneIK: bend the mid
    /// joint about its own hinge to get the right reach, swing the root so the tip points at the target, then
    /// twist the chain about the root-target line toward the pole hint. Static, allocation-free, no branches that
    /// throw: degenerate input returns the input pose.
    /// </summary>
    /// <remarks>
    /// Bone lengths are whatever the input positions say; only rotations change, so they never stretch.
    /// Bending about the current hinge (rather than placing the knee and aiming each bone) keeps a hinge joint's
    /// rotation a pure hinge, so a knee does not pick up sideways twist from the solve.
    /// </remarks>
    internal static class TwoBoneIk
    {
        // Relative tolerance below which a direction is treated as undefined (a straight limb, a target on the root).
        const double Degenerate = 1e-9;

        /// <summary>Solves one chain. See <see cref="TwoBoneIkInput"/> for the parameters.</summary>
        /// <remarks>
        /// It runs per leg per frame, so the <see cref="Vec3"/>/<see cref="Quat"/> operations of its common path (the
        /// products, rotations, crosses and normalisations) are written out on doubles, each in the order its member
        /// computes it: the same bits as composing the members, without the struct calls and temporaries Mono's JIT
        /// (Unity's) does not inline. The rare branches (straight limb, opposite directions) call the members.
        /// <c>TwoBoneIkTests</c> checks it against the member composition bit for bit.
        /// </remarks>
        public static void Solve(in TwoBoneIkInput input, out TwoBoneIkResult result)
        {
            double ax = input.RootPosition.X, ay = input.RootPosition.Y, az = input.RootPosition.Z;
            double abx = input.MidPosition.X - ax, aby = input.MidPosition.Y - ay, abz = input.MidPosition.Z - az;
            double bcx = input.TipPosition.X - input.MidPosition.X, bcy = input.TipPosition.Y - input.MidPosition.Y, bcz = input.TipPosition.Z - input.MidPosition.Z;
            double l1 = Math.Sqrt(abx * abx + aby * aby + abz * abz), l2 = Math.Sqrt(bcx * bcx + bcy * bcy + bcz * bcz);
            double weight = input.Weight > 1.0 ? 1.0 : input.Weight; // Math.Min(1, weight), NaN kept
            double tx = input.Target.X, ty = input.Target.Y, tz = input.Target.Z;
            if (!(weight > 0) || !(l1 > 0) || !(l2 > 0) || !(Finite(tx) && Finite(ty) && Finite(tz)))
            {
                Unchanged(input, out result);
                return;
            }
            double reach = l1 + l2;

            double ttx = tx - ax, tty = ty - ay, ttz = tz - az;
            double distance = Math.Sqrt(ttx * ttx + tty * tty + ttz * ttz);
            double dx, dy, dz;
            if (distance > Degenerate * reach) { dx = ttx / distance; dy = tty / distance; dz = ttz / distance; }
            else
            {
                Vec3 fallback = Fallback(input.TipPosition - input.RootPosition, new Vec3(abx, aby, abz));
                dx = fallback.X; dy = fallback.Y; dz = fallback.Z;
            }
            double solved = SoftDistance(distance, l1, l2, input.SoftFraction);

            // 1. Bend: turn the mid joint about its hinge from its interior angle to the law-of-cosines angle.
            double cos0 = Clamp(-(abx * bcx + aby * bcy + abz * bcz) / (l1 * l2));
            double cos1 = Clamp((l1 * l1 + l2 * l2 - solved * solved) / (2 * l1 * l2));
            double hx = aby * bcz - abz * bcy, hy = abz * bcx - abx * bcz, hz = abx * bcy - aby * bcx;
            double hingeLength = Math.Sqrt(hx * hx + hy * hy + hz * hz);
            if (hingeLength <= Degenerate * l1 * l2)
            {
                Vec3 h = StraightHinge(input, new Vec3(abx, aby, abz), l1);
                hx = h.X; hy = h.Y; hz = h.Z;
                hingeLength = h.Length;
            }
            // RotationBetweenAngles about the unit hinge, by half-angle identities: three square roots, no trig.
            double sin0 = Math.Sqrt(NonNegative(1 - cos0 * cos0)), sin1 = Math.Sqrt(NonNegative(1 - cos1 * cos1));
            double cosPhi = cos0 * cos1 + sin0 * sin1;
            double sinPhi = sin0 * cos1 - cos0 * sin1;
            double halfCos = Math.Sqrt(NonNegative(0.5 * (1 + cosPhi)));
            double halfSin = Math.Sqrt(NonNegative(0.5 * (1 - cosPhi)));
            if (sinPhi < 0) halfSin = -halfSin;
            double bw = halfCos, bx = hx / hingeLength * halfSin, by = hy / hingeLength * halfSin, bz = hz / hingeLength * halfSin;
            // ac1 = ab + bend.Rotate(bc)
            double rx = 2 * (by * bcz - bz * bcy), ry = 2 * (bz * bcx - bx * bcz), rz = 2 * (bx * bcy - by * bcx);
            double acx = abx + (bcx + bw * rx + (by * rz - bz * ry));
            double acy = aby + (bcy + bw * ry + (bz * rx - bx * rz));
            double acz = abz + (bcz + bw * rz + (bx * ry - by * rx));

            // 2. Swing: rotate the whole chain about the root so the tip lies on the line to the target. The bent
            // chain's reach is the solved distance by construction, which saves normalising it.
            double fx, fy, fz;
            if (solved > 0) { fx = acx / solved; fy = acy / solved; fz = acz / solved; }
            else
            {
                Vec3 f = new Vec3(acx, acy, acz).Normalized();
                fx = f.X; fy = f.Y; fz = f.Z;
            }
            double sw, sx, sy, sz;
            double fd = fx * dx + fy * dy + fz * dz;
            if (fd < -1 + 1e-12)
            {
                Quat opposite = Quat.FromToUnit(new Vec3(fx, fy, fz), new Vec3(dx, dy, dz));
                sw = opposite.W; sx = opposite.X; sy = opposite.Y; sz = opposite.Z;
            }
            else
            {
                // Quat.FromToUnit: (1 + d, from x to), normalised.
                double qw = 1 + fd, qx = fy * dz - fz * dy, qy = fz * dx - fx * dz, qz = fx * dy - fy * dx;
                double n = Math.Sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
                if (n > 1e-300) { sw = qw / n; sx = qx / n; sy = qy / n; sz = qz / n; }
                else { sw = 1; sx = 0; sy = 0; sz = 0; }
            }

            // 3. Twist about the root-target line so the knee points at the pole hint: hipDelta = twist * swing.
            double pw = sw, px = sx, py = sy, pz = sz;
            if (input.PoleWeight > 0)
            {
                rx = 2 * (sy * abz - sz * aby); ry = 2 * (sz * abx - sx * abz); rz = 2 * (sx * aby - sy * abx);
                Quat t = Twist(abx + sw * rx + (sy * rz - sz * ry), aby + sw * ry + (sz * rx - sx * rz), abz + sw * rz + (sx * ry - sy * rx),
                    input.PoleHint.X - ax, input.PoleHint.Y - ay, input.PoleHint.Z - az, dx, dy, dz, input.PoleWeight > 1.0 ? 1.0 : input.PoleWeight);
                pw = t.W * sw - t.X * sx - t.Y * sy - t.Z * sz;
                px = t.W * sx + t.X * sw + t.Y * sz - t.Z * sy;
                py = t.W * sy - t.X * sz + t.Y * sw + t.Z * sx;
                pz = t.W * sz + t.X * sy - t.Y * sx + t.Z * sw;
            }
            // kneeDelta = hipDelta * bend
            double kw = pw * bw - px * bx - py * by - pz * bz;
            double kx = pw * bx + px * bw + py * bz - pz * by;
            double ky = pw * by - px * bz + py * bw + pz * bx;
            double kz = pw * bz + px * by - py * bx + pz * bw;
            if (weight < 1)
            {
                // Blending the changes from identity (normalised lerp) keeps weight 0 exact and costs no trig;
                // the weights come from smooth contact ramps, so nlerp's uneven speed is not visible.
                Quat hip = Nlerp(pw, px, py, pz, weight), knee = Nlerp(kw, kx, ky, kz, weight);
                pw = hip.W; px = hip.X; py = hip.Y; pz = hip.Z;
                kw = knee.W; kx = knee.X; ky = knee.Y; kz = knee.Z;
            }

            // Positions follow from the rotation changes applied to the input bone vectors, so lengths are exact.
            // mid = a + hipDelta.Rotate(ab); tip = mid + kneeDelta.Rotate(bc).
            rx = 2 * (py * abz - pz * aby); ry = 2 * (pz * abx - px * abz); rz = 2 * (px * aby - py * abx);
            double mx = ax + (abx + pw * rx + (py * rz - pz * ry));
            double my = ay + (aby + pw * ry + (pz * rx - px * rz));
            double mz = az + (abz + pw * rz + (px * ry - py * rx));
            rx = 2 * (ky * bcz - kz * bcy); ry = 2 * (kz * bcx - kx * bcz); rz = 2 * (kx * bcy - ky * bcx);
            double ex = mx + (bcx + kw * rx + (ky * rz - kz * ry));
            double ey = my + (bcy + kw * ry + (kz * rx - kx * rz));
            double ez = mz + (bcz + kw * rz + (kx * ry - ky * rx));
            if (!(Finite(mx) && Finite(my) && Finite(mz) && Finite(ex) && Finite(ey) && Finite(ez)))
            {
                Unchanged(input, out result);
                return;
            }
            Quat r = input.RootRotation, m = input.MidRotation;
            result.RootRotation = new Quat(
                pw * r.W - px * r.X - py * r.Y - pz * r.Z,
                pw * r.X + px * r.W + py * r.Z - pz * r.Y,
                pw * r.Y - px * r.Z + py * r.W + pz * r.X,
                pw * r.Z + px * r.Y - py * r.X + pz * r.W);
            result.MidRotation = new Quat(
                kw * m.W - kx * m.X - ky * m.Y - kz * m.Z,
                kw * m.X + kx * m.W + ky * m.Z - kz * m.Y,
                kw * m.Y - kx * m.Z + ky * m.W + kz * m.X,
                kw * m.Z + kx * m.Y - ky * m.X + kz * m.W);
            result.MidPosition = new Vec3(mx, my, mz);
            result.TipPosition = new Vec3(ex, ey, ez);
        }

        /// <summary>
        /// The root-to-tip distance the solver aims for when the target is <paramref name="distance"/> away: the
        /// distance itself inside the reachable range, clamped to it outside, and within
        /// <paramref name="softFraction"/> of full reach eased exponentially toward full reach so it is never reached
        /// (the "soft IK" trick): its slope is continuous, so the knee angle has no kink as the target crosses.
        /// </summary>
        public static double SoftDistance(double distance, double upperLength, double lowerLength, double softFraction)
        {
            double reach = upperLength + lowerLength;
            double shortest = Math.Abs(upperLength - lowerLength);
            double soft = softFraction > 0 ? Math.Min(softFraction, 1.0) * reach : 0;
            double start = reach - soft;
            double d = distance;
            if (soft > 0 && d > start) d = reach - soft * Math.Exp(-(d - start) / soft);
            else if (d > reach) d = reach;
            return d < shortest ? shortest : d;
        }

        static void Unchanged(in TwoBoneIkInput input, out TwoBoneIkResult result)
        {
            result.RootRotation = input.RootRotation;
            result.MidRotation = input.MidRotation;
            result.MidPosition = input.MidPosition;
            result.TipPosition = input.TipPosition;
        }

        static double Clamp(double cos) => cos < -1 ? -1 : cos > 1 ? 1 : cos;

        static Vec3 Fallback(Vec3 preferred, Vec3 other)
        {
            double n = preferred.Length;
            return n > 0 ? preferred / n : other.Normalized();
        }

        // A straight limb has no hinge of its own. Bending about pole x bone moves the mid joint toward the pole
        // once the swing has put the tip back on the target line; without a pole any perpendicular will do.
        static Vec3 StraightHinge(in TwoBoneIkInput input, Vec3 ab, double l1)
        {
            if (input.PoleWeight > 0)
            {
                Vec3 h = Vec3.Cross(input.PoleHint - input.RootPosition, ab);
                if (h.Length > Degenerate * l1 * l1) return h;
            }
            Vec3 any = Vec3.Cross(ab, Vec3.Up);
            return any.Length > Degenerate * l1 ? any : Vec3.Cross(ab, Vec3.UnitX);
        }

        // Math.Max(0, v) for the square roots' arguments: NaN stays NaN (they are never -0).
        static double NonNegative(double v) => v < 0 ? 0 : v;

        // Double.IsFinite, which netstandard2.1's Mono profile lacks as an intrinsic: inf - inf and NaN - NaN are NaN.
        static bool Finite(double v) => v - v == 0;

        // Normalised lerp from the identity to q (taken in q's hemisphere), t in [0, 1].
        static Quat Nlerp(double w, double x, double y, double z, double t)
        {
            if (w < 0) { w = -w; x = -x; y = -y; z = -z; }
            return new Quat(1 - t + t * w, t * x, t * y, t * z).Normalized();
        }

        // Rotation about unit axis dir taking the mid joint's offset to the pole's side, both seen in the plane
        // normal to dir; identity when either is (nearly) on the axis, e.g. a fully extended chain.
        static Quat Twist(double midX, double midY, double midZ, double poleX, double poleY, double poleZ,
            double dirX, double dirY, double dirZ, double poleWeight)
        {
            double md = midX * dirX + midY * dirY + midZ * dirZ, pd = poleX * dirX + poleY * dirY + poleZ * dirZ;
            double mx = midX - dirX * md, my = midY - dirY * md, mz = midZ - dirZ * md;
            double px = poleX - dirX * pd, py = poleY - dirY * pd, pz = poleZ - dirZ * pd;
            double mm = mx * mx + my * my + mz * mz, pp = px * px + py * py + pz * pz;
            const double degenerateSq = Degenerate * Degenerate;
            if (!(mm > degenerateSq * (midX * midX + midY * midY + midZ * midZ)) || !(pp > degenerateSq * (poleX * poleX + poleY * poleY + poleZ * poleZ)))
                return Quat.Identity;
            double inverse = 1 / Math.Sqrt(mm * pp);
            double cos = (mx * px + my * py + mz * pz) * inverse;
            double sin = ((my * pz - mz * py) * dirX + (mz * px - mx * pz) * dirY + (mx * py - my * px) * dirZ) * inverse;
            if (poleWeight >= 1 && cos > -1 + 1e-12)
            {
                double w = 1 + cos, x = dirX * sin, y = dirY * sin, z = dirZ * sin;
                double n = Math.Sqrt(w * w + x * x + y * y + z * z);
                return n > 1e-300 ? new Quat(w / n, x / n, y / n, z / n) : Quat.Identity;
            }
            return Quat.FromAxisAngle(new Vec3(dirX, dirY, dirZ), poleWeight * Math.Atan2(sin, cos));
        }
    }
}

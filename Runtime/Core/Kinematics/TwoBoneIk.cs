using System;
using System.Runtime.CompilerServices;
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
        public static void Solve(in TwoBoneIkInput input, out TwoBoneIkResult result)
        {
            Vec3 root = input.RootPosition, mid = input.MidPosition, tip = input.TipPosition;
            double abx = mid.X - root.X, aby = mid.Y - root.Y, abz = mid.Z - root.Z;
            double bcx = tip.X - mid.X, bcy = tip.Y - mid.Y, bcz = tip.Z - mid.Z;
            Solve(input.RootPosition, input.MidPosition, input.TipPosition, input.RootRotation, input.MidRotation, input.Target,
                input.PoleHint.X, input.PoleHint.Y, input.PoleHint.Z, input.PoleWeight, input.Weight, input.SoftFraction,
                Math.Sqrt(abx * abx + aby * aby + abz * abz), Math.Sqrt(bcx * bcx + bcy * bcy + bcz * bcz),
                out result.RootRotation, out result.MidRotation, out result.MidPosition, out result.TipPosition);
        }

        /// <summary>
        /// <see cref="Solve(in TwoBoneIkInput, out TwoBoneIkResult)"/> on the caller's own fields (the foot plant passes
        /// its leg's), writing the four results where the caller keeps them; the outputs must not alias the inputs.
        /// <paramref name="l1"/> and <paramref name="l2"/> are |mid - root| and |tip - mid| as the caller has them already
        /// (the foot plant needs the leg's length for its pole), two square roots fewer per leg.
        /// </summary>
        /// <remarks>
        /// It runs per leg per frame, so the <see cref="Vec3"/>/<see cref="Quat"/> operations of its common path (the
        /// products, rotations, crosses and normalisations) are written out on doubles, without the struct calls, copies
        /// and zeroed struct locals Mono's JIT (Unity's) does not optimise away, and with eight square roots instead of
        /// the member form's eleven (the bend's sine from the hinge's length, the bend by one half-angle normalisation,
        /// swing and twist normalised once as their product). The rare branches (straight limb, opposite directions, a
        /// partial twist) call the members and park their struct in an output not yet written, for the same reason.
        /// <c>SolverReferenceTests</c> checks it against the member form (to 1e-7: the member form's sqrt(1 - cos^2) near a straight knee).
        /// </remarks>
        internal static void Solve(in Vec3 root, in Vec3 mid, in Vec3 tip, in Quat rootRotation, in Quat midRotation, in Vec3 target,
            double poleX, double poleY, double poleZ, double poleWeight, double weight, double softFraction, double l1, double l2,
            out Quat newRootRotation, out Quat newMidRotation, out Vec3 newMid, out Vec3 newTip)
        {
            double ax = root.X, ay = root.Y, az = root.Z;
            double abx = mid.X - ax, aby = mid.Y - ay, abz = mid.Z - az;
            double bcx = tip.X - mid.X, bcy = tip.Y - mid.Y, bcz = tip.Z - mid.Z;
            if (weight > 1.0) weight = 1.0; // Math.Min(1, weight), NaN kept
            double tx = target.X, ty = target.Y, tz = target.Z;
            if (!(weight > 0) || !(l1 > 0) || !(l2 > 0) || !(Finite(tx) && Finite(ty) && Finite(tz)))
            {
                newRootRotation = rootRotation; newMidRotation = midRotation; newMid = mid; newTip = tip;
                return;
            }
            double reach = l1 + l2;

            double ttx = tx - ax, tty = ty - ay, ttz = tz - az;
            double distance = Math.Sqrt(ttx * ttx + tty * tty + ttz * ttz);
            double dx, dy, dz;
            if (distance > Degenerate * reach) { double inverse = 1 / distance; dx = ttx * inverse; dy = tty * inverse; dz = ttz * inverse; }
            else
            {
                newTip = Fallback(tip - root, new Vec3(abx, aby, abz));
                dx = newTip.X; dy = newTip.Y; dz = newTip.Z;
            }
            double solved = SoftDistance(distance, l1, l2, softFraction);

            // 1. Bend: turn the mid joint about its hinge from its interior angle to the law-of-cosines angle.
            // One reciprocal of l1 l2 for the interior angle's cosine and sine. The solved angle's cosine keeps its
            // division: at full reach it is then -1 exactly, and the leg ends straight with no twist left to blend.
            double l1l2 = l1 * l2, inverseL1L2 = 1 / l1l2;
            double cos0 = Clamp(-(abx * bcx + aby * bcy + abz * bcz) * inverseL1L2);
            double cos1 = Clamp((l1 * l1 + l2 * l2 - solved * solved) / (2 * l1l2));
            double hx = aby * bcz - abz * bcy, hy = abz * bcx - abx * bcz, hz = abx * bcy - aby * bcx;
            double hingeLength = Math.Sqrt(hx * hx + hy * hy + hz * hz);
            // |ab x bc| = l1 l2 sin(interior angle): the sine without a square root of its own.
            double sin0 = hingeLength * inverseL1L2;
            if (sin0 > 1) sin0 = 1;
            if (hingeLength <= Degenerate * l1l2)
            {
                newMid = StraightHinge(poleWeight, poleX - ax, poleY - ay, poleZ - az, new Vec3(abx, aby, abz), l1);
                hx = newMid.X; hy = newMid.Y; hz = newMid.Z;
                hingeLength = Math.Sqrt(hx * hx + hy * hy + hz * hz);
                // A cross product of rounding-sized length says nothing of the angle: the member form's sine, which
                // agrees with the cosine, so a straight limb folding onto its root still turns the half circle.
                sin0 = Math.Sqrt(NonNegative(1 - cos0 * cos0));
            }
            // Quat about the unit hinge by phi = interior angle - solved angle: (1 + cos phi, sin phi * axis) normalised,
            // which is (cos phi/2, sin phi/2 * axis) with one square root and no trig (Mono's square root goes through
            // x87 and memory, so each one counts); its norm is 0 only at phi = pi exactly, a half turn. The bent chain
            // rotates bc by the unnormalised quaternion divided by its squared norm, so the square root is off the
            // dependency chain the swing and twist wait on: only the knee's final rotation needs it.
            double sin1 = Math.Sqrt(NonNegative(1 - cos1 * cos1));
            BendAngle(cos0, cos1, sin0, sin1, out double cw, out double sinPhi, out double bnSq);
            double us, inverseBnSq, bw, bs;
            if (bnSq > 1e-300)
            {
                inverseBnSq = 1 / bnSq; us = sinPhi / hingeLength;
                double inverse = 1 / Math.Sqrt(bnSq);
                bw = cw * inverse; bs = us * inverse;
            }
            else { cw = 0; us = 1 / hingeLength; inverseBnSq = 1; bw = 0; bs = us; }
            Bend(cw, us, inverseBnSq, hx, hy, hz, abx, aby, abz, bcx, bcy, bcz, out double acx, out double acy, out double acz);
            double bx = hx * bs, by = hy * bs, bz = hz * bs;

            // 2. Swing: rotate the whole chain about the root so the tip lies on the line to the target. The bent
            // chain's reach is the solved distance by construction, which saves normalising it: the swing stays
            // unnormalised, (|ac| + ac.d, ac x d) = solved (1 + f.d, f x d) for f = ac / solved; the twist below only
            // needs directions, and hipDelta is normalised once.
            double sw, sx, sy, sz;
            double acd = acx * dx + acy * dy + acz * dz;
            if (solved > 0 && acd >= (-1 + 1e-12) * solved) { sw = solved + acd; sx = acy * dz - acz * dy; sy = acz * dx - acx * dz; sz = acx * dy - acy * dx; }
            else
            {
                // Opposite directions (a half turn about any normal) or a zero solved distance: the member form.
                newTip = solved > 0 ? new Vec3(acx / solved, acy / solved, acz / solved) : new Vec3(acx, acy, acz).Normalized();
                newRootRotation = Quat.FromToUnit(newTip, new Vec3(dx, dy, dz));
                sw = newRootRotation.W; sx = newRootRotation.X; sy = newRootRotation.Y; sz = newRootRotation.Z;
            }

            // 3. Twist about the root-target line so the knee points at the pole hint: hipDelta = twist * swing, the
            // twist turning the mid joint's offset (swing.Rotate(ab)) to the pole's side, both seen in the plane
            // normal to dir; identity when either is (nearly) on the axis, e.g. a fully extended chain.
            double pw = sw, px = sx, py = sy, pz = sz;
            if (poleWeight > 0)
            {
                PoleSides(sw, sx, sy, sz, abx, aby, abz, poleX - ax, poleY - ay, poleZ - az, dx, dy, dz,
                    out double mx, out double my, out double mz, out double qx, out double qy, out double qz,
                    out double mm, out double qq, out double mmLimit, out double qqLimit);
                double tw = 1, twx = 0, twy = 0, twz = 0;
                if (mm > mmLimit && qq > qqLimit)
                {
                    // |m||q| cos and |m||q| sin of the twist angle; the twist is (|m||q| + cos, dir * sin), unnormalised.
                    TwistAngle(mx, my, mz, qx, qy, qz, mm, qq, dx, dy, dz, out double scale, out double cos, out double sin);
                    double weightOfPole = poleWeight > 1.0 ? 1.0 : poleWeight;
                    if (weightOfPole >= 1 && cos > (-1 + 1e-12) * scale) { tw = scale + cos; twx = dx * sin; twy = dy * sin; twz = dz * sin; }
                    else
                    {
                        newMidRotation = Quat.FromAxisAngle(new Vec3(dx, dy, dz), weightOfPole * Math.Atan2(sin, cos));
                        tw = newMidRotation.W; twx = newMidRotation.X; twy = newMidRotation.Y; twz = newMidRotation.Z;
                    }
                }
                Product(tw, twx, twy, twz, sw, sx, sy, sz, out pw, out px, out py, out pz);
            }
            // hipDelta stays unnormalised through the placement below, which divides by its squared norm (kneeDelta =
            // hipDelta * bend has the same norm, the bend being unit); only the output rotations wait for the square root.
            double pnSq = pw * pw + px * px + py * py + pz * pz;
            if (!(pnSq > 1e-300)) { pw = 1; px = 0; py = 0; pz = 0; pnSq = 1; }
            // kneeDelta = hipDelta * bend
            Product(pw, px, py, pz, bw, bx, by, bz, out double kw, out double kx, out double ky, out double kz);
            double placeScale, outputScale;
            if (weight >= 1) { placeScale = 1 / pnSq; outputScale = 1 / Math.Sqrt(pnSq); }
            else
            {
                double inverse = 1 / Math.Sqrt(pnSq);
                pw *= inverse; px *= inverse; py *= inverse; pz *= inverse;
                kw *= inverse; kx *= inverse; ky *= inverse; kz *= inverse;
                placeScale = 1; outputScale = 1;
                // Blending the changes from identity (normalised lerp) keeps weight 0 exact and costs no trig;
                // the weights come from smooth contact ramps, so nlerp's uneven speed is not visible. Each is
                // new Quat(1 - t + t w, t x, t y, t z).Normalized() taken in q's hemisphere, written out on doubles in
                // Quat.Normalized's order: a blend weight below 1 is most frames of a release, and on Mono the member
                // form cost two calls and two struct returns per rotation.
                if (pw < 0) { pw = -pw; px = -px; py = -py; pz = -pz; }
                pw = 1 - weight + weight * pw; px = weight * px; py = weight * py; pz = weight * pz;
                double n = Math.Sqrt(pw * pw + px * px + py * py + pz * pz);
                if (n > 1e-300) { pw /= n; px /= n; py /= n; pz /= n; }
                else { pw = 1; px = 0; py = 0; pz = 0; }
                if (kw < 0) { kw = -kw; kx = -kx; ky = -ky; kz = -kz; }
                kw = 1 - weight + weight * kw; kx = weight * kx; ky = weight * ky; kz = weight * kz;
                n = Math.Sqrt(kw * kw + kx * kx + ky * ky + kz * kz);
                if (n > 1e-300) { kw /= n; kx /= n; ky /= n; kz /= n; }
                else { kw = 1; kx = 0; ky = 0; kz = 0; }
            }

            // Positions follow from the rotation changes applied to the input bone vectors, so lengths are exact.
            // mid = a + hipDelta.Rotate(ab); tip = mid + kneeDelta.Rotate(bc).
            Place(ax, ay, az, abx, aby, abz, bcx, bcy, bcz, pw, px, py, pz, kw, kx, ky, kz, placeScale,
                out double jx, out double jy, out double jz, out double ex, out double ey, out double ez);
            if (!(Finite(jx) && Finite(jy) && Finite(jz) && Finite(ex) && Finite(ey) && Finite(ez)))
            {
                newRootRotation = rootRotation; newMidRotation = midRotation; newMid = mid; newTip = tip;
                return;
            }
            pw *= outputScale; px *= outputScale; py *= outputScale; pz *= outputScale;
            kw *= outputScale; kx *= outputScale; ky *= outputScale; kz *= outputScale;
            newRootRotation = new Quat(
                pw * rootRotation.W - px * rootRotation.X - py * rootRotation.Y - pz * rootRotation.Z,
                pw * rootRotation.X + px * rootRotation.W + py * rootRotation.Z - pz * rootRotation.Y,
                pw * rootRotation.Y - px * rootRotation.Z + py * rootRotation.W + pz * rootRotation.X,
                pw * rootRotation.Z + px * rootRotation.Y - py * rootRotation.X + pz * rootRotation.W);
            newMidRotation = new Quat(
                kw * midRotation.W - kx * midRotation.X - ky * midRotation.Y - kz * midRotation.Z,
                kw * midRotation.X + kx * midRotation.W + ky * midRotation.Z - kz * midRotation.Y,
                kw * midRotation.Y - kx * midRotation.Z + ky * midRotation.W + kz * midRotation.X,
                kw * midRotation.Z + kx * midRotation.Y - ky * midRotation.X + kz * midRotation.W);
            newMid = new Vec3(jx, jy, jz);
            newTip = new Vec3(ex, ey, ez);
        }

        // The solver's branch-free stretches, each one basic block. Mono's JIT (Unity's) keeps a method's double locals
        // in memory once the method has a branch, and every use of one is a store and a load on the dependency chain;
        // inlined from a method without branches they stay in registers (a chain of 8 multiply-adds behind one branch:
        // 40 ns against 20 ns). Each writes its outputs once, at its end. CoreCLR inlines them as the code they replace.

        // cos phi = cos0 cos1 + sin0 sin1 and sin phi = sin0 cos1 - cos0 sin1; the bend is (1 + cos phi, sin phi * axis)
        // over its norm, whose square is bnSq.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void BendAngle(double cos0, double cos1, double sin0, double sin1, out double cw, out double sinPhi, out double bnSq)
        {
            double cosPhi = cos0 * cos1 + sin0 * sin1;
            double s = sin0 * cos1 - cos0 * sin1;
            double w = 1 + cosPhi;
            cw = w;
            sinPhi = s;
            bnSq = w * w + s * s;
        }

        // ac1 = ab + bend.Rotate(bc) for the unnormalised bend (w, h * us) of squared norm 1 / inverseNormSq:
        // v + w t + u x t with t = 2 (u x v) / |q|^2, Quat.Rotate's form of q v q* / |q|^2.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Bend(double w, double us, double inverseNormSq, double hx, double hy, double hz, double abx, double aby, double abz,
            double bcx, double bcy, double bcz, out double acx, out double acy, out double acz)
        {
            double x = hx * us, y = hy * us, z = hz * us, twice = 2 * inverseNormSq;
            double rx = twice * (y * bcz - z * bcy), ry = twice * (z * bcx - x * bcz), rz = twice * (x * bcy - y * bcx);
            double cx = abx + (bcx + w * rx + (y * rz - z * ry));
            double cy = aby + (bcy + w * ry + (z * rx - x * rz));
            double cz = abz + (bcz + w * rz + (x * ry - y * rx));
            acx = cx; acy = cy; acz = cz;
        }

        // The mid joint's offset o = s ab s* (|s|^2 times the swung ab: s is not unit) and the pole hint, each less its
        // part along dir (m, q), their squared lengths and the squared lengths below which each is on the axis.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void PoleSides(double sw, double sx, double sy, double sz, double abx, double aby, double abz,
            double hintX, double hintY, double hintZ, double dx, double dy, double dz,
            out double mx, out double my, out double mz, out double qx, out double qy, out double qz,
            out double mm, out double qq, out double mmLimit, out double qqLimit)
        {
            double su = sx * abx + sy * aby + sz * abz, ss = sw * sw - (sx * sx + sy * sy + sz * sz);
            double ox = ss * abx + 2 * (su * sx + sw * (sy * abz - sz * aby));
            double oy = ss * aby + 2 * (su * sy + sw * (sz * abx - sx * abz));
            double oz = ss * abz + 2 * (su * sz + sw * (sx * aby - sy * abx));
            double md = ox * dx + oy * dy + oz * dz, hd = hintX * dx + hintY * dy + hintZ * dz;
            double x = ox - dx * md, y = oy - dy * md, z = oz - dz * md;
            double u = hintX - dx * hd, v = hintY - dy * hd, w = hintZ - dz * hd;
            const double degenerateSq = Degenerate * Degenerate;
            mm = x * x + y * y + z * z;
            qq = u * u + v * v + w * w;
            mmLimit = degenerateSq * (ox * ox + oy * oy + oz * oz);
            qqLimit = degenerateSq * (hintX * hintX + hintY * hintY + hintZ * hintZ);
            mx = x; my = y; mz = z;
            qx = u; qy = v; qz = w;
        }

        // |m||q|, and |m||q| times the cosine and the sine of the angle from m to q about dir.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void TwistAngle(double mx, double my, double mz, double qx, double qy, double qz, double mm, double qq,
            double dx, double dy, double dz, out double scale, out double cos, out double sin)
        {
            scale = Math.Sqrt(mm * qq);
            cos = mx * qx + my * qy + mz * qz;
            sin = (my * qz - mz * qy) * dx + (mz * qx - mx * qz) * dy + (mx * qy - my * qx) * dz;
        }

        // Hamilton product a * b, in Quat's operator order.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Product(double aw, double ax, double ay, double az, double bw, double bx, double by, double bz,
            out double w, out double x, out double y, out double z)
        {
            double pw = aw * bw - ax * bx - ay * by - az * bz;
            double px = aw * bx + ax * bw + ay * bz - az * by;
            double py = aw * by - ax * bz + ay * bw + az * bx;
            double pz = aw * bz + ax * by - ay * bx + az * bw;
            w = pw; x = px; y = py; z = pz;
        }

        // mid = a + hipDelta.Rotate(ab); tip = mid + kneeDelta.Rotate(bc) (Quat.Rotate's order), for rotations of
        // squared norm 1 / inverseNormSq: v + w t + u x t with t = 2 (u x v) / |q|^2.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Place(double ax, double ay, double az, double abx, double aby, double abz, double bcx, double bcy, double bcz,
            double pw, double px, double py, double pz, double kw, double kx, double ky, double kz, double inverseNormSq,
            out double jx, out double jy, out double jz, out double ex, out double ey, out double ez)
        {
            double twice = 2 * inverseNormSq;
            double rx = twice * (py * abz - pz * aby), ry = twice * (pz * abx - px * abz), rz = twice * (px * aby - py * abx);
            double x = ax + (abx + pw * rx + (py * rz - pz * ry));
            double y = ay + (aby + pw * ry + (pz * rx - px * rz));
            double z = az + (abz + pw * rz + (px * ry - py * rx));
            rx = twice * (ky * bcz - kz * bcy); ry = twice * (kz * bcx - kx * bcz); rz = twice * (kx * bcy - ky * bcx);
            ex = x + (bcx + kw * rx + (ky * rz - kz * ry));
            ey = y + (bcy + kw * ry + (kz * rx - kx * rz));
            ez = z + (bcz + kw * rz + (kx * ry - ky * rx));
            jx = x; jy = y; jz = z;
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
            // softFraction < 1 ? softFraction : 1 is Math.Min here (softFraction > 0, so not NaN): a call on Mono, per leg per frame.
            double soft = softFraction > 0 ? (softFraction < 1.0 ? softFraction : 1.0) * reach : 0;
            double start = reach - soft;
            double d = distance;
            if (soft > 0 && d > start) d = reach - soft * Math.Exp(-(d - start) / soft);
            else if (d > reach) d = reach;
            return d < shortest ? shortest : d;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)] // over Mono's 20-byte inlining limit
        static double Clamp(double cos) => cos < -1 ? -1 : cos > 1 ? 1 : cos;

        static Vec3 Fallback(Vec3 preferred, Vec3 other)
        {
            double n = preferred.Length;
            return n > 0 ? preferred / n : other.Normalized();
        }

        // A straight limb has no hinge of its own. Bending about pole x bone moves the mid joint toward the pole
        // once the swing has put the tip back on the target line; without a pole any perpendicular will do.
        static Vec3 StraightHinge(double poleWeight, double poleX, double poleY, double poleZ, Vec3 ab, double l1)
        {
            if (poleWeight > 0)
            {
                Vec3 h = Vec3.Cross(new Vec3(poleX, poleY, poleZ), ab);
                if (h.Length > Degenerate * l1 * l1) return h;
            }
            Vec3 any = Vec3.Cross(ab, Vec3.Up);
            return any.Length > Degenerate * l1 ? any : Vec3.Cross(ab, Vec3.UnitX);
        }

        // Math.Max(0, v) for the square roots' arguments: NaN stays NaN (they are never -0).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double NonNegative(double v) => v < 0 ? 0 : v;

        // Double.IsFinite, which netstandard2.1's Mono profile lacks as an intrinsic: inf - inf and NaN - NaN are NaN.
        static bool Finite(double v) => v - v == 0;

    }
}

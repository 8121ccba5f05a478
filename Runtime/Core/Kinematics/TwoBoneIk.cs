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
    internal static partial class TwoBoneIk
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
        /// It runs per leg per frame, so the <see cref="Vec3"/>/<see cref="Quat"/> operations are written out on doubles,
        /// without the struct calls, copies and zeroed struct locals Mono's JIT (Unity's) does not optimise away, and with
        /// eight square roots instead of the member form's eleven (the bend's sine from the hinge's length, the bend by
        /// one half-angle normalisation, swing and twist normalised once as their product).
        /// The common path (a bent limb, a target inside the reach or in its soft zone, a full pole, the rotation changes
        /// in their own hemisphere: nearly every frame of a walk) runs as branch-free stretches and one test: Mono keeps
        /// a method's doubles in memory once it branches, so each branch the general path takes on the way (clamps, the
        /// degenerate cases) cost stores and loads. The test is split in a few parts, each ending a stretch: one block with
        /// every double of the solve live in it measured slower than the branchy form (Mono's local register allocator
        /// spills a value per store and load when more than its 16 registers are live; 308 against 247 ns a leg), cut in
        /// five it measured 215. The soft zone's branch (and its exponential) before the first stretch costs 6 ns of that
        /// on every frame, but leaving the zone to the general path cost its frames 70 ns (a wasted first stretch): 16 to
        /// 20 % of the frames of the feminine sample walk are in the zone, and a straighter gait more.
        /// The stretches compute what <see cref="SolveGeneral"/> computes where its rare branches are not taken, and the
        /// test is those branches' conditions (a non-finite check on a sum, which only sends an overflowing finite sum
        /// the long way); anything else runs <see cref="SolveGeneral"/>, so the bits are its bits either way
        /// (<c>CommonPathTests</c>).
        /// </remarks>
        internal static void Solve(in Vec3 root, in Vec3 mid, in Vec3 tip, in Quat rootRotation, in Quat midRotation, in Vec3 target,
            double poleX, double poleY, double poleZ, double poleWeight, double weight, double softFraction, double l1, double l2,
            out Quat newRootRotation, out Quat newMidRotation, out Vec3 newMid, out Vec3 newTip)
        {
            // SoftDistance is the distance itself short of the soft zone (softFraction in [0, 1]) and above |l1 - l2|;
            // in the zone (a leg near straight: some frames of most strides) its own value: the one branch before the
            // stretches, taken here so that CommonChanges' inputs are each used in its first stretch only (in registers).
            double distance = Distance(root, target), solved = distance;
            if (distance > l1 + l2 - softFraction * (l1 + l2)) solved = SoftDistance(distance, l1, l2, softFraction);
            if (CommonChanges(root, mid, tip, target, poleX, poleY, poleZ, poleWeight, softFraction, l1, l2, distance, solved,
                    out double pw, out double px, out double py, out double pz, out double kw, out double kx, out double ky, out double kz, out double pnSq)
                && (weight >= 1
                    ? PlaceFull(root, mid, tip, rootRotation, midRotation, pw, px, py, pz, kw, kx, ky, kz, pnSq,
                        out newRootRotation, out newMidRotation, out newMid, out newTip)
                    : PlacePartial(root, mid, tip, rootRotation, midRotation, pw, px, py, pz, kw, kx, ky, kz, pnSq, weight,
                        out newRootRotation, out newMidRotation, out newMid, out newTip)))
                return;
            SolveGeneral(root, mid, tip, rootRotation, midRotation, target, poleX, poleY, poleZ, poleWeight, weight, softFraction, l1, l2,
                out newRootRotation, out newMidRotation, out newMid, out newTip);
        }

        // The common path up to the two rotation changes, hipDelta (p, unnormalised, squared norm pnSq) and kneeDelta
        // (k = p * bend): SolveGeneral's operations with its rare branches not taken, and whether that is right here;
        // distance = |target - root| and solved = SoftDistance(distance, ...), as Solve has them.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static bool CommonChanges(in Vec3 root, in Vec3 mid, in Vec3 tip, in Vec3 target, double poleX, double poleY, double poleZ,
            double poleWeight, double softFraction, double l1, double l2, double distance, double solved,
            out double pw, out double px, out double py, out double pz, out double kw, out double kx, out double ky, out double kz, out double pnSq)
        {
            double ax = root.X, ay = root.Y, az = root.Z;
            double tx = target.X, ty = target.Y, tz = target.Z;
            double ttx = tx - ax, tty = ty - ay, ttz = tz - az;
            double reach = l1 + l2;
            // SolveGeneral's branches, each the way the common path goes, tested as their values come (fewer doubles live
            // at once: Mono's register allocator spills them all otherwise) and joined by & (no branch in between).
            bool common = (l1 > 0) & (l2 > 0) & Finite(tx + ty + tz) & (distance > Degenerate * reach) & (poleWeight >= 1)
                & (softFraction >= 0) & (softFraction <= 1) & (solved > 0) & (distance >= l1 - l2) & (distance >= l2 - l1);
            double inverse = 1 / distance;
            double dx = ttx * inverse, dy = tty * inverse, dz = ttz * inverse;
            double abx = mid.X - ax, aby = mid.Y - ay, abz = mid.Z - az;
            double bcx = tip.X - mid.X, bcy = tip.Y - mid.Y, bcz = tip.Z - mid.Z;
            double l1l2 = l1 * l2, inverseL1L2 = 1 / l1l2;
            double cos0 = -(abx * bcx + aby * bcy + abz * bcz) * inverseL1L2;
            double cos1 = (l1 * l1 + l2 * l2 - solved * solved) / (2 * l1l2);
            double hx = aby * bcz - abz * bcy, hy = abz * bcx - abx * bcz, hz = abx * bcy - aby * bcx;
            double hingeLength = Math.Sqrt(hx * hx + hy * hy + hz * hz);
            double sin0 = hingeLength * inverseL1L2;
            // |cos| <= 1 as cos^2 <= 1: the square of the next double above 1 rounds above 1, and NaN fails either way.
            common &= (cos0 * cos0 <= 1) & (cos1 * cos1 <= 1) & (sin0 <= 1) & (hingeLength > Degenerate * l1l2);
            double sin1 = Math.Sqrt(1 - cos1 * cos1); // |cos1| <= 1, so its square rounds to at most 1
            BendAngle(cos0, cos1, sin0, sin1, out double cw, out double sinPhi, out double bnSq);
            common &= bnSq > 1e-300;
            double inverseBnSq = 1 / bnSq, us = sinPhi / hingeLength, inverseBn = 1 / Math.Sqrt(bnSq);
            double bw = cw * inverseBn, bs = us * inverseBn;
            Bend(cw, us, inverseBnSq, hx, hy, hz, abx, aby, abz, bcx, bcy, bcz, out double acx, out double acy, out double acz);
            double acd = acx * dx + acy * dy + acz * dz;
            common &= acd >= (-1 + 1e-12) * solved;
            if (!common) { pw = px = py = pz = kw = kx = ky = kz = pnSq = 0; return false; }
            double sw = solved + acd, sx = acy * dz - acz * dy, sy = acz * dx - acx * dz, sz = acx * dy - acy * dx;
            PoleSides(sw, sx, sy, sz, abx, aby, abz, poleX - ax, poleY - ay, poleZ - az, dx, dy, dz,
                out double mx, out double my, out double mz, out double qx, out double qy, out double qz,
                out double mm, out double qq, out double mmLimit, out double qqLimit);
            TwistAngle(mx, my, mz, qx, qy, qz, mm, qq, dx, dy, dz, out double scale, out double cos, out double sin);
            common &= (mm > mmLimit) & (qq > qqLimit) & (cos > (-1 + 1e-12) * scale);
            if (!common) { pw = px = py = pz = kw = kx = ky = kz = pnSq = 0; return false; }
            // hipDelta = twist * swing, the twist (|m||q| + cos, dir * sin) unnormalised; kneeDelta = hipDelta * bend.
            Product(scale + cos, dx * sin, dy * sin, dz * sin, sw, sx, sy, sz, out double hipW, out double hipX, out double hipY, out double hipZ);
            double squaredNorm = hipW * hipW + hipX * hipX + hipY * hipY + hipZ * hipZ;
            Product(hipW, hipX, hipY, hipZ, bw, hx * bs, hy * bs, hz * bs, out kw, out kx, out ky, out kz);
            pw = hipW; px = hipX; py = hipY; pz = hipZ; pnSq = squaredNorm;
            return common & (squaredNorm > 1e-300);
        }

        // Weight 1 (or more): the joints placed by the unnormalised changes, the output rotations normalised once.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static bool PlaceFull(in Vec3 root, in Vec3 mid, in Vec3 tip, in Quat rootRotation, in Quat midRotation,
            double pw, double px, double py, double pz, double kw, double kx, double ky, double kz, double pnSq,
            out Quat newRootRotation, out Quat newMidRotation, out Vec3 newMid, out Vec3 newTip)
        {
            double twice = 2 * (1 / pnSq); // Place's factor
            Moved(root.X, root.Y, root.Z, mid.X - root.X, mid.Y - root.Y, mid.Z - root.Z, pw, px, py, pz, twice, out double jx, out double jy, out double jz);
            newMid = new Vec3(jx, jy, jz);
            Moved(jx, jy, jz, tip.X - mid.X, tip.Y - mid.Y, tip.Z - mid.Z, kw, kx, ky, kz, twice, out double ex, out double ey, out double ez);
            newTip = new Vec3(ex, ey, ez);
            // The test splits the method here: the rotations after it are a block of their own (fewer doubles live at once).
            if (!Finite(jx + jy + jz + ex + ey + ez)) { newRootRotation = newMidRotation = default; return false; }
            double outputScale = 1 / Math.Sqrt(pnSq);
            Turned(pw * outputScale, px * outputScale, py * outputScale, pz * outputScale, rootRotation, out newRootRotation);
            Turned(kw * outputScale, kx * outputScale, ky * outputScale, kz * outputScale, midRotation, out newMidRotation);
            return true;
        }

        // A weight in (0, 1): each change normalised and blended from identity (SolveGeneral's nlerp), when both are in
        // the hemisphere of positive w (the nlerp then needs no flip, and its norm is at least 1 - weight).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static bool PlacePartial(in Vec3 root, in Vec3 mid, in Vec3 tip, in Quat rootRotation, in Quat midRotation,
            double pw, double px, double py, double pz, double kw, double kx, double ky, double kz, double pnSq, double weight,
            out Quat newRootRotation, out Quat newMidRotation, out Vec3 newMid, out Vec3 newTip)
        {
            double inverse = 1 / Math.Sqrt(pnSq);
            FromIdentity(weight, inverse, pw, px, py, pz, out pw, out px, out py, out pz, out bool hipPositive);
            FromIdentity(weight, inverse, kw, kx, ky, kz, out kw, out kx, out ky, out kz, out bool kneePositive);
            bool common = (weight > 0) & hipPositive & kneePositive;
            if (!common) { newRootRotation = newMidRotation = default; newMid = newTip = default; return false; }
            Moved(root.X, root.Y, root.Z, mid.X - root.X, mid.Y - root.Y, mid.Z - root.Z, pw, px, py, pz, 2, out double jx, out double jy, out double jz);
            newMid = new Vec3(jx, jy, jz);
            Moved(jx, jy, jz, tip.X - mid.X, tip.Y - mid.Y, tip.Z - mid.Z, kw, kx, ky, kz, 2, out double ex, out double ey, out double ez);
            newTip = new Vec3(ex, ey, ez);
            if (!Finite(jx + jy + jz + ex + ey + ez)) { newRootRotation = newMidRotation = default; return false; }
            Turned(pw, px, py, pz, rootRotation, out newRootRotation);
            Turned(kw, kx, ky, kz, midRotation, out newMidRotation);
            return true;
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
            => Moved(abx, aby, abz, bcx, bcy, bcz, w, hx * us, hy * us, hz * us, 2 * inverseNormSq, out acx, out acy, out acz);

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
        // squared norm 1 / inverseNormSq.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Place(double ax, double ay, double az, double abx, double aby, double abz, double bcx, double bcy, double bcz,
            double pw, double px, double py, double pz, double kw, double kx, double ky, double kz, double inverseNormSq,
            out double jx, out double jy, out double jz, out double ex, out double ey, out double ez)
        {
            double twice = 2 * inverseNormSq;
            Moved(ax, ay, az, abx, aby, abz, pw, px, py, pz, twice, out double x, out double y, out double z);
            Moved(x, y, z, bcx, bcy, bcz, kw, kx, ky, kz, twice, out ex, out ey, out ez);
            jx = x; jy = y; jz = z;
        }

        // o + q.Rotate(v) for q of squared norm 2 / twice: v + w t + u x t with t = twice (u x v), Quat.Rotate's form of
        // q v q* / |q|^2. The placement's two steps, each its own short block (fewer doubles live at once on Mono).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Moved(double ox, double oy, double oz, double vx, double vy, double vz, double w, double x, double y, double z, double twice,
            out double mx, out double my, out double mz)
        {
            double rx = twice * (y * vz - z * vy), ry = twice * (z * vx - x * vz), rz = twice * (x * vy - y * vx);
            double cx = ox + (vx + w * rx + (y * rz - z * ry));
            double cy = oy + (vy + w * ry + (z * rx - x * rz));
            double cz = oz + (vz + w * rz + (x * ry - y * rx));
            mx = cx; my = cy; mz = cz;
        }

        // SolveGeneral's blend of one change from identity where the change (normalised by inverse) has w >= 0, which
        // is then no flip: new Quat(1 - t + t w, t x, t y, t z).Normalized() in Quat.Normalized's order, whose norm is
        // at least 1 - t. One block per rotation (fewer doubles live at once on Mono).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void FromIdentity(double weight, double inverse, double w, double x, double y, double z,
            out double bw, out double bx, out double by, out double bz, out bool positive)
        {
            w *= inverse; x *= inverse; y *= inverse; z *= inverse;
            positive = w >= 0;
            w = 1 - weight + weight * w; x = weight * x; y = weight * y; z = weight * z;
            double n = Math.Sqrt(w * w + x * x + y * y + z * z);
            bw = w / n; bx = x / n; by = y / n; bz = z / n;
        }

        // |target - root| in SolveGeneral's order.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double Distance(in Vec3 root, in Vec3 target)
        {
            double x = target.X - root.X, y = target.Y - root.Y, z = target.Z - root.Z;
            return Math.Sqrt(x * x + y * y + z * z);
        }

        // The rotation change (w, x, y, z) applied to a world rotation: (w, x, y, z) * q in Quat's operator order.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Turned(double w, double x, double y, double z, in Quat q, out Quat turned)
        {
            turned = new Quat(
                w * q.W - x * q.X - y * q.Y - z * q.Z,
                w * q.X + x * q.W + y * q.Z - z * q.Y,
                w * q.Y - x * q.Z + y * q.W + z * q.X,
                w * q.Z + x * q.Y - y * q.X + z * q.W);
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

        // Double.IsFinite, which netstandard2.1's Mono profile lacks as an intrinsic: inf - inf and NaN - NaN are NaN.
        static bool Finite(double v) => v - v == 0;
    }
}

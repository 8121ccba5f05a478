using System;
using System.Runtime.CompilerServices;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Kinematics
{
    internal static partial class TwoBoneIk
    {
        /// <summary>
        /// The solve on every input: the common path's arithmetic (see <see cref="TwoBoneIk"/>'s entry) with each of its
        /// rare branches taken where the input needs it (a straight limb, a target on the root or in the soft zone,
        /// opposite directions, a partial or no pole, a rotation in the other hemisphere, degenerate or non-finite input).
        /// The entry runs it only where the common path's test fails, so its branches cost nothing per frame.
        /// </summary>
        /// <remarks>
        /// Written out on doubles, as the common path is: the rare branches call the Vec3/Quat members and park their
        /// struct in an output not yet written (Mono's JIT, Unity's, zeroes and copies struct locals).
        /// <c>SolverReferenceTests</c> checks it against the member form (to 1e-7: the member form's sqrt(1 - cos^2) near a
        /// straight knee), and that the common path gives its bits.
        /// </remarks>
        internal static void SolveGeneral(in Vec3 root, in Vec3 mid, in Vec3 tip, in Quat rootRotation, in Quat midRotation, in Vec3 target,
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
            Turned(pw, px, py, pz, rootRotation, out newRootRotation);
            Turned(kw, kx, ky, kz, midRotation, out newMidRotation);
            newMid = new Vec3(jx, jy, jz);
            newTip = new Vec3(ex, ey, ez);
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
    }
}

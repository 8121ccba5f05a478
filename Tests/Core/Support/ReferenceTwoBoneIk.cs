using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Tests.Support
{
    /// <summary>
    /// The two-bone IK and the foot plant's pole as they were written on Vec3/Quat members, before the solver was
    /// written out on doubles for Mono's JIT: the reference the shipped code must match bit for bit.
    /// </summary>
    internal static class ReferenceTwoBoneIk
    {
        // Relative tolerance below which a direction is treated as undefined (a straight limb, a target on the root).
        const double Degenerate = 1e-9;

        /// <summary>Solves one chain. See <see cref="TwoBoneIkInput"/> for the parameters.</summary>
        public static void Solve(in TwoBoneIkInput input, out TwoBoneIkResult result)
        {
            Vec3 a = input.RootPosition, b = input.MidPosition, c = input.TipPosition;
            Vec3 ab = b - a, bc = c - b;
            double l1 = ab.Length, l2 = bc.Length;
            double weight = Math.Min(1.0, input.Weight);
            if (!(weight > 0) || !(l1 > 0) || !(l2 > 0) || !input.Target.IsFinite)
            {
                Unchanged(input, out result);
                return;
            }
            double reach = l1 + l2;

            Vec3 toTarget = input.Target - a;
            double distance = toTarget.Length;
            Vec3 dir = distance > Degenerate * reach ? toTarget / distance : Fallback(c - a, ab);
            double solved = SoftDistance(distance, l1, l2, input.SoftFraction);

            // 1. Bend: turn the mid joint about its hinge from its interior angle to the law-of-cosines angle.
            double cos0 = Clamp(-Vec3.Dot(ab, bc) / (l1 * l2));
            double cos1 = Clamp((l1 * l1 + l2 * l2 - solved * solved) / (2 * l1 * l2));
            Vec3 hinge = Vec3.Cross(ab, bc);
            double hingeLength = hinge.Length;
            if (hingeLength <= Degenerate * l1 * l2)
            {
                hinge = StraightHinge(input, ab, l1);
                hingeLength = hinge.Length;
            }
            Quat bend = RotationBetweenAngles(hinge / hingeLength, cos0, cos1);
            Vec3 ac1 = ab + bend.Rotate(bc);

            // 2. Swing: rotate the whole chain about the root so the tip lies on the line to the target. The bent
            // chain's reach is the solved distance by construction, which saves normalising it.
            Quat swing = Quat.FromToUnit(solved > 0 ? ac1 / solved : ac1.Normalized(), dir);

            // 3. Twist about the root-target line so the knee points at the pole hint.
            Quat hipDelta = swing;
            if (input.PoleWeight > 0)
                hipDelta = Twist(swing.Rotate(ab), input.PoleHint - a, dir, Math.Min(1.0, input.PoleWeight)) * swing;
            Quat kneeDelta = hipDelta * bend;
            if (weight < 1)
            {
                // Blending the changes from identity (normalised lerp) keeps weight 0 exact and costs no trig;
                // the weights come from smooth contact ramps, so nlerp's uneven speed is not visible.
                hipDelta = Nlerp(hipDelta, weight);
                kneeDelta = Nlerp(kneeDelta, weight);
            }

            // Positions follow from the rotation changes applied to the input bone vectors, so lengths are exact.
            Vec3 mid = a + hipDelta.Rotate(ab);
            result.RootRotation = hipDelta * input.RootRotation;
            result.MidRotation = kneeDelta * input.MidRotation;
            result.MidPosition = mid;
            result.TipPosition = mid + kneeDelta.Rotate(bc);
            if (!(mid.IsFinite && result.TipPosition.IsFinite)) Unchanged(input, out result);
        }

        /// <summary>FootPlantSolver.Solve as it was.</summary>
        public static void Solve(in LegPose pose, in FootPlantGoal goal, in FootPlantSettings settings, out LegCorrection result)
        {
            if (!(goal.ContactWeight > 0))
            {
                // A free foot, the common case at run time: skip the pole as well as the solve.
                result.HipRotation = pose.HipRotation;
                result.KneeRotation = pose.KneeRotation;
                result.AnkleRotation = pose.AnkleRotation;
                result.KneePosition = pose.KneePosition;
                result.AnklePosition = pose.AnklePosition;
                return;
            }
            // The pole is a direction, not the knee point itself: a point that close to the hip-target line would
            // fall on its far side as soon as the target moves a little forward. So it is placed a leg's length out
            // from the knee, across the hip-ankle line, toward where the knee points (biased toward the toes).
            Vec3 hipToAnkle = pose.AnklePosition - pose.HipPosition;
            double length = Vec3.Distance(pose.KneePosition, pose.HipPosition) + Vec3.Distance(pose.AnklePosition, pose.KneePosition);
            double axisSq = hipToAnkle.LengthSquared;
            Vec3 pole = pose.KneePosition;
            if (axisSq > 0)
            {
                Vec3 knee = pose.KneePosition - pose.HipPosition, forward = pose.ToePosition - pose.AnklePosition;
                Vec3 kneeAcross = knee - hipToAnkle * (Vec3.Dot(knee, hipToAnkle) / axisSq);
                Vec3 toesAcross = forward - hipToAnkle * (Vec3.Dot(forward, hipToAnkle) / axisSq);
                double toesLength = toesAcross.Length;
                Vec3 across = kneeAcross;
                if (toesLength > 1e-9 * length) across += toesAcross * (settings.KneeForwardBiasFraction * length / toesLength);
                double acrossLength = across.Length;
                if (acrossLength > 1e-9 * length) pole += across * (length / acrossLength);
            }

            var ik = new TwoBoneIkInput
            {
                RootPosition = pose.HipPosition,
                MidPosition = pose.KneePosition,
                TipPosition = pose.AnklePosition,
                RootRotation = pose.HipRotation,
                MidRotation = pose.KneeRotation,
                Target = goal.AnkleTarget,
                PoleHint = pole,
                PoleWeight = 1,
                Weight = goal.ContactWeight,
                SoftFraction = settings.SoftFraction,
            };
            ReferenceTwoBoneIk.Solve(ik, out TwoBoneIkResult solved);
            result.HipRotation = solved.RootRotation;
            result.KneeRotation = solved.MidRotation;
            result.AnkleRotation = pose.AnkleRotation;
            result.KneePosition = solved.MidPosition;
            result.AnklePosition = solved.TipPosition;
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

        // Rotation about unit axis n by (theta0 - theta1), from the two angles' cosines (both in [0, pi]), by
        // half-angle identities instead of acos/sin/cos: three square roots are cheaper than four trig calls.
        static Quat RotationBetweenAngles(Vec3 n, double cos0, double cos1)
        {
            double sin0 = Math.Sqrt(Math.Max(0, 1 - cos0 * cos0)), sin1 = Math.Sqrt(Math.Max(0, 1 - cos1 * cos1));
            double cosPhi = cos0 * cos1 + sin0 * sin1;
            double sinPhi = sin0 * cos1 - cos0 * sin1;
            double halfCos = Math.Sqrt(Math.Max(0, 0.5 * (1 + cosPhi)));
            double halfSin = Math.Sqrt(Math.Max(0, 0.5 * (1 - cosPhi)));
            if (sinPhi < 0) halfSin = -halfSin;
            return new Quat(halfCos, n.X * halfSin, n.Y * halfSin, n.Z * halfSin);
        }

        // Normalised lerp from the identity to q (taken in q's hemisphere), t in [0, 1].
        static Quat Nlerp(Quat q, double t)
        {
            if (q.W < 0) q = q.Negated();
            return new Quat(1 - t + t * q.W, t * q.X, t * q.Y, t * q.Z).Normalized();
        }

        // Rotation about unit axis dir taking the mid joint's offset to the pole's side, both seen in the plane
        // normal to dir; identity when either is (nearly) on the axis, e.g. a fully extended chain.
        static Quat Twist(Vec3 mid, Vec3 pole, Vec3 dir, double poleWeight)
        {
            Vec3 m = mid - dir * Vec3.Dot(mid, dir), p = pole - dir * Vec3.Dot(pole, dir);
            double mm = m.LengthSquared, pp = p.LengthSquared;
            const double degenerateSq = Degenerate * Degenerate;
            if (!(mm > degenerateSq * mid.LengthSquared) || !(pp > degenerateSq * pole.LengthSquared)) return Quat.Identity;
            double inverse = 1 / Math.Sqrt(mm * pp);
            double cos = Vec3.Dot(m, p) * inverse, sin = Vec3.Dot(Vec3.Cross(m, p), dir) * inverse;
            if (poleWeight >= 1 && cos > -1 + 1e-12)
                return new Quat(1 + cos, dir.X * sin, dir.Y * sin, dir.Z * sin).Normalized();
            return Quat.FromAxisAngle(dir, poleWeight * Math.Atan2(sin, cos));
        }
    }
}

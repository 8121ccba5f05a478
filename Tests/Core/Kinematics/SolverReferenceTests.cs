using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Tests.Support;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// The IK and the foot plant's pole are written out on doubles for Mono's JIT, with fewer square roots than their
    /// Vec3/Quat form (<see cref="ReferenceTwoBoneIk"/>); they must agree with it to rounding on every path: bent,
    /// straight and folded legs, targets out of reach, on the hip and non-finite, partial and excess weights, pole
    /// weights 0 to 2, a toe on the ankle (tolerances below).
    /// </summary>
    public class SolverReferenceTests
    {
        const int Cases = 4000;
        // The member form takes each sine as sqrt(1 - cos^2): near a straight knee one rounding of the cosine moves that
        // angle by sqrt(2 eps), about 2e-8 rad, which this form (the sine from the hinge's length) does not share. Measured
        // (2026-12-24): 1.1e-8 in a rotation component, 8.2e-7 cm in a position of the 80 cm leg; a wrong sign or half
        // angle is off by 1e-3 or more. Five times sqrt(2 eps), and that of the leg.
        const double RotationTolerance = 1e-7, PositionTolerance = 80 * 1e-7;

        [Test]
        public void TwoBoneIk_MatchesTheMemberForm_ToRounding()
        {
            var random = new Random(20261224);
            int compared = 0;
            double rotation = 0, position = 0, tip = 0;
            int illConditioned = 0;
            for (int i = 0; i < Cases; i++)
            {
                LegPose leg = RandomLeg(random, i);
                var input = new TwoBoneIkInput
                {
                    RootPosition = leg.HipPosition, MidPosition = leg.KneePosition, TipPosition = leg.AnklePosition,
                    RootRotation = leg.HipRotation, MidRotation = leg.KneeRotation,
                    Target = RandomTarget(random, leg, i), PoleHint = leg.KneePosition + RandomVector(random, 50),
                    PoleWeight = new[] { 0, 0.5, 1, 2 }[i % 4], Weight = Weight(i), SoftFraction = i % 3 == 0 ? 0 : 0.02,
                };
                TwoBoneIk.Solve(input, out TwoBoneIkResult solved);
                ReferenceTwoBoneIk.Solve(input, out TwoBoneIkResult expected);
                tip = Math.Max(tip, Difference(expected.TipPosition, solved.TipPosition));
                compared++;
                if (IllConditioned(input.RootPosition, expected.MidPosition, expected.TipPosition)) { illConditioned++; continue; }
                rotation = Math.Max(rotation, Math.Max(Difference(expected.RootRotation, solved.RootRotation), Difference(expected.MidRotation, solved.MidRotation)));
                position = Math.Max(position, Math.Max(Difference(expected.MidPosition, solved.MidPosition), Difference(expected.TipPosition, solved.TipPosition)));
            }
            Assert.AreEqual(Cases, compared);
            TestContext.WriteLine($"max difference: rotation {rotation:E2}, position {position:E2} cm; tip {tip:E2} cm over all, {illConditioned} ill-conditioned");
            Assert.That(tip, Is.LessThanOrEqualTo(PositionTolerance), "tip, every case");
            Assert.That(illConditioned, Is.LessThan(Cases / 2), "ill-conditioned cases"); // ~40 %: targets out of reach end straight
            Assert.That(rotation, Is.LessThanOrEqualTo(RotationTolerance), "rotation");
            Assert.That(position, Is.LessThanOrEqualTo(PositionTolerance), "position");
        }

        [Test]
        public void FootPlantSolver_MatchesTheMemberForm_ToRounding()
        {
            var random = new Random(7);
            var settings = FootPlantSettings.Default;
            double rotation = 0, position = 0, tip = 0;
            int illConditioned = 0;
            for (int i = 0; i < Cases; i++)
            {
                LegPose leg = RandomLeg(random, i);
                var goal = new FootPlantGoal { AnkleTarget = RandomTarget(random, leg, i), ContactWeight = Weight(i) };
                FootPlantSolver.Solve(leg, goal, settings, out LegCorrection solved);
                ReferenceTwoBoneIk.Solve(leg, goal, settings, out LegCorrection expected);
                tip = Math.Max(tip, Difference(expected.AnklePosition, solved.AnklePosition));
                if (IllConditioned(leg.HipPosition, expected.KneePosition, expected.AnklePosition)) { illConditioned++; continue; }
                rotation = Math.Max(rotation, Math.Max(Difference(expected.HipRotation, solved.HipRotation),
                    Math.Max(Difference(expected.KneeRotation, solved.KneeRotation), Difference(expected.AnkleRotation, solved.AnkleRotation))));
                position = Math.Max(position, Math.Max(Difference(expected.KneePosition, solved.KneePosition), Difference(expected.AnklePosition, solved.AnklePosition)));
            }
            TestContext.WriteLine($"max difference: rotation {rotation:E2}, position {position:E2} cm; tip {tip:E2} cm over all, {illConditioned} ill-conditioned");
            Assert.That(tip, Is.LessThanOrEqualTo(PositionTolerance), "ankle, every case");
            Assert.That(illConditioned, Is.LessThan(Cases / 2), "ill-conditioned cases"); // ~40 %: targets out of reach end straight
            Assert.That(rotation, Is.LessThanOrEqualTo(RotationTolerance), "rotation");
            Assert.That(position, Is.LessThanOrEqualTo(PositionTolerance), "position");
        }

        [Test]
        public void TheCasesReachEveryBranch()
        {
            // Without this the bit comparisons could pass on the common path alone: count the rare inputs they hold.
            var random = new Random(20261224);
            int straight = 0, outOfReach = 0, onHip = 0, partial = 0;
            for (int i = 0; i < Cases; i++)
            {
                LegPose leg = RandomLeg(random, i);
                Vec3 target = RandomTarget(random, leg, i);
                RandomVector(random, 50);
                Vec3 ab = leg.KneePosition - leg.HipPosition, bc = leg.AnklePosition - leg.KneePosition;
                if (Vec3.Cross(ab, bc).Length <= 1e-9 * ab.Length * bc.Length) straight++;
                double distance = Vec3.Distance(target, leg.HipPosition);
                if (distance > ab.Length + bc.Length) outOfReach++;
                if (distance == 0) onHip++;
                if (Weight(i) > 0 && Weight(i) < 1) partial++;
            }
            Assert.That(straight, Is.GreaterThan(Cases / 20), "straight legs");
            Assert.That(outOfReach, Is.GreaterThan(Cases / 20), "targets out of reach");
            Assert.That(onHip, Is.GreaterThan(Cases / 20), "targets on the hip");
            Assert.That(partial, Is.GreaterThan(Cases / 4), "partial weights");
        }

        static double Weight(int i) => new[] { 1, 0.37, 0, 1.5, double.NaN, 0.999, 1, 0.02 }[i % 8];

        static LegPose RandomLeg(Random random, int i)
        {
            Vec3 hip = new Vec3(0, 90, 0) + RandomVector(random, 20);
            Vec3 ankle = hip + new Vec3(0, -80, 0) + RandomVector(random, 30);
            Vec3 knee = (i % 6) switch
            {
                0 => Vec3.Lerp(hip, ankle, 0.5),                        // straight
                1 => hip,                                               // no thigh: unchanged
                _ => Vec3.Lerp(hip, ankle, 0.5) + RandomVector(random, 15),
            };
            Vec3 toe = i % 9 == 0 ? ankle : ankle + new Vec3(0, -8, 15) + RandomVector(random, 4);
            return new LegPose
            {
                HipPosition = hip, KneePosition = knee, AnklePosition = ankle, ToePosition = toe,
                HipRotation = Quat.FromAxisAngle(RandomVector(random, 1).Normalized(), 3 * random.NextDouble()),
                KneeRotation = Quat.FromAxisAngle(RandomVector(random, 1).Normalized(), 3 * random.NextDouble()),
                AnkleRotation = Quat.FromAxisAngle(RandomVector(random, 1).Normalized(), 3 * random.NextDouble()),
            };
        }

        static Vec3 RandomTarget(Random random, in LegPose leg, int i) => (i % 10) switch
        {
            0 => leg.HipPosition,                                                  // on the hip
            1 => leg.HipPosition + new Vec3(0, -400, 30),                          // far out of reach
            2 => new Vec3(double.NaN, 0, 0),
            3 => leg.HipPosition + (leg.AnklePosition - leg.HipPosition) * 3,      // straight down, beyond reach
            _ => leg.AnklePosition + RandomVector(random, 25),
        };

        static Vec3 RandomVector(Random random, double scale) =>
            new Vec3(scale * (2 * random.NextDouble() - 1), scale * (2 * random.NextDouble() - 1), scale * (2 * random.NextDouble() - 1));

        // A solved leg (nearly) straight or folded onto its root: the twist about the root-tip line is then decided by
        // rounding (the knee lies on that line), so either form's roll of the bones is as right as the other's and only
        // the tip is compared. Within 1e-4 of the leg's reach of the line.
        static bool IllConditioned(Vec3 root, Vec3 mid, Vec3 tip)
        {
            Vec3 line = tip - root, knee = mid - root;
            double reach = knee.Length + (tip - mid).Length;
            if (!(line.Length > 1e-4 * reach)) return true;
            return Vec3.Cross(knee, line).Length / line.Length < 1e-4 * reach;
        }

        // The largest component difference; NaN on one side only (or a different NaN pattern) counts as infinite.
        static double Difference(Vec3 a, Vec3 b) => Math.Max(Difference(a.X, b.X), Math.Max(Difference(a.Y, b.Y), Difference(a.Z, b.Z)));
        static double Difference(Quat a, Quat b) => Math.Max(Math.Max(Difference(a.W, b.W), Difference(a.X, b.X)), Math.Max(Difference(a.Y, b.Y), Difference(a.Z, b.Z)));
        static double Difference(double a, double b) => double.IsNaN(a) || double.IsNaN(b) ? (double.IsNaN(a) && double.IsNaN(b) ? 0 : double.PositiveInfinity) : Math.Abs(a - b);
    }
}

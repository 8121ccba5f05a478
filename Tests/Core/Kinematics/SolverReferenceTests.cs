using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Tests.Support;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// The IK and the foot plant's pole are written out on doubles for Mono's JIT; they must give the bits of their
    /// Vec3/Quat form (<see cref="ReferenceTwoBoneIk"/>) on every path: bent, straight and folded legs, targets out of
    /// reach, on the hip and non-finite, partial and excess weights, pole weights 0 to 2, a toe on the ankle.
    /// </summary>
    public class SolverReferenceTests
    {
        const int Cases = 4000;

        [Test]
        public void TwoBoneIk_MatchesTheMemberForm_BitForBit()
        {
            var random = new Random(20261224);
            int compared = 0;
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
                Assert.AreEqual(Bits(expected.RootRotation) + Bits(expected.MidRotation) + Bits(expected.MidPosition) + Bits(expected.TipPosition),
                    Bits(solved.RootRotation) + Bits(solved.MidRotation) + Bits(solved.MidPosition) + Bits(solved.TipPosition), $"case {i}");
                compared++;
            }
            Assert.AreEqual(Cases, compared);
        }

        [Test]
        public void FootPlantSolver_MatchesTheMemberForm_BitForBit()
        {
            var random = new Random(7);
            var settings = FootPlantSettings.Default;
            for (int i = 0; i < Cases; i++)
            {
                LegPose leg = RandomLeg(random, i);
                var goal = new FootPlantGoal { AnkleTarget = RandomTarget(random, leg, i), ContactWeight = Weight(i) };
                FootPlantSolver.Solve(leg, goal, settings, out LegCorrection solved);
                ReferenceTwoBoneIk.Solve(leg, goal, settings, out LegCorrection expected);
                Assert.AreEqual(Bits(expected.HipRotation) + Bits(expected.KneeRotation) + Bits(expected.AnkleRotation) + Bits(expected.KneePosition) + Bits(expected.AnklePosition),
                    Bits(solved.HipRotation) + Bits(solved.KneeRotation) + Bits(solved.AnkleRotation) + Bits(solved.KneePosition) + Bits(solved.AnklePosition), $"case {i}");
            }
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

        static string Bits(Vec3 v) => $"{BitConverter.DoubleToInt64Bits(v.X):X} {BitConverter.DoubleToInt64Bits(v.Y):X} {BitConverter.DoubleToInt64Bits(v.Z):X} ";
        static string Bits(Quat q) => $"{BitConverter.DoubleToInt64Bits(q.W):X} {BitConverter.DoubleToInt64Bits(q.X):X} {BitConverter.DoubleToInt64Bits(q.Y):X} {BitConverter.DoubleToInt64Bits(q.Z):X} ";
    }
}

using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// The IK's and the pole's common paths (one-block stretches and one test, for Mono's JIT) must give the bits of
    /// their general forms wherever they run, and walking legs must take them (else they buy nothing).
    /// </summary>
    public class CommonPathTests
    {
        const int Cases = 20000;

        [Test]
        public void TwoBoneIk_CommonPath_GivesTheGeneralPathsBits()
        {
            var random = new Random(20261224);
            int common = 0;
            for (int i = 0; i < Cases; i++)
            {
                LegPose leg = WalkingLeg(random);
                // Inside the reach, at its edge, in the soft zone and beyond (one in five far out); a pole on the knee's side or anywhere.
                Vec3 target = leg.AnklePosition + RandomVector(random, i % 5 == 0 ? 40 : 3);
                Vec3 pole = i % 7 == 0 ? leg.HipPosition + RandomVector(random, 60) : leg.KneePosition + new Vec3(0, 0, 80) + RandomVector(random, 10);
                double weight = new[] { 1, 0.37, 0.999, 0.02, 1.5 }[i % 5], poleWeight = i % 11 == 0 ? 0.5 : 1, soft = i % 3 == 0 ? 0 : 0.02;
                double l1 = Vec3.Distance(leg.HipPosition, leg.KneePosition), l2 = Vec3.Distance(leg.KneePosition, leg.AnklePosition);
                TwoBoneIk.Solve(leg.HipPosition, leg.KneePosition, leg.AnklePosition, leg.HipRotation, leg.KneeRotation, target,
                    pole.X, pole.Y, pole.Z, poleWeight, weight, soft, l1, l2, out Quat root, out Quat mid, out Vec3 knee, out Vec3 ankle);
                TwoBoneIk.SolveGeneral(leg.HipPosition, leg.KneePosition, leg.AnklePosition, leg.HipRotation, leg.KneeRotation, target,
                    pole.X, pole.Y, pole.Z, poleWeight, weight, soft, l1, l2, out Quat rootGeneral, out Quat midGeneral, out Vec3 kneeGeneral, out Vec3 ankleGeneral);
                string where = $"case {i}";
                AssertSameBits(rootGeneral, root, where);
                AssertSameBits(midGeneral, mid, where);
                AssertSameBits(kneeGeneral, knee, where);
                AssertSameBits(ankleGeneral, ankle, where);
                double distance = Vec3.Distance(target, leg.HipPosition);
                if (TwoBoneIk.CommonChanges(leg.HipPosition, leg.KneePosition, leg.AnklePosition, target, pole.X, pole.Y, pole.Z, poleWeight, soft, l1, l2,
                        distance, TwoBoneIk.SoftDistance(distance, l1, l2, soft), out _, out _, out _, out _, out _, out _, out _, out _, out _))
                    common++;
            }
            TestContext.WriteLine($"{common} of {Cases} on the common path");
            // 87 % by the mix above (targets far out of reach, partial poles and poles behind the leg go the general way);
            // 3/4 is the bar: a common-path test that rejects many walking legs is a regression even when the bits agree.
            Assert.That(common, Is.GreaterThan(Cases * 3 / 4), "common path");
            Assert.That(common, Is.LessThan(Cases), "general path");
        }

        [Test]
        public void FootPlantPole_CommonPath_GivesTheGeneralPolesBits()
        {
            var random = new Random(7);
            int common = 0;
            for (int i = 0; i < Cases; i++)
            {
                LegPose leg = WalkingLeg(random);
                if (i % 9 == 0) leg.ToePosition = leg.AnklePosition; // no toe: the bias undefined, the general pole
                double length = Vec3.Distance(leg.HipPosition, leg.KneePosition) + Vec3.Distance(leg.KneePosition, leg.AnklePosition);
                FootPlantSolver.Pole(leg, 0.01, length, out double x, out double y, out double z);
                if (!FootPlantSolver.CommonPole(leg, 0.01, length, out double cx, out double cy, out double cz)) continue;
                common++;
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(x), BitConverter.DoubleToInt64Bits(cx), $"x, case {i}");
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(y), BitConverter.DoubleToInt64Bits(cy), $"y, case {i}");
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(z), BitConverter.DoubleToInt64Bits(cz), $"z, case {i}");
            }
            Assert.That(common, Is.GreaterThan(Cases * 8 / 10), "common path"); // all but the toeless ninth
            Assert.That(common, Is.LessThan(Cases), "general path");
        }

        [Test]
        public void FootPlantSolver_WithTheCallersBoneLengths_GivesTheSameBits()
        {
            var random = new Random(11);
            for (int i = 0; i < 2000; i++)
            {
                LegPose leg = WalkingLeg(random);
                var goal = new FootPlantGoal { AnkleTarget = leg.AnklePosition + RandomVector(random, 6), ContactWeight = new[] { 1, 0.4, 0 }[i % 3] };
                FootPlantSolver.Solve(leg, goal, FootPlantSettings.Default, out LegCorrection expected);
                // As the style job measures them (HumanFoot.LengthOf: Vec3.Distance, hip to knee and knee to ankle).
                FootPlantSolver.Solve(leg, goal, FootPlantSettings.Default, Vec3.Distance(leg.HipPosition, leg.KneePosition),
                    Vec3.Distance(leg.KneePosition, leg.AnklePosition), out LegCorrection solved);
                AssertSameBits(expected.HipRotation, solved.HipRotation, $"case {i}");
                AssertSameBits(expected.KneeRotation, solved.KneeRotation, $"case {i}");
                AssertSameBits(expected.AnkleRotation, solved.AnkleRotation, $"case {i}");
                AssertSameBits(expected.KneePosition, solved.KneePosition, $"case {i}");
                AssertSameBits(expected.AnklePosition, solved.AnklePosition, $"case {i}");
            }
        }

        // A walking leg, cm: hip 90 cm up, the knee bent forward by 6 to 16 cm, the toe ahead of the ankle, any rotations.
        static LegPose WalkingLeg(Random random)
        {
            Vec3 hip = new Vec3(0, 90, 0) + RandomVector(random, 10);
            Vec3 ankle = hip + new Vec3(0, -72, 0) + RandomVector(random, 5);
            Vec3 knee = Vec3.Lerp(hip, ankle, 0.5) + new Vec3(0, 0, 6 + 10 * random.NextDouble()) + RandomVector(random, 2);
            return new LegPose
            {
                HipPosition = hip, KneePosition = knee, AnklePosition = ankle, ToePosition = ankle + new Vec3(0, -8, 15) + RandomVector(random, 3),
                HipRotation = Quat.FromAxisAngle(RandomVector(random, 1).Normalized(), 3 * random.NextDouble()),
                KneeRotation = Quat.FromAxisAngle(RandomVector(random, 1).Normalized(), 3 * random.NextDouble()),
                AnkleRotation = Quat.FromAxisAngle(RandomVector(random, 1).Normalized(), 3 * random.NextDouble()),
            };
        }

        static Vec3 RandomVector(Random random, double scale) =>
            new Vec3(scale * (2 * random.NextDouble() - 1), scale * (2 * random.NextDouble() - 1), scale * (2 * random.NextDouble() - 1));

        static void AssertSameBits(Quat expected, Quat actual, string where)
        {
            AssertSameBits(expected.W, actual.W, where); AssertSameBits(expected.X, actual.X, where);
            AssertSameBits(expected.Y, actual.Y, where); AssertSameBits(expected.Z, actual.Z, where);
        }

        static void AssertSameBits(Vec3 expected, Vec3 actual, string where)
        {
            AssertSameBits(expected.X, actual.X, where); AssertSameBits(expected.Y, actual.Y, where); AssertSameBits(expected.Z, actual.Z, where);
        }

        static void AssertSameBits(double expected, double actual, string where)
        {
            if (BitConverter.DoubleToInt64Bits(expected) != BitConverter.DoubleToInt64Bits(actual))
                Assert.Fail($"{where}: {expected:R} expected, {actual:R}");
        }
    }
}

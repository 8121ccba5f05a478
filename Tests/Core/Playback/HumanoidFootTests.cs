using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>
    /// The humanoid foot the style job plants (its HumanFoot reads Unity's values into it): written out on doubles for
    /// Mono, so each result must be the bits of the member form it replaces (what the job computed before), on random
    /// legs and goals; and the plant must be FootLock's on the carried toe, with the goal turned by the lock's yaw.
    /// </summary>
    public class HumanoidFootTests
    {
        const double Dt = 1.0 / 60;

        static Vec3 RandomPoint(Random random, double scale) =>
            new Vec3((random.NextDouble() - 0.5) * scale, (random.NextDouble() - 0.5) * scale, (random.NextDouble() - 0.5) * scale);

        static Quat RandomRotation(Random random) =>
            Quat.FromAxisAngle(RandomPoint(random, 2).Normalized(), (random.NextDouble() - 0.5) * 2 * Math.PI);

        [Test]
        public void Neutral_GivesTheMemberFormsBits_OnRandomLegs()
        {
            var random = new Random(11);
            for (int i = 0; i < 2000; i++)
            {
                Vec3 hip = RandomPoint(random, 200), knee = RandomPoint(random, 200), ankle = RandomPoint(random, 200);
                Vec3 goal = ankle + RandomPoint(random, 10), toe = RandomPoint(random, 200);
                Quat rotation = RandomRotation(random);
                HumanoidFoot foot = HumanoidFoot.Neutral(goal, rotation, toe, hip, knee, ankle);
                Assert.AreEqual(goal, foot.Ankle);
                Assert.AreEqual(toe, foot.Toe);
                Vec3 toeInFoot = rotation.Conjugate().Rotate(toe - goal);
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(toeInFoot.X), BitConverter.DoubleToInt64Bits(foot.ToeInFoot.X), $"leg {i}");
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(toeInFoot.Y), BitConverter.DoubleToInt64Bits(foot.ToeInFoot.Y), $"leg {i}");
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(toeInFoot.Z), BitConverter.DoubleToInt64Bits(foot.ToeInFoot.Z), $"leg {i}");
                double length = Vec3.Distance(hip, knee) + Vec3.Distance(knee, ankle);
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(length), BitConverter.DoubleToInt64Bits(foot.LegLength), $"leg {i}");
            }
        }

        [Test]
        public void Plant_IsTheLockOnTheCarriedToe_AndTurnsTheGoalByItsYaw()
        {
            var random = new Random(12);
            // A 90 cm leg walking: the neutral foot flat, the styled goal drifting, the contact rising, held and released,
            // so the lock starts, holds (with the toe pivot's yaw) and releases.
            HumanoidFoot neutral = HumanoidFoot.Neutral(new Vec3(10, 8, 0), Quat.FromAxisAngle(Vec3.Up, 0.2), new Vec3(12, 3, 15),
                new Vec3(10, 90, 0), new Vec3(10, 50, 6), new Vec3(10, 8, 0));
            FootLockState state = default, reference = default, other = default;
            int turned = 0;
            for (int f = 0; f < 240; f++)
            {
                double contact = Math.Max(0, Math.Min(1, 1.5 * Math.Sin(2 * Math.PI * f / 80.0)));
                Vec3 styled = new Vec3(10 + 0.2 * f, 8 + random.NextDouble(), 0.4 * f);
                Quat styledRotation = Quat.FromAxisAngle(Vec3.Up, 0.2 + 0.002 * f) * Quat.FromAxisAngle(Vec3.UnitX, 0.3 * Math.Sin(f / 9.0));
                FootPlantGoal plant = HumanoidFoot.Plant(ref state, other, contact, neutral, styled, styledRotation, Dt, 1, out Quat goalRotation);

                Vec3 styledToe = styled + styledRotation.Rotate(neutral.ToeInFoot);
                FootPlantGoal expected = FootLock.Step(ref reference, other, contact, neutral.Ankle, neutral.Toe, styled, styledToe,
                    neutral.LegLength, Dt, 1, out double yaw);
                Quat expectedRotation = yaw != 0 ? Quat.TurnedAboutVertical(yaw, styledRotation) : styledRotation;
                Assert.AreEqual(expected.AnkleTarget, plant.AnkleTarget, $"frame {f}");
                Assert.AreEqual(expected.ContactWeight, plant.ContactWeight, 0.0, $"frame {f}");
                Assert.AreEqual(expectedRotation, goalRotation, $"frame {f}");
                if (yaw != 0) turned++;
            }
            Assert.That(turned, Is.GreaterThan(0), "some frames turn the goal: the yaw path is exercised");
        }

        [Test]
        public void FromGoal_HasNoToePivot()
        {
            HumanoidFoot foot = HumanoidFoot.FromGoal(new Vec3(1, 2, 3), 87.5);
            Assert.AreEqual(new Vec3(1, 2, 3), foot.Toe);
            Assert.AreEqual(default(Vec3), foot.ToeInFoot);
            Assert.AreEqual(87.5, foot.LegLength);
        }
    }
}

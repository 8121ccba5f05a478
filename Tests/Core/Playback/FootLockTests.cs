using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class FootLockTests
    {
        const double StanceToleranceCm = 0.01; // the IK lands within 1e-9 cm when the target is reachable; 0.1 mm is the bar
        const double Tolerance = 1e-12;
        const double LegLengthCm = 90; // its toe is down within 1 cm of its floor
        const double Dt = 1.0 / 30;

        // Neutral foot standing flat: ankle 8 cm up, toe 3 cm up (the floors the lock learns).
        static readonly Vec3 NeutralAnkle = new Vec3(0, 8, 0), NeutralToe = new Vec3(0, 3, 15);

        static FootPlantGoal Step(ref FootLockState state, double weight, Vec3 ankle, Vec3 toe, double ik = 1) =>
            FootLock.Step(ref state, default, weight, NeutralAnkle, NeutralToe, ankle, toe, LegLengthCm, Dt, ik, out _);

        [Test]
        public void HeelStance_HoldsTheHeelWhereItLanded_WhileTheStyledFootDrifts()
        {
            var state = new FootLockState();
            var landed = new Vec3(12, 9, 51);
            FootPlantGoal first = Step(ref state, 1, landed, landed + new Vec3(0, 1, 15)); // toe 4 cm up: the heel carries
            Assert.AreEqual(1, state.Locked);
            Assert.AreEqual(landed, first.AnkleTarget, "the styled heel's place and height (above its floor: no lift)");
            for (int f = 1; f < 20; f++)
            {
                var ankle = new Vec3(12 + 0.3 * f, 9, 51 - 0.2 * f);
                FootPlantGoal goal = Step(ref state, 1, ankle, ankle + new Vec3(0, 1, 15));
                Assert.AreEqual(landed.X, goal.AnkleTarget.X, Tolerance, $"frame {f}");
                Assert.AreEqual(landed.Z, goal.AnkleTarget.Z, Tolerance, $"frame {f}");
                Assert.AreEqual(1.0, goal.ContactWeight, 0.0);
            }
        }

        // Once the toe is down (within 1 cm of its floor, not rising) it carries the foot: the toe is held, not the heel.
        [Test]
        public void ToeStance_HoldsTheToe_AsTheFootSlides()
        {
            var state = new FootLockState();
            var toeOffset = new Vec3(0, -5.5, 15); // toe 0.5 cm above its floor when the ankle is 11 cm up: the toe is down
            Vec3 pinnedToe = default;
            for (int f = 0; f < 15; f++)
            {
                var ankle = new Vec3(0.5 * f, 11 - 0.01 * f, 0.2 * f);
                FootPlantGoal goal = FootLock.Step(ref state, default, 1, NeutralAnkle, NeutralToe, ankle, ankle + toeOffset, LegLengthCm, Dt, 1, out double yaw);
                Assert.AreEqual(0.0, yaw, 0.0, "the heel is 3 cm up, beyond twice the toe's down height: no turn");
                Vec3 toe = goal.AnkleTarget + toeOffset;
                if (f == 0) pinnedToe = toe;
                Assert.AreEqual(pinnedToe.X, toe.X, 1e-9, $"frame {f}");
                Assert.AreEqual(pinnedToe.Z, toe.Z, 1e-9, $"frame {f}");
            }
        }

        [Test]
        public void Release_HoldsWhileFading_ThenTracksTheStyledFootAgain()
        {
            var state = new FootLockState();
            var up = new Vec3(0, 1, 15);
            Step(ref state, 1, new Vec3(2, 9, 1), new Vec3(2, 9, 1) + up);
            Step(ref state, 1, new Vec3(3, 9, 1), new Vec3(3, 9, 1) + up); // the heel slid 1 cm: held at x = 2
            FootPlantGoal fading = Step(ref state, 0.5, new Vec3(5, 9, 1), new Vec3(5, 9, 1) + up, 0.8);
            Assert.AreEqual(new Vec3(4, 9, 1), fading.AnkleTarget, "the stance's last offset (-1 cm in x), held");
            Assert.AreEqual(0.4, fading.ContactWeight, Tolerance);
            Step(ref state, 0, new Vec3(5, 9, 1), new Vec3(5, 9, 1) + up);
            Assert.AreEqual(0, state.Locked);
            FootPlantGoal easingIn = Step(ref state, 0.3, new Vec3(7, 9, 3), new Vec3(7, 9, 3) + up);
            Assert.AreEqual(new Vec3(7, 9, 3), easingIn.AnkleTarget, "before the lock the goal is the styled foot");
            Assert.AreEqual(0.3, easingIn.ContactWeight, Tolerance);
        }

        // A free foot 0.6 cm into the floor (its floors learned from the neutral's stance) is lifted onto it at full weight.
        [Test]
        public void FootInTheFloor_IsLiftedOntoIt_AtFullWeight()
        {
            var state = new FootLockState();
            Step(ref state, 1, new Vec3(0, 9, 0), new Vec3(0, 4, 15));
            Step(ref state, 0, new Vec3(0, 9, 0), new Vec3(0, 4, 15));
            FootPlantGoal sunk = Step(ref state, 0.2, new Vec3(5, 9, 0), new Vec3(5, 2.4, 15));
            Assert.AreEqual(1.0, sunk.ContactWeight, 0.0);
            Assert.AreEqual(new Vec3(5, 9.6, 0), sunk.AnkleTarget, "raised by the toe's 0.6 cm below its floor of 3 cm");
        }

        // A styled leg whose ankle slides 3 cm during a stance: locked and solved, it stays where it landed.
        [Test]
        public void LockAndSolve_KeepTheStanceFootWithinTolerance()
        {
            var hip = new Vec3(0, 90, 0);
            var state = new FootLockState();
            Vec3 planted = default;
            for (int f = 0; f < 30; f++)
            {
                double slide = 0.1 * f; // cm per frame of skate the style introduced
                var knee = new Vec3(0, 50, 6 + slide * 0.5);
                var ankle = new Vec3(0, 10, slide);
                var pose = new LegPose
                {
                    HipPosition = hip, KneePosition = knee, AnklePosition = ankle, ToePosition = ankle + new Vec3(0, -5, 15),
                    HipRotation = Quat.Identity, KneeRotation = Quat.Identity, AnkleRotation = Quat.Identity,
                };
                FootPlantGoal goal = Step(ref state, 1, ankle, pose.ToePosition);
                FootPlantSolver.Solve(pose, goal, FootPlantSettings.Default, out LegCorrection corrected);
                if (f == 0) planted = corrected.AnklePosition;
                Assert.That(Vec3.Distance(corrected.AnklePosition, planted), Is.LessThan(StanceToleranceCm), $"frame {f}");
                Assert.AreEqual(Vec3.Distance(hip, knee), Vec3.Distance(hip, corrected.KneePosition), 1e-9, "the thigh keeps its length");
            }
        }
    }
}

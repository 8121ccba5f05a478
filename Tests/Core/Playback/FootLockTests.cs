using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class FootLockTests
    {
        const double StanceToleranceCm = 0.01; // the IK lands within 1e-9 cm when the target is reachable; 0.1 mm is the bar
        const double Tolerance = 1e-12;

        [Test]
        public void Stance_HoldsTheOffsetItLockedWith_WhileTheStyledFootDrifts()
        {
            var state = new FootLockState();
            var neutral = new Vec3(10, 8, 50);
            FootPlantGoal first = FootLock.Step(ref state, 1, neutral, new Vec3(12, 9, 51), 1);
            Assert.AreEqual(1, state.Locked);
            Assert.AreEqual(new Vec3(12, 8, 51), first.AnkleTarget, "the styled foot's place, at the neutral's height");
            for (int f = 1; f < 20; f++)
            {
                FootPlantGoal goal = FootLock.Step(ref state, 1, neutral, new Vec3(12 + 0.3 * f, 9, 51 - 0.2 * f), 1);
                Assert.AreEqual(first.AnkleTarget, goal.AnkleTarget, $"frame {f}");
                Assert.AreEqual(1.0, goal.ContactWeight, 0.0);
            }
        }

        [Test]
        public void Release_HoldsWhileFading_ThenTracksTheStyledFootAgain()
        {
            var state = new FootLockState();
            var neutral = new Vec3(0, 8, 0);
            FootLock.Step(ref state, 1, neutral, new Vec3(2, 9, 1), 1);
            FootPlantGoal fading = FootLock.Step(ref state, 0.5, neutral, new Vec3(5, 9, 1), 0.8);
            Assert.AreEqual(new Vec3(2, 8, 1), fading.AnkleTarget);
            Assert.AreEqual(0.4, fading.ContactWeight, Tolerance);
            FootLock.Step(ref state, 0, neutral, new Vec3(5, 9, 1), 1);
            Assert.AreEqual(0, state.Locked);
            FootPlantGoal easingIn = FootLock.Step(ref state, 0.3, neutral, new Vec3(7, 9, 3), 1);
            Assert.AreEqual(new Vec3(7, 8, 3), easingIn.AnkleTarget, "before the lock only the height is corrected");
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
                    HipPosition = hip, KneePosition = knee, AnklePosition = ankle, ToePosition = ankle + new Vec3(0, -8, 15),
                    HipRotation = Quat.Identity, KneeRotation = Quat.Identity, AnkleRotation = Quat.Identity,
                };
                FootPlantGoal goal = FootLock.Step(ref state, 1, new Vec3(0, 10, 0), ankle, 1);
                FootPlantSolver.Solve(pose, goal, FootPlantSettings.Default, out LegCorrection corrected);
                if (f == 0) planted = corrected.AnklePosition;
                Assert.That(Vec3.Distance(corrected.AnklePosition, planted), Is.LessThan(StanceToleranceCm), $"frame {f}");
                Assert.AreEqual(Vec3.Distance(hip, knee), Vec3.Distance(hip, corrected.KneePosition), 1e-9, "the thigh keeps its length");
            }
        }

        // Root motion scaled to a shorter stride (the elderly style) moves the character less than the clip's legs push:
        // the neutral ankle then slides in world space during a stance. The lock holds the styled foot where it landed.
        [Test]
        public void Stance_HoldsItsWorldPlace_WhenTheNeutralFootSlides()
        {
            var state = new FootLockState();
            FootPlantGoal first = FootLock.Step(ref state, 1, new Vec3(0, 8, 0), new Vec3(2, 9, 1), 1);
            for (int f = 1; f < 20; f++)
            {
                FootPlantGoal goal = FootLock.Step(ref state, 1, new Vec3(0, 8, -1.0 * f), new Vec3(2, 9, 1 - 1.0 * f), 1);
                Assert.AreEqual(first.AnkleTarget, goal.AnkleTarget, $"frame {f}: the place it locked, not the neutral foot's slide");
            }
        }
    }
}

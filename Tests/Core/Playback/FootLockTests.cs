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

        // A foot locked while its animation slides on at 30 cm/s (1 cm a frame at 30 fps), then let go 10 cm behind it: the
        // lock's offset is inertialised (Inertialization, orangeduck's decay_spring_damper_exact), so the released foot
        // leaves from the lock's place with the lock's speed (zero) and catches up by a critically damped decay. Worked
        // out for this case: the old rule (offset held, weight eased 0.84, 0.5, 0.16 over 3 frames) stepped 2.6, 4.4, 4.4
        // and 2.6 cm; the decay with a 0.1 s half-life steps 1.16 cm first and 2.71 cm at most.
        [Test]
        public void Release_LeavesFromRest_AndDecaysOntoTheAnimation()
        {
            var state = new FootLockState();
            var up = new Vec3(0, 1, 15);
            Vec3 Ankle(int f) => new Vec3(2 + f, 9, 1);
            Vec3 lockedAt = default, previous = default;
            for (int f = 0; f <= 10; f++)
            {
                FootPlantGoal g = Step(ref state, 1, Ankle(f), Ankle(f) + up);
                if (f == 0) lockedAt = g.AnkleTarget;
                previous = g.AnkleTarget;
            }
            Assert.AreEqual(lockedAt, previous, "held for the whole stance");
            double firstStep = 0, largest = 0;
            for (int f = 11; f <= 40; f++)
            {
                FootPlantGoal g = Step(ref state, 0, Ankle(f), Ankle(f) + up);
                Vec3 ankle = Ankle(f), target = ankle + (g.AnkleTarget - ankle) * g.ContactWeight; // what the IK's blend reaches
                double stepLength = Vec3.Distance(target, previous);
                if (f == 11) firstStep = stepLength;
                largest = Math.Max(largest, stepLength);
                previous = target;
            }
            TestContext.WriteLine($"first released step {firstStep:F3} cm, largest {largest:F3} cm; animation 1 cm/frame");
            Assert.That(firstStep, Is.LessThan(1.3), "half the old first step (2.6 cm)");
            Assert.That(largest, Is.LessThan(3.0), "the old largest step was 4.4 cm");
            Assert.AreEqual(0, state.Locked);
            Assert.AreEqual(Ankle(40).X, previous.X, 0.01, "back on the animation after a second (10 half-lives)");
        }

        // The same release at 30 and 60 fps: the closed-form decay follows one curve in time, whatever the frame rate.
        [Test]
        public void Release_FollowsOneCurveInTime_At30And60Fps()
        {
            double At(double fps, double seconds)
            {
                var state = new FootLockState();
                var up = new Vec3(0, 1, 15);
                int stance = (int)Math.Round(0.5 * fps), frames = (int)Math.Round((0.5 + seconds) * fps);
                FootPlantGoal g = default;
                for (int f = 0; f <= frames; f++)
                {
                    var ankle = new Vec3(30 * f / fps, 9, 0); // 30 cm/s
                    g = FootLock.Step(ref state, default, f <= stance ? 1 : 0, NeutralAnkle, NeutralToe, ankle, ankle + up, LegLengthCm, 1 / fps, 1, out _);
                }
                return g.AnkleTarget.X - 30 * frames / fps;
            }
            foreach (double t in new[] { 0.1, 0.2, 0.4 })
                Assert.AreEqual(At(30, t), At(60, t), 0.05 * Math.Abs(At(30, t)) + 1e-3, $"offset left {t} s after the release, cm");
        }

        // orangeduck's unlock radius: an animation that drags the foot further than a quarter of the leg from its lock
        // lets go (inertialised, as at a contact's end) and stays free until the contact ends; the next contact locks anew.
        [Test]
        public void UnlockRadius_LetsGoOfAFootTheAnimationDragsAway_AndTheNextContactLocksAgain()
        {
            var state = new FootLockState();
            var up = new Vec3(0, 1, 15);
            int unlockedAt = -1;
            for (int f = 0; f < 40; f++)
            {
                var ankle = new Vec3(2 * f, 9, 0); // 2 cm a frame: 22.5 cm (0.25 x 90) is passed after 12 frames
                Step(ref state, 1, ankle, ankle + up);
                if (state.Locked == 0 && unlockedAt < 0)
                {
                    unlockedAt = f;
                    Assert.AreEqual(0, state.HasContactStep, "the step that breaks the lock is a jump, not skate for the root to follow");
                }
                else if (unlockedAt < 0 && f > 0)
                {
                    Assert.AreEqual(1, state.HasContactStep, $"frame {f}: the locked heel's step is measured");
                    Assert.AreEqual(2.0, state.ContactStepX, Tolerance, $"frame {f}: what the root correction reads");
                }
            }
            Assert.AreEqual(12, unlockedAt, "let go on the first frame beyond the radius");
            Assert.AreEqual(0, state.Locked, "stays free while the same contact lasts");
            Step(ref state, 0, new Vec3(80, 9, 0), new Vec3(80, 9, 0) + up);
            Step(ref state, 1, new Vec3(81, 9, 0), new Vec3(81, 9, 0) + up);
            Assert.AreEqual(1, state.Locked, "a new contact locks");
        }

        // A heel still sliding 2 cm a frame as the contact weight goes 0.5, 0.84 (the eased frame before a stance at 30 fps),
        // 1: the weight reached LockWeight (0.9) three eighths of the way into the last frame, so the lock holds the heel
        // where it was then, 1.25 cm behind its animation, and keeps it there. Before, the lock held it where it was at the
        // frame's end, after the whole step (the largest planted steps left on held-out walks, up to 2.2 cm/frame).
        [Test]
        public void Lock_BeginsWhereTheWeightCrossedItsLevel_BetweenTheFrames()
        {
            var state = new FootLockState();
            var up = new Vec3(0, -2, 15); // heel 1 cm above its floor (8), toe 4 cm above its (3): the heel is the lower point
            double[] weights = { 0.5, 0.84, 1, 1, 1 };
            double heldX = 4 - (1 - (FootLock.LockWeight - 0.84) / (1 - 0.84)) * 2;
            Assert.AreEqual(2.75, heldX, Tolerance, "the crossing's place: 0.375 of the way from x = 2 to x = 4");
            for (int f = 0; f < weights.Length; f++)
            {
                var ankle = new Vec3(2 * f, 9, 0);
                FootPlantGoal goal = Step(ref state, weights[f], ankle, ankle + up);
                if (f < 2) { Assert.AreEqual(0, state.Locked, $"frame {f}: not yet locked"); continue; }
                Assert.AreEqual(1, state.Locked, $"frame {f}");
                Assert.AreEqual(heldX, goal.AnkleTarget.X, 1e-9, $"frame {f}: held where the weight crossed 0.9");
                Assert.AreEqual(0.0, goal.AnkleTarget.Z, 1e-9, $"frame {f}");
            }
        }

        // The floor follows the ground: after a stance on a 10 cm step up, a foot below the new level is lifted onto it
        // (the old rule kept the lowest level ever seen, so it stayed 10 cm lower); Reset forgets the floor (a rebind).
        [Test]
        public void Floor_FollowsTheGroundUp_AndResetForgetsIt()
        {
            var state = new FootLockState();
            var step = new Vec3(0, 10, 0);
            for (int f = 0; f < 3; f++) FootLock.Step(ref state, default, 1, NeutralAnkle, NeutralToe, new Vec3(0, 9, 0), new Vec3(0, 4, 15), LegLengthCm, Dt, 1, out _);
            FootLock.Step(ref state, default, 0, NeutralAnkle, NeutralToe, new Vec3(0, 20, 0), new Vec3(0, 20, 15), LegLengthCm, Dt, 1, out _);
            for (int f = 0; f < 3; f++)
                FootLock.Step(ref state, default, 1, NeutralAnkle + step, NeutralToe + step, new Vec3(50, 19, 0), new Vec3(50, 14, 15), LegLengthCm, Dt, 1, out _);
            FootPlantGoal sunk = FootLock.Step(ref state, default, 0, NeutralAnkle + step, NeutralToe + step, new Vec3(90, 19, 0), new Vec3(90, 12.5, 15), LegLengthCm, Dt, 1, out _);
            Assert.AreEqual(19.5, sunk.AnkleTarget.Y, 1e-9, "the toe 0.5 cm below the upper floor (13 cm) is lifted onto it");
            FootLock.Reset(ref state);
            FootPlantGoal fresh = FootLock.Step(ref state, default, 0, NeutralAnkle, NeutralToe, new Vec3(0, 1, 0), new Vec3(0, -4, 15), LegLengthCm, Dt, 1, out _);
            Assert.AreEqual(new Vec3(0, 1, 0), fresh.AnkleTarget, "no floor after a reset: nothing to lift onto");
            Assert.AreEqual(0.0, fresh.ContactWeight, 0.0);
        }

        // One ground for both feet: a foot whose neutral stood 0.15 cm lower than the other's (one rig's feet) is lifted
        // to the other's level; a foot a stair lower (15 cm, beyond a hundredth of the leg) keeps its own.
        [TestCase(0.15, 0.15)]
        [TestCase(15.0, 0.0)]
        public void Floors_WithinAHundredthOfTheLeg_AreOneGround(double otherHigherBy, double expectedLift)
        {
            var other = new FootLockState();
            var up = new Vec3(0, otherHigherBy, 0);
            FootLock.Step(ref other, default, 1, NeutralAnkle + up, NeutralToe + up, new Vec3(0, 20, 0), new Vec3(0, 20, 15), LegLengthCm, Dt, 1, out _);
            FootLock.Step(ref other, default, 0, NeutralAnkle + up, NeutralToe + up, new Vec3(0, 30, 0), new Vec3(0, 30, 15), LegLengthCm, Dt, 1, out _);
            var state = new FootLockState();
            FootLock.Step(ref state, other, 1, NeutralAnkle, NeutralToe, new Vec3(0, 9, 0), new Vec3(0, 4, 15), LegLengthCm, Dt, 1, out _);
            FootPlantGoal g = FootLock.Step(ref state, other, 0, NeutralAnkle, NeutralToe, new Vec3(40, 8, 0), new Vec3(40, 3, 15), LegLengthCm, Dt, 1, out _);
            Assert.AreEqual(8 + expectedLift, g.AnkleTarget.Y, 1e-9);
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

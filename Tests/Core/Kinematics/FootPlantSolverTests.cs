using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    public class FootPlantSolverTests
    {
        const double ReachToleranceCm = 0.01;

        // Frame 60 of the neutral walk: the left foot mid-stance.
        static LegPose NeutralPose(int frame, LegJoints leg)
        {
            MotionClip clip = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            var p = new Vec3[clip.Skeleton.JointCount];
            var q = new Quat[clip.Skeleton.JointCount];
            ForwardKinematics.World(clip.Skeleton, clip.Frame(frame), p, q);
            return new LegPose
            {
                HipPosition = p[leg.Hip], KneePosition = p[leg.Knee], AnklePosition = p[leg.Ankle], ToePosition = p[leg.Toe],
                HipRotation = q[leg.Hip], KneeRotation = q[leg.Knee], AnkleRotation = q[leg.Ankle],
            };
        }

        static LegJoints LeftLeg => LegDetection.Detect(KinematicsTestData.Clip(KinematicsTestData.Neutral).Skeleton).Left;

        [Test]
        public void Solve_PlantedTarget_IsReached_FootOrientationKept()
        {
            LegPose pose = NeutralPose(60, LeftLeg);
            var goal = new FootPlantGoal { AnkleTarget = pose.AnklePosition + new Vec3(1.5, 0.5, -2), ContactWeight = 1 };
            FootPlantSolver.Solve(pose, goal, FootPlantSettings.Default, out LegCorrection result);
            Assert.AreEqual(0, Vec3.Distance(result.AnklePosition, goal.AnkleTarget), ReachToleranceCm);
            Assert.That(result.AnkleRotation, Is.EqualTo(pose.AnkleRotation));
            Assert.AreEqual(Vec3.Distance(pose.HipPosition, pose.KneePosition), Vec3.Distance(pose.HipPosition, result.KneePosition), 1e-9);
            // The knee stays forward, as animated: on the toes' side of the hip-ankle line.
            Vec3 axis = (result.AnklePosition - pose.HipPosition).Normalized();
            Vec3 knee = result.KneePosition - pose.HipPosition, toes = pose.ToePosition - pose.AnklePosition;
            Assert.That(Vec3.Dot(knee - axis * Vec3.Dot(knee, axis), toes - axis * Vec3.Dot(toes, axis)), Is.GreaterThan(0));
        }

        [Test]
        public void Solve_ZeroWeight_ReturnsAnimatedLeg()
        {
            LegPose pose = NeutralPose(60, LeftLeg);
            var goal = new FootPlantGoal { AnkleTarget = pose.AnklePosition + new Vec3(5, 0, 0), ContactWeight = 0 };
            FootPlantSolver.Solve(pose, goal, FootPlantSettings.Default, out LegCorrection result);
            Assert.That(result.HipRotation, Is.EqualTo(pose.HipRotation));
            Assert.That(result.KneeRotation, Is.EqualTo(pose.KneeRotation));
            Assert.That(result.AnklePosition, Is.EqualTo(pose.AnklePosition));
        }

        [Test]
        public void Solve_StraightAnimatedLeg_BendsKneeTowardToes()
        {
            // Straight leg, toes forward (+Z): a closer target must bend the knee forward, never backward or sideways.
            var pose = new LegPose
            {
                HipPosition = new Vec3(10, 90, 0), KneePosition = new Vec3(10, 50, 0), AnklePosition = new Vec3(10, 8, 0),
                ToePosition = new Vec3(10, 3, 14), HipRotation = Quat.Identity, KneeRotation = Quat.Identity, AnkleRotation = Quat.Identity,
            };
            var goal = new FootPlantGoal { AnkleTarget = new Vec3(10, 14, 3), ContactWeight = 1 };
            FootPlantSolver.Solve(pose, goal, FootPlantSettings.Default, out LegCorrection result);
            Assert.That(result.KneePosition.Z, Is.GreaterThan(5));
            Assert.AreEqual(10.0, result.KneePosition.X, 1e-6);
            Assert.AreEqual(0, Vec3.Distance(result.AnklePosition, goal.AnkleTarget), ReachToleranceCm);
        }

        [Test]
        public void Solve_AllocatesNothing()
        {
            LegJoints left = LeftLeg, right = LegDetection.Detect(KinematicsTestData.Clip(KinematicsTestData.Neutral).Skeleton).Right;
            LegPose poseLeft = NeutralPose(60, left), poseRight = NeutralPose(60, right);
            var goalLeft = new FootPlantGoal { AnkleTarget = poseLeft.AnklePosition + new Vec3(0.7, 0, -1.1), ContactWeight = 1 };
            var goalRight = new FootPlantGoal { AnkleTarget = poseRight.AnklePosition + new Vec3(-0.4, 0.2, 0.9), ContactWeight = 0.6 };
            FootPlantSettings settings = FootPlantSettings.Default;
            double sink = 0;
            // Speed is measured in the benchmarks (Packages/MotionStyle.Benchmarks), never here; this checks allocations only.
            const int frames = 20000;
            long allocated = SteadyStateAllocation.OfBatch(() =>
            {
                for (int i = 0; i < frames; i++) sink += SolveBoth(poseLeft, poseRight, goalLeft, goalRight, settings);
            });
            TestContext.WriteLine($"allocated {allocated} bytes over {frames} two-leg solves (checksum {sink:F1})");
            Assert.That(allocated, Is.EqualTo(0));
        }

        static double SolveBoth(in LegPose left, in LegPose right, in FootPlantGoal goalLeft, in FootPlantGoal goalRight, in FootPlantSettings settings)
        {
            FootPlantSolver.Solve(left, goalLeft, settings, out LegCorrection a);
            FootPlantSolver.Solve(right, goalRight, settings, out LegCorrection b);
            return a.AnklePosition.Y + b.AnklePosition.Y;
        }

    }
}

using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Motion
{
    public class ForwardKinematicsTests
    {
        const double Exact = 1e-9; // hand-worked values are exact; only rounding of sin/cos remains

        static Vec3 EndSite(MotionClip clip, int frame)
        {
            var p = new Vec3[2];
            var q = new Quat[2];
            ForwardKinematics.World(clip.Skeleton, clip.Frame(frame), p, q);
            return ForwardKinematics.EndSitePosition(clip.Skeleton, 1, p[1], q[1]);
        }

        static void AssertVec(Vec3 expected, Vec3 actual) =>
            Assert.AreEqual(0.0, Vec3.Distance(expected, actual), Exact, $"expected {expected}, got {actual}");

        [TestCase(0, 11, 2, 3, 11, 7, 3)]     // rest: child 10 along X, end 5 above it
        [TestCase(1, 1, 12, 3, -4, 12, 3)]    // root Z 90: X goes to Y, Y to -X
        [TestCase(2, 1, 2, -7, 6, 2, -7)]     // root Y 90 (X to -Z), then child X 90 (Y to Z, and Z to X through the root)
        public void World_TinyChain_MatchesHandWorkedPositions(int frame, double cx, double cy, double cz, double ex, double ey, double ez)
        {
            MotionClip clip = BvhReader.Parse(TinyBvh.Text, "tiny.bvh");
            var p = new Vec3[2];
            var q = new Quat[2];
            ForwardKinematics.World(clip.Skeleton, clip.Frame(frame), p, q);
            AssertVec(new Vec3(1, 2, 3), p[0]);
            AssertVec(new Vec3(cx, cy, cz), p[1]);
            AssertVec(new Vec3(ex, ey, ez), EndSite(clip, frame));
        }

        [Test]
        public void Rotations_ComposeIntrinsicallyInListedOrder()
        {
            // Zrotation 90 then Xrotation 90, intrinsic: R = Rz * Rx, so (0,1,0) -> Rx -> (0,0,1) -> Rz -> (0,0,1).
            // The extrinsic reading (Rx * Rz) would give (-1,0,0).
            Quat q = Euler.ToQuat(new[] { 2, 0 }, new[] { 90.0, 90.0 });
            AssertVec(new Vec3(0, 0, 1), q.Rotate(new Vec3(0, 1, 0)));
        }

        [Test]
        public void PositionChannels_ReplaceTheOffset()
        {
            MotionClip clip = BvhReader.Parse(TinyBvh.Text.Replace("OFFSET 0 0 0", "OFFSET 50 50 50"), "tiny.bvh");
            var p = new Vec3[2];
            var q = new Quat[2];
            ForwardKinematics.World(clip.Skeleton, clip.Frame(0), p, q);
            AssertVec(new Vec3(1, 2, 3), p[0]);
        }

        [Test]
        public void RealWalk_FeetTouchTheFloorInStance()
        {
            MotionClip clip = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh"));
            Skeleton s = clip.Skeleton;
            int[] feet = { s.IndexOf("Toes_L"), s.IndexOf("Toes_R"), s.IndexOf("Foot_L"), s.IndexOf("Foot_R") };
            Vec3[] world = ForwardKinematics.WorldPositions(clip);
            double minToe = double.MaxValue;
            int nearFloor = 0;
            for (int f = 0; f < clip.FrameCount; f++)
            {
                double lowest = double.MaxValue;
                foreach (int j in feet) lowest = Math.Min(lowest, world[f * s.JointCount + j].Y);
                minToe = Math.Min(minToe, lowest);
                if (lowest < 8.0) nearFloor++;
            }
            double hips = world[s.IndexOf("Hips")].Y;
            TestContext.WriteLine($"lowest foot point {minToe:F2} cm; some foot within 8 cm of y=0 in {100.0 * nearFloor / clip.FrameCount:F0}% of frames; hips {hips:F1} cm");
            Assert.That(minToe, Is.InRange(-3.0, 8.0), "the floor is at y = 0 in these takes");
            Assert.Greater(nearFloor, 0.9 * clip.FrameCount, "a walk always has a foot on the ground");
            Assert.That(hips, Is.InRange(80.0, 110.0), "hip height of an adult");
        }

        [Test]
        public void ParentWorldRotation_ComposesTheAncestors_IdentityForTheRoot()
        {
            MotionClip clip = BvhReader.Parse(TinyBvh.Text, "tiny.bvh");
            // Frame 2: the root turns 90 degrees about Y (X to -Z); the child's own X 90 is not its parent's.
            Quat parent = ForwardKinematics.ParentWorldRotation(clip.Skeleton, clip.Frame(2), 1);
            AssertVec(new Vec3(0, 0, -1), parent.Rotate(new Vec3(1, 0, 0)));
            AssertVec(new Vec3(0, 1, 0), parent.Rotate(new Vec3(0, 1, 0)));
            Assert.AreEqual(Quat.Identity, ForwardKinematics.ParentWorldRotation(clip.Skeleton, clip.Frame(2), 0));
        }

        [Test]
        public void HeadingTwist_IsTheTurnAboutUp()
        {
            Quat yaw = Quat.FromAxisAngle(Vec3.Up, 40 * Math.PI / 180);
            Quat pitch = Quat.FromAxisAngle(new Vec3(1, 0, 0), 30 * Math.PI / 180);
            Quat twist = ForwardKinematics.HeadingTwist(yaw * pitch);
            Assert.AreEqual(0, Quat.AngleBetween(yaw, twist), Exact, "a pitch after a yaw leaves the heading the yaw");
            Assert.AreEqual(0, Quat.AngleBetween(Quat.Identity, ForwardKinematics.HeadingTwist(pitch)), Exact, "no yaw, no heading");
            Assert.AreEqual(Quat.Identity, ForwardKinematics.HeadingTwist(Quat.FromAxisAngle(new Vec3(1, 0, 0), Math.PI)), "upside down: no heading");
        }
    }
}

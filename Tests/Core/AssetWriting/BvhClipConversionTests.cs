using System;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.AssetWriting
{
    public class BvhClipConversionTests
    {
        // Values are doubles end to end; 1e-12 is rounding of a few products.
        const double Exact = 1e-12;
        // The brief's bar for world positions, metres (a micrometre; the Bandai files' rounding is a tenth of that).
        const double PositionToleranceMetres = 1e-6;
        static readonly double Half = Math.Sqrt(0.5);

        // Root at (100, 50, 20) cm turned 90 degrees about BVH +Z; Arm 10 cm along the root's X with position channels
        // equal to its OFFSET (so no position curves); Tip 5 cm along Arm's Y with no channels at all. Frame 1 writes
        // the same root turn as Zrotation -270, whose quaternion is the negative of frame 0's.
        const string Text =
@"HIERARCHY
ROOT Root
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Arm
  {
    OFFSET 10 0 0
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    JOINT Tip
    {
      OFFSET 0 5 0
      CHANNELS 0
      End Site
      {
        OFFSET 0 1 0
      }
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.04
100 50 20 90 0 0 10 0 0 0 0 0
100 50 20 -270 0 0 10 0 0 0 0 0
";

        static BvhClipConversion Hand() => BvhClipConversion.Convert(BvhReader.Parse(Text, "hand.bvh", "hand"));

        [Test]
        public void ZRotation90_BecomesNinetyDegreesAboutMinusZ_InUnity()
        {
            // BVH Rz(90): q = (cos 45, 0, 0, sin 45). Mirroring X maps it to (w, x, -y, -z) = (0.7071, 0, 0, -0.7071),
            // i.e. Unity's Quaternion.AngleAxis(90, Vector3.back) = Quaternion.Euler(0, 0, -90), (x, y, z, w) =
            // (0, 0, -0.7071, 0.7071). Check by hand: BVH Rz(90) takes BVH +X (Unity -X) to BVH +Y (Unity +Y), so in
            // Unity it must take +X to -Y, which a right-hand-rule turn of 90 degrees about -Z does.
            BvhJointCurves root = Hand().Joints[0];
            Assert.AreEqual(0.0, root.RotationKeys(0)[0], Exact);
            Assert.AreEqual(0.0, root.RotationKeys(1)[0], Exact);
            Assert.AreEqual(-Half, root.RotationKeys(2)[0], Exact);
            Assert.AreEqual(Half, root.RotationKeys(3)[0], Exact);
            Vec3 x = root.LocalRotation(0).Rotate(Vec3.UnitX);
            Assert.AreEqual(0.0, x.X, Exact);
            Assert.AreEqual(-1.0, x.Y, Exact);
            Assert.AreEqual(0.0, x.Z, Exact);
        }

        [Test]
        public void Positions_AreMirroredInX_AndInMetres()
        {
            BvhClipConversion c = Hand();
            BvhJointCurves root = c.Joints[0], arm = c.Joints[1], tip = c.Joints[2];
            // Root: channels (100, 50, 20) cm -> (-1, 0.5, 0.2) m.
            Assert.That(root.HasPositions);
            Assert.AreEqual(-1.0, root.PositionKeys(0)[0], Exact);
            Assert.AreEqual(0.5, root.PositionKeys(1)[0], Exact);
            Assert.AreEqual(0.2, root.PositionKeys(2)[0], Exact);
            // Rest positions: OFFSETs (10, 0, 0) and (0, 5, 0) cm -> (-0.1, 0, 0) and (0, 0.05, 0) m.
            Assert.AreEqual(-0.1, arm.RestPosition.X, Exact);
            Assert.AreEqual(0.05, tip.RestPosition.Y, Exact);
            // World, worked by hand: Arm = root + Rz90 (-0.1, 0, 0) = (-1, 0.6, 0.2); Tip = Arm + Rz90 (0, 0.05, 0) =
            // (-0.95, 0.6, 0.2); in BVH (100, 60, 20) and (95, 60, 20) cm, mirrored and scaled: the same.
            Vec3[] world = WorldPositions(c, 0);
            AssertClose(new Vec3(-1, 0.6, 0.2), world[1], Exact);
            AssertClose(new Vec3(-0.95, 0.6, 0.2), world[2], Exact);
        }

        [Test]
        public void Curves_GoToJointsThatNeedThem()
        {
            BvhClipConversion c = Hand();
            Assert.That(c.Joints[0].HasPositions && c.Joints[0].HasRotations);
            Assert.That(c.Joints[1].HasPositions, Is.False, "position channels equal to the OFFSET need no curves");
            Assert.That(c.Joints[1].HasRotations);
            Assert.That(c.Joints[2].HasPositions || c.Joints[2].HasRotations, Is.False, "a joint without channels is not animated");
            Assert.AreEqual(3 + 4 + 4, c.CurveCount);
            Assert.AreEqual("Root/Arm/Tip", c.Joints[2].Path);
            Assert.AreEqual(25.0, c.FrameRate, 0.0);
            Assert.AreEqual(0.04, c.DurationSeconds, Exact);
        }

        [Test]
        public void QuaternionSigns_StayContinuous_WhenTheFileWritesTheOtherCover()
        {
            // Frame 1's Zrotation -270 is the same turn with the opposite quaternion sign; the keys must not flip.
            BvhJointCurves root = Hand().Joints[0];
            for (int k = 0; k < 4; k++)
                Assert.AreEqual(root.RotationKeys(k)[0], root.RotationKeys(k)[1], Exact, "component " + k);
        }

        [Test]
        public void Mirror_RespectsComposition()
        {
            var random = new Random(7);
            for (int i = 0; i < 100; i++)
            {
                Quat a = RandomRotation(random), b = RandomRotation(random);
                Quat left = BvhClipConversion.ToUnityRotation(a * b);
                Quat right = BvhClipConversion.ToUnityRotation(a) * BvhClipConversion.ToUnityRotation(b);
                Assert.AreEqual(1.0, Math.Abs(Quat.Dot(left, right)), 1e-12);
                // And it acts as the mirror: M R v = R' M v.
                var v = new Vec3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5);
                Vec3 mirrored = BvhClipConversion.ToUnityPosition(a.Rotate(v), 1);
                AssertClose(mirrored, BvhClipConversion.ToUnityRotation(a).Rotate(BvhClipConversion.ToUnityPosition(v, 1)), 1e-12);
            }
        }

        [Test]
        public void ShippedClip_HasNoSignFlips_AndKeepsEveryRotation()
        {
            MotionClip clip = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh"));
            BvhClipConversion c = BvhClipConversion.Convert(clip);
            int rawFlips = 0;
            for (int j = 0; j < c.Joints.Count; j++)
            {
                BvhJointCurves joint = c.Joints[j];
                if (!joint.HasRotations) continue;
                Quat previousRaw = Quat.Identity;
                for (int f = 0; f < c.FrameCount; f++)
                {
                    Quat q = joint.LocalRotation(f);
                    Quat raw = BvhClipConversion.ToUnityRotation(ForwardKinematics.LocalRotation(clip.Skeleton, clip.Frame(f), j));
                    Assert.AreEqual(1.0, Math.Abs(Quat.Dot(q, raw)), 1e-12, $"{joint.Name} frame {f} is another rotation");
                    if (f > 0)
                        Assert.That(Quat.Dot(q, joint.LocalRotation(f - 1)), Is.GreaterThanOrEqualTo(0.0), $"{joint.Name} flips at frame {f}");
                    if (f > 0 && Quat.Dot(raw, previousRaw) < 0) rawFlips++;
                    previousRaw = raw;
                }
            }
            // The file's Euler angles do cross the quaternion cover, so the test above is not vacuous.
            Assert.That(rawFlips, Is.GreaterThan(0));
        }

        [Test]
        public void ShippedClip_ConvertedForwardKinematics_IsTheBvhMirroredInX()
        {
            MotionClip clip = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh"));
            BvhClipConversion c = BvhClipConversion.Convert(clip);
            Vec3[] bvh = ForwardKinematics.WorldPositions(clip);
            int joints = clip.Skeleton.JointCount;
            double worst = 0;
            for (int f = 0; f < clip.FrameCount; f++)
            {
                Vec3[] unity = WorldPositions(c, f);
                for (int j = 0; j < joints; j++)
                {
                    Vec3 expected = BvhClipConversion.ToUnityPosition(bvh[f * joints + j], 0.01);
                    worst = Math.Max(worst, Vec3.Distance(expected, unity[j]));
                }
            }
            Assert.That(worst, Is.LessThan(PositionToleranceMetres));
        }

        [Test]
        public void ShippedClip_AnimatesTheHipsPosition_AndEveryRotatedJoint()
        {
            BvhClipConversion c = BvhClipConversion.Convert(BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh")));
            Assert.AreEqual(22, c.Joints.Count);
            Assert.AreEqual(273, c.FrameCount);
            Assert.AreEqual(30.0, c.FrameRate, 0.0);
            foreach (BvhJointCurves j in c.Joints)
            {
                Assert.That(j.HasRotations, j.Name);
                Assert.AreEqual(j.Name == "Hips", j.HasPositions, j.Name);
            }
            Assert.AreEqual(3 + 22 * 4, c.CurveCount);
        }

        [Test]
        public void NonPositiveScale_Throws()
        {
            MotionClip clip = BvhReader.Parse(Text, "hand.bvh");
            Assert.Throws<ArgumentOutOfRangeException>(() => BvhClipConversion.Convert(clip, 0));
            Assert.Throws<ArgumentOutOfRangeException>(() => BvhClipConversion.Convert(clip, double.NaN));
        }

        // World positions from the converted local transforms, the importer's root object at the origin unrotated.
        static Vec3[] WorldPositions(BvhClipConversion c, int frame)
        {
            int n = c.Joints.Count;
            var positions = new Vec3[n];
            var rotations = new Quat[n];
            for (int j = 0; j < n; j++)
            {
                BvhJointCurves joint = c.Joints[j];
                Vec3 local = joint.LocalPosition(frame);
                Quat rotation = joint.LocalRotation(frame);
                if (joint.Parent < 0)
                {
                    positions[j] = local;
                    rotations[j] = rotation;
                }
                else
                {
                    positions[j] = positions[joint.Parent] + rotations[joint.Parent].Rotate(local);
                    rotations[j] = rotations[joint.Parent] * rotation;
                }
            }
            return positions;
        }

        static Quat RandomRotation(Random random) =>
            new Quat(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5).Normalized();

        static void AssertClose(Vec3 expected, Vec3 actual, double tolerance) =>
            Assert.That(Vec3.Distance(expected, actual), Is.LessThanOrEqualTo(tolerance), $"expected {expected}, got {actual}");
    }
}

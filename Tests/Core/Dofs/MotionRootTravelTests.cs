using System;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Dofs
{
    /// <summary>
    /// Clips of one analysis that carry their travel on different joints (the Bandai neutral run on <c>joint_Root</c>, the
    /// styled runs on <c>Hips</c>) give the same DOFs: built from one real walk by moving its travel onto the top joint.
    /// </summary>
    public class MotionRootTravelTests
    {
        // Both clips hold the same world pose up to float rounding of the split (cm) and of the Euler round trip (degrees).
        const double SameDofTolerance = 1e-6;
        // The split is meant to matter: the hips of the top-joint clip move less than this share of the walk's travel
        // (10 m; what is left is the walk's speed variation about the straight line, 86 cm).
        const double InPlaceHipsShare = 0.1;

        static MotionClip Walk() => BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh"));

        /// <summary>
        /// <paramref name="walk"/> with its hips' horizontal path split: the straight line from the first frame's hips to
        /// the last's goes onto the top joint (turned by <paramref name="topYawDegrees"/>, constant), the rest stays on the
        /// hips, expressed in the top joint's frame so the world pose is the walk's.
        /// </summary>
        static MotionClip TravelOnTopJoint(MotionClip walk, double topYawDegrees)
        {
            Skeleton s = walk.Skeleton;
            int top = 0, hips = s.IndexOf("Hips");
            var values = (double[])walk.Values.Clone();
            var clip = new MotionClip(walk.Name + "_top", s, walk.FrameRate, walk.FrameCount, values);
            Vec3 start = ForwardKinematics.LocalTranslation(s, walk.Frame(0), hips);
            Vec3 end = ForwardKinematics.LocalTranslation(s, walk.Frame(walk.FrameCount - 1), hips);
            Quat yaw = Quat.FromAxisAngle(Vec3.Up, topYawDegrees * Math.PI / 180);
            Span<double> angles = stackalloc double[3];
            Span<double> previous = stackalloc double[3];
            for (int f = 0; f < walk.FrameCount; f++)
            {
                double u = f / (walk.FrameCount - 1.0);
                Vec3 travel = new Vec3(start.X + u * (end.X - start.X), 0, start.Z + u * (end.Z - start.Z));
                Span<double> frame = clip.Frame(f);
                frame[s.PositionChannel(top, 0)] = travel.X;
                frame[s.PositionChannel(top, 2)] = travel.Z;
                Vec3 local = yaw.Conjugate().Rotate(ForwardKinematics.LocalTranslation(s, walk.Frame(f), hips) - travel);
                for (int axis = 0; axis < 3; axis++) frame[s.PositionChannel(hips, axis)] = axis == 0 ? local.X : axis == 1 ? local.Y : local.Z;
                if (topYawDegrees == 0) continue;
                frame[s.RotationChannels(top)[s.RotationAxes(top).IndexOf(1)]] = topYawDegrees;
                ReadOnlySpan<int> rc = s.RotationChannels(hips);
                for (int i = 0; i < 3; i++) previous[i] = f == 0 ? walk[f, rc[i]] : clip[f - 1, rc[i]];
                Euler.FromQuat(yaw.Conjugate() * ForwardKinematics.LocalRotation(s, walk.Frame(f), hips), s.RotationAxes(hips), previous, angles);
                for (int i = 0; i < 3; i++) frame[rc[i]] = angles[i];
            }
            return clip;
        }

        [TestCase(0.0, TestName = "TravelOnTheTopJointOrOnTheHips_GivesTheSameDofs")]
        [TestCase(90.0, TestName = "TravelOnATurnedTopJointOrOnTheHips_GivesTheSameDofs")]
        public void SameDofs(double topYawDegrees)
        {
            MotionClip onHips = Walk();
            MotionClip onTop = TravelOnTopJoint(onHips, topYawDegrees);
            Skeleton s = onHips.Skeleton;
            int hips = s.IndexOf("Hips");
            Assert.AreEqual(0, MotionRoot.Find(onTop), "the constructed clip travels on the top joint");
            Assert.AreEqual(hips, MotionRoot.Find(onHips), "the walk travels on its hips");
            int hipsZ = s.PositionChannel(hips, 2);
            Assert.Less(Range(onTop, hipsZ), InPlaceHipsShare * Range(onHips, hipsZ), "the constructed clip's hips stay nearly in place");

            DofLayout layout = DofLayout.Create(new[] { onTop, onHips }, RotationMode.LogMap);
            Assert.AreEqual(hips, layout.MotionRoot, "one motion root for both: the deepest joint that carries travel");
            CollectionAssert.Contains(layout.DroppedChannels, "joint_Root.Zposition", "the top joint's travel is no DOF of its own");
            EncodedMotion a = DofEncoder.Encode(onHips, layout), b = DofEncoder.Encode(onTop, layout);
            CollectionAssert.AreEqual(a.Dofs.Names, b.Dofs.Names);
            for (int d = 0; d < a.Dofs.DofCount; d++)
                for (int f = 0; f < onHips.FrameCount; f++)
                    Assert.AreEqual(a.Dofs.Signals[d][f], b.Dofs.Signals[d][f], SameDofTolerance, $"{a.Dofs.Names[d]} at frame {f}");
            for (int f = 0; f < onHips.FrameCount; f++)
            {
                Assert.AreEqual(a.Root.X[f], b.Root.X[f], SameDofTolerance, $"root x at frame {f}");
                Assert.AreEqual(a.Root.Z[f], b.Root.Z[f], SameDofTolerance, $"root z at frame {f}");
                Assert.AreEqual(a.Root.HeadingDegrees[f], b.Root.HeadingDegrees[f], SameDofTolerance, $"heading at frame {f}");
            }
        }

        [Test]
        public void DecodingATopJointClip_PutsTheTravelOnTheMotionRoot_WorldPoseKept()
        {
            MotionClip onTop = TravelOnTopJoint(Walk(), 90);
            DofLayout layout = DofLayout.Create(new[] { onTop, Walk() }, RotationMode.LogMap);
            EncodedMotion e = DofEncoder.Encode(onTop, layout);
            MotionClip decoded = DofEncoder.Decode(e.Dofs, e.Root, layout, onTop, "decoded");
            Assert.AreEqual(layout.MotionRoot, MotionRoot.Find(decoded), "the decoded clip travels on the layout's motion root");
            Vec3[] before = ForwardKinematics.WorldPositions(onTop), after = ForwardKinematics.WorldPositions(decoded);
            int joints = onTop.Skeleton.JointCount;
            // Every joint from the hips down keeps its world position; the top joint itself now rests at the origin.
            for (int i = 0; i < before.Length; i++)
                if (i % joints >= layout.MotionRoot)
                    Assert.AreEqual(0, (before[i] - after[i]).Length, SameDofTolerance, $"frame {i / joints}, joint {i % joints}");
            for (int c = 0; c < 6; c++) Assert.AreEqual(0, Range(decoded, c), "the top joint's channels rest");
        }

        [Test]
        public void ClipWhoseAncestorsRest_IsReadAsItIs()
        {
            MotionClip walk = Walk();
            Assert.AreSame(walk, MotionRoot.CarriedBy(walk, walk.Skeleton.IndexOf("Hips")), "no copy, so no rounding: such clips encode exactly as before");
        }

        static double Range(MotionClip clip, int channel)
        {
            double min = double.PositiveInfinity, max = double.NegativeInfinity;
            for (int f = 0; f < clip.FrameCount; f++) { min = Math.Min(min, clip[f, channel]); max = Math.Max(max, clip[f, channel]); }
            return max - min;
        }
    }
}

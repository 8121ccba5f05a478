using System;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Dofs
{
    public class DofEncoderTests
    {
        const double PositionTolerance = 1e-6; // cm: encode/decode is exact up to trigonometric rounding

        static MotionClip Walk(string name = "dataset-2_walk_normal_001.bvh") => BvhReader.ReadFile(TestData.SampleClip(name));

        [Test]
        public void LogMapSignals_HaveNoWrapJumps_OnARealClip()
        {
            MotionClip clip = Walk();
            EncodedMotion e = DofEncoder.Encode(clip, DofLayout.Create(new[] { clip }, RotationMode.LogMap));
            double worst = 0;
            for (int d = 0; d < e.Dofs.DofCount; d++)
                for (int f = 1; f < e.Dofs.FrameCount; f++)
                    worst = Math.Max(worst, Math.Abs(e.Dofs.Signals[d][f] - e.Dofs.Signals[d][f - 1]));
            // Raw Euler channels of this clip jump by ~360 degrees; a walk's rotations move < 30 degrees per frame at 30 fps.
            Assert.Less(worst, 30.0);
        }

        [Test]
        public void RawEulerChannels_DoJump_SoTheTestAboveMeansSomething()
        {
            MotionClip clip = Walk();
            int jumps = 0;
            for (int c = 0; c < clip.ChannelCount; c++)
                for (int f = 1; f < clip.FrameCount; f++)
                    if (Math.Abs(clip[f, c] - clip[f - 1, c]) > 180) jumps++;
            Assert.Greater(jumps, 10);
        }

        [Test]
        public void DecodeOfEncode_ReproducesWorldPositions()
        {
            MotionClip clip = Walk();
            DofLayout layout = DofLayout.Create(new[] { clip }, RotationMode.LogMap);
            EncodedMotion e = DofEncoder.Encode(clip, layout);
            MotionClip back = DofEncoder.Decode(e.Dofs, e.Root, layout, clip, "back");
            Assert.Less(PoseDistance.Largest(clip, back), PositionTolerance);
            // and the Euler channels come back without new wrap jumps
            for (int c = 0; c < back.ChannelCount; c++)
                for (int f = 1; f < back.FrameCount; f++)
                    Assert.Less(Math.Abs(back[f, c] - back[f - 1, c]), 90.0, back.Skeleton.ChannelName(c));
        }

        [Test]
        public void ClipsWhoseEulerChannelsDifferBy360_GiveIdenticalDofs()
        {
            MotionClip clip = Walk();
            MotionClip shifted = clip.WithName("shifted");
            for (int f = 0; f < clip.FrameCount; f++)
                for (int c = 0; c < clip.ChannelCount; c++)
                    if (clip.Skeleton.ChannelName(c).EndsWith("rotation", StringComparison.Ordinal))
                        shifted.Values[f * clip.ChannelCount + c] += 360.0 * ((c % 3) - 1);
            DofLayout layout = DofLayout.Create(new[] { clip, shifted }, RotationMode.LogMap);
            EncodedMotion a = DofEncoder.Encode(clip, layout), b = DofEncoder.Encode(shifted, layout);
            for (int d = 0; d < a.Dofs.DofCount; d++)
                for (int f = 0; f < a.Dofs.FrameCount; f++)
                    Assert.AreEqual(a.Dofs.Signals[d][f], b.Dofs.Signals[d][f], 1e-7, a.Dofs.Names[d]);
        }

        [Test]
        public void Heading_IsLeftOutOfTheStyleDofs()
        {
            MotionClip clip = Walk();
            MotionClip turned = clip.WithName("turned");
            int hips = clip.Skeleton.IndexOf("Hips");
            // Turn the whole take by 180 degrees about world Y: the hips' world rotation is pre-multiplied.
            Span<double> angles = stackalloc double[3];
            for (int f = 0; f < clip.FrameCount; f++)
            {
                Span<double> frame = turned.Frame(f);
                ReadOnlySpan<int> rc = clip.Skeleton.RotationChannels(hips);
                Quat q = Quat.FromAxisAngle(Vec3.Up, Math.PI) * ForwardKinematics.LocalRotation(clip.Skeleton, frame, hips);
                Euler.FromQuat(q, clip.Skeleton.RotationAxes(hips), ReadOnlySpan<double>.Empty, angles);
                for (int i = 0; i < 3; i++) frame[rc[i]] = angles[i];
            }
            DofLayout layout = DofLayout.Create(new[] { clip, turned }, RotationMode.LogMap);
            EncodedMotion a = DofEncoder.Encode(clip, layout), b = DofEncoder.Encode(turned, layout);
            for (int d = 0; d < a.Dofs.DofCount; d++)
                Assert.AreEqual(a.Dofs.Signals[d][100], b.Dofs.Signals[d][100], 1e-6, a.Dofs.Names[d]);
            Assert.AreEqual(180.0, Math.Abs(Euler.NearestEquivalent(b.Root.HeadingDegrees[100] - a.Root.HeadingDegrees[100], 0)), 1e-6);
        }

        [Test]
        public void NearGimbalLock_SpineDofsDoNotDrift()
        {
            // The Bandai Spine sits near X = 88 degrees, where its Z and Y Euler channels drift apart by >1000 degrees.
            MotionClip clip = Walk();
            DofLayout layout = DofLayout.Create(new[] { clip }, RotationMode.LogMap);
            EncodedMotion e = DofEncoder.Encode(clip, layout);
            for (int axis = 0; axis < 3; axis++)
            {
                double[] s = e.Dofs.Signals[e.Dofs.IndexOf("Spine.r" + "xyz"[axis])];
                double min = double.MaxValue, max = double.MinValue;
                foreach (double v in s) { min = Math.Min(min, v); max = Math.Max(max, v); }
                Assert.Less(max - min, 40.0, "a walking spine moves a few degrees, never hundreds");
            }
        }

        [Test]
        public void ConstantChannels_AreDroppedAndReported()
        {
            MotionClip clip = Walk();
            DofLayout layout = DofLayout.Create(new[] { clip }, RotationMode.LogMap);
            CollectionAssert.Contains(layout.DroppedChannels, "Spine.Xposition");
            CollectionAssert.Contains(layout.Names, "Hips.height");
            CollectionAssert.DoesNotContain(layout.Names, "joint_Root.rx");
            Assert.AreEqual("Hips", clip.Skeleton.Joints[layout.MotionRoot].Name);
        }

        [Test]
        public void MismatchedSkeletons_AreRejectedWithTheReason()
        {
            MotionClip clip = Walk();
            MotionClip tiny = BvhReader.Parse(Motion.TinyBvh.Text, "tiny.bvh");
            var e = Assert.Throws<ArgumentException>(() => DofLayout.Create(new[] { clip, tiny }, RotationMode.LogMap))!;
            StringAssert.Contains("joint counts differ", e.Message);
        }

        [Test]
        public void Resample_KeepsDurationAndPose()
        {
            MotionClip clip = Walk();
            MotionClip at60 = ClipResampling.Resample(clip, 60);
            Assert.AreEqual(2 * (clip.FrameCount - 1) + 1, at60.FrameCount);
            Vec3[] a = ForwardKinematics.WorldPositions(clip), b = ForwardKinematics.WorldPositions(at60);
            int joints = clip.Skeleton.JointCount;
            double worst = 0;
            for (int f = 0; f < clip.FrameCount; f++)
                for (int j = 0; j < joints; j++)
                    worst = Math.Max(worst, Vec3.Distance(a[f * joints + j], b[2 * f * joints + j]));
            Assert.Less(worst, 1e-6, "original samples are kept exactly at the even frames");
        }
    }
}

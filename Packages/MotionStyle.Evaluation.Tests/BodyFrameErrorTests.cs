using System;
using MotionStyle.Evaluation;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

using MotionStyle.Core.Tests;

namespace MotionStyle.Evaluation.Tests
{
    public class BodyFrameErrorTests
    {
        [Test]
        public void BodyFrame_IsTheHipsAndEveryJointBelowThem()
        {
            BodyFrame frame = BodyFrame.For(EvaluationTestClips.Normal1.Skeleton);
            Assert.AreEqual("Hips", frame.JointNames[0]);
            Assert.AreEqual(21, frame.Joints.Length, "the 21 joints below joint_Root: Hips and 20 below it");
            CollectionAssert.DoesNotContain(frame.JointNames, "joint_Root");
            CollectionAssert.Contains(frame.JointNames, "Toes_R");
        }

        [Test]
        public void BodyFramePositions_AreUnchangedByATurnAndAMove()
        {
            MotionClip a = EvaluationTestClips.Normal1;
            MotionClip b = EvaluationTestClips.TurnedAndMoved(a, 137, new Vec3(250, 3, -80));
            BodyFrame frame = BodyFrame.For(a.Skeleton);
            Vec3[] pa = frame.Positions(a), pb = frame.Positions(b);
            Vec3[] wa = ForwardKinematics.WorldPositions(a), wb = ForwardKinematics.WorldPositions(b);
            Assert.Greater(Vec3.Distance(wa[frame.Hips], wb[frame.Hips]), 100, "the world positions did change");
            Assert.Less(PoseDistance.Largest(pa, pb), 1e-6, "cm");
        }

        [TestCase(TimeAlignment.Cotw)]
        [TestCase(TimeAlignment.Uniform)]
        [TestCase(TimeAlignment.None)]
        public void ClipAgainstItself_IsZero(TimeAlignment alignment)
        {
            MotionClip a = EvaluationTestClips.Normal1;
            BodyFrameErrorResult r = BodyFrameError.Measure(a, a.WithName("copy"), new BodyFrameErrorOptions { Alignment = alignment, MatchCycles = false });
            Assert.AreEqual(0, r.MeanCm, 1e-9);
            Assert.AreEqual(1, r.Similarity, 1e-9);
            for (int f = 0; f < a.FrameCount; f++) Assert.AreEqual(f, r.RealFrameOfOutputFrame[f], 1e-9);
        }

        [Test]
        public void MatchedCycles_MakeTheScoreIndependentOfWhereATakeEnds()
        {
            // CoTW fixes both end points: a take cut 15 frames short is forced out of step with itself unless both are
            // first cropped to the same whole gait cycles.
            MotionClip a = EvaluationTestClips.Normal1;
            int frames = a.FrameCount - 15;
            var values = new double[frames * a.ChannelCount];
            System.Array.Copy(a.Values, values, values.Length);
            var shorter = new MotionClip("shorter", a.Skeleton, a.FrameRate, frames, values);
            double unmatched = BodyFrameError.Measure(shorter, a, new BodyFrameErrorOptions { MatchCycles = false }).MeanCm;
            double matched = BodyFrameError.Measure(shorter, a).MeanCm;
            TestContext.WriteLine($"take vs itself cut 15 frames short: {unmatched:F2} cm with fixed ends, {matched:F4} cm over matched cycles");
            Assert.Less(matched, 1e-6);
            Assert.Greater(unmatched, 1.0);
        }

        [Test]
        public void ClipAgainstATurnedAndMovedCopy_IsZero()
        {
            MotionClip a = EvaluationTestClips.Normal1;
            BodyFrameErrorResult r = BodyFrameError.Measure(a, EvaluationTestClips.TurnedAndMoved(a, -65, new Vec3(-400, 0, 1200)));
            Assert.AreEqual(0, r.MeanCm, 1e-6);
            Assert.AreEqual(1, r.Similarity, 1e-6);
        }

        [Test]
        public void OneJointOffset_GivesItsDistanceOverTheJointsBelowTheHips()
        {
            // Head has no child: moving its position channel by 5 cm moves it alone, by 5 cm in every frame.
            MotionClip a = EvaluationTestClips.Normal1;
            int head = a.Skeleton.IndexOf("Head");
            int channel = a.Skeleton.PositionChannel(head, 0);
            MotionClip b = EvaluationTestClips.Edited(a, "head", (f, v) => v[channel] += 5);
            BodyFrameErrorResult r = BodyFrameError.Measure(b, a);
            Assert.AreEqual(5.0 / 20, r.MeanCm, 1e-9, "5 cm on one of the 20 joints below the hips");
            int i = Array.IndexOf(r.JointNames, "Head");
            Assert.AreEqual(5, r.PerJointCm[i], 1e-9);
            Assert.AreEqual(0, r.PerJointCm[Array.IndexOf(r.JointNames, "Hand_L")], 1e-9);
            Assert.AreEqual(0, r.PerJointCm[0], 1e-12, "the hips are the origin");
        }

        [Test]
        public void DifferentTakes_HaveAPositiveError_AndCotwBeatsUniformTime()
        {
            MotionClip a = EvaluationTestClips.Normal1, b = EvaluationTestClips.Normal2;
            double cotw = BodyFrameError.Measure(a, b).MeanCm;
            double uniform = BodyFrameError.Measure(a, b, new BodyFrameErrorOptions { Alignment = TimeAlignment.Uniform }).MeanCm;
            TestContext.WriteLine($"normal_001 vs normal_002: CoTW {cotw:F3} cm, uniform {uniform:F3} cm");
            Assert.Greater(cotw, 0.5);
            Assert.Less(cotw, uniform);
        }

        [Test]
        public void OtherSkeleton_IsRejected()
        {
            MotionClip tiny = BvhReader.Parse(MotionStyle.Core.Tests.Motion.TinyBvh.Text, "tiny.bvh");
            Assert.Throws<ArgumentException>(() => BodyFrameError.Measure(EvaluationTestClips.Normal1, tiny));
        }
    }
}

using System;
using MotionStyle.Evaluation;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

using MotionStyle.Core.Tests;

namespace MotionStyle.Evaluation.Tests
{
    public class AdditiveLayerTests
    {
        [Test]
        public void StyleEqualToItsNeutral_GivesTheTargetBack()
        {
            MotionClip n = EvaluationTestClips.Normal1, target = EvaluationTestClips.Normal2;
            MotionClip r = AdditiveLayer.Apply(n.WithName("style"), n, target);
            Assert.AreEqual(target.FrameCount, r.FrameCount);
            Assert.AreEqual(target.FrameRate, r.FrameRate);
            Assert.Less(PoseDistance.Largest(target, r), 1e-6, "cm");
        }

        [Test]
        public void StyleFacingAnotherWay_AddsNoTurn()
        {
            // The style is its neutral turned about the vertical and moved: the layer holds no delta.
            MotionClip n = EvaluationTestClips.Normal1, target = EvaluationTestClips.Normal2;
            MotionClip style = EvaluationTestClips.TurnedAndMoved(n, 120, new Vec3(300, 0, 40));
            Assert.Less(PoseDistance.Largest(target, AdditiveLayer.Apply(style, n, target)), 1e-6, "cm");
        }

        [Test]
        public void AConstantJointDelta_IsMultipliedOntoTheTarget()
        {
            MotionClip n = EvaluationTestClips.Normal1, target = EvaluationTestClips.Normal2;
            Skeleton s = n.Skeleton;
            int spine = s.IndexOf("Spine");
            int[] channels = s.RotationChannels(spine).ToArray(), axes = s.RotationAxes(spine).ToArray();
            Quat delta = Quat.FromAxisAngle(new Vec3(1, 2, -1).Normalized(), 0.3);
            MotionClip style = EvaluationTestClips.Edited(n, "style", (f, v) =>
            {
                var angles = new double[3];
                for (int i = 0; i < 3; i++) angles[i] = v[channels[i]];
                var result = new double[3];
                Euler.FromQuat(delta * Euler.ToQuat(axes, angles), axes, angles, result);
                for (int i = 0; i < 3; i++) v[channels[i]] = result[i];
            });
            MotionClip r = AdditiveLayer.Apply(style, n, target);
            double worst = 0, others = 0;
            for (int f = 0; f < target.FrameCount; f++)
            {
                Quat expected = delta * ForwardKinematics.LocalRotation(s, target.Frame(f), spine);
                worst = Math.Max(worst, Quat.AngleBetween(expected, ForwardKinematics.LocalRotation(s, r.Frame(f), spine)));
                for (int j = 0; j < s.JointCount; j++)
                    if (j != spine)
                        others = Math.Max(others, Quat.AngleBetween(ForwardKinematics.LocalRotation(s, target.Frame(f), j), ForwardKinematics.LocalRotation(s, r.Frame(f), j)));
            }
            Assert.Less(worst, 1e-9, "radians");
            Assert.Less(others, 1e-9, "radians");
        }

        [Test]
        public void AHipsHeightOffset_IsAdded()
        {
            MotionClip n = EvaluationTestClips.Normal1, target = EvaluationTestClips.Normal2;
            int y = n.Skeleton.PositionChannel(n.Skeleton.IndexOf("Hips"), 1);
            MotionClip style = EvaluationTestClips.Edited(n, "low", (f, v) => v[y] -= 7.5);
            MotionClip r = AdditiveLayer.Apply(style, n, target);
            for (int f = 0; f < target.FrameCount; f += 17) Assert.AreEqual(target[f, y] - 7.5, r[f, y], 1e-9);
        }

        [Test]
        public void ClipsOfDifferentLengths_AreTimeNormalised()
        {
            // A style half as long as its neutral, with the same poses at the same normalised times, adds nothing.
            MotionClip n = EvaluationTestClips.Normal1, target = EvaluationTestClips.Normal2;
            int frames = (n.FrameCount - 1) / 2 + 1, c = n.ChannelCount;
            var values = new double[frames * c];
            for (int f = 0; f < frames; f++) Array.Copy(n.Values, 2 * f * c, values, f * c, c);
            var half = new MotionClip("half", n.Skeleton, n.FrameRate, frames, values);
            var neutral = new MotionClip("every other", n.Skeleton, n.FrameRate, frames, (double[])values.Clone());
            Assert.Less(PoseDistance.Largest(target, AdditiveLayer.Apply(half, neutral, target)), 1e-6);
            MotionClip r = AdditiveLayer.Apply(half, n, target);
            Assert.AreEqual(target.FrameCount, r.FrameCount, "the target's length");
        }
    }
}

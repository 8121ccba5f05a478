#nullable enable
using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// The extraction computes a style's world positions once, for its gait phase and its direction of travel: given
    /// them, both must come out exactly as when each computes its own.
    /// </summary>
    public class StyleWorldPositionsTests
    {
        static MotionClip Elderly => BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_elderly_001.bvh"));

        [Test]
        public void GaitPhase_GivesTheWorldPositionsItUsed_AndTheSamePhase()
        {
            MotionClip clip = Elderly;
            GaitPhase? alone = GaitAnalysis.TryPhase(clip);
            GaitPhase? shared = GaitAnalysis.TryPhase(clip, out Vec3[]? world);
            Assert.IsNotNull(alone);
            Assert.IsNotNull(shared);
            Assert.IsNotNull(world);
            Assert.AreEqual(ForwardKinematics.WorldPositions(clip), world);
            Assert.AreEqual(alone!.PeriodSeconds, shared!.PeriodSeconds, 0);
            Assert.AreEqual(alone.Phase, shared.Phase);
            // The elderly walk: about 1.2 s a gait cycle (two steps), over ten cycles in its 13.8 s.
            Assert.That(shared.PeriodSeconds, Is.InRange(0.9, 1.5));
            Assert.Greater(shared.Cycles, 8);
        }

        [Test]
        public void TravelDirection_FromGivenWorldPositions_EqualsItsOwn()
        {
            MotionClip clip = Elderly;
            TravelDirection own = TravelDirections.Classify(clip, out double ownAngle, out double ownSpeed);
            TravelDirection given = TravelDirections.Classify(clip, ForwardKinematics.WorldPositions(clip), out double angle, out double speed);
            Assert.AreEqual(TravelDirection.Forward, own);
            Assert.AreEqual(own, given);
            Assert.AreEqual(ownAngle, angle, 0);
            Assert.AreEqual(ownSpeed, speed, 0);
            Assert.Greater(speed, TravelDirections.InPlaceCmPerSecond);
        }

        [Test]
        public void TravelDirection_FromWorldPositionsOfAnotherLength_IsRefused()
        {
            MotionClip clip = Elderly;
            var tooFew = new Vec3[clip.Skeleton.JointCount * (clip.FrameCount - 1)];
            Assert.Throws<ArgumentException>(() => TravelDirections.Classify(clip, tooFew, out _, out _));
        }
    }
}

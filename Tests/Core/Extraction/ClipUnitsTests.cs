using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// Which clips count as one skeleton in another length unit: every bone the same factor longer, by a unit's factor
    /// (2.2 or more either way; the nearest units, inches and cm, differ by 2.54). A smaller body of the same rig is not.
    /// </summary>
    public class ClipUnitsTests
    {
        static MotionClip Walk => BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh"));

        [TestCase(0.01, 0.01)]
        [TestCase(100, 100)]
        [TestCase(1 / 2.54, 1 / 2.54)]
        [TestCase(2.54, 2.54)]
        public void AUnitsFactor_IsFound(double factor, double expected)
        {
            MotionClip walk = Walk;
            Assert.AreEqual(expected, ClipUnits.MismatchFactor(walk.Skeleton, ClipUnits.Scaled(walk, factor).Skeleton)!.Value, 1e-9 * expected);
        }

        // Same unit; a child of the same rig at 0.6 (or a giant at 1.8): proportions, not units.
        [TestCase(1.0)]
        [TestCase(0.6)]
        [TestCase(1.8)]
        public void ABodyOfAnotherSize_IsNotAUnit(double factor)
        {
            MotionClip walk = Walk;
            Assert.IsNull(ClipUnits.MismatchFactor(walk.Skeleton, ClipUnits.Scaled(walk, factor).Skeleton));
        }

        // Half the bones 100 times longer: not one factor, so not a unit (nothing is scaled on a guess).
        [Test]
        public void BonesScaledUnevenly_AreNotAUnit()
        {
            MotionClip walk = Walk;
            var joints = new Joint[walk.Skeleton.JointCount];
            for (int j = 0; j < joints.Length; j++)
            {
                Joint a = walk.Skeleton.Joints[j];
                joints[j] = new Joint(a.Name, a.Parent, j % 2 == 0 ? a.Offset * 100 : a.Offset, a.Channels, a.EndSite);
            }
            Assert.IsNull(ClipUnits.MismatchFactor(walk.Skeleton, new Skeleton(joints)));
        }

        [Test]
        public void Scaled_ScalesPositionsAndOffsets_NotRotations()
        {
            MotionClip walk = Walk, m = ClipUnits.Scaled(walk, 0.01);
            for (int c = 0; c < walk.ChannelCount; c++)
            {
                bool rotation = walk.Skeleton.ChannelName(c).EndsWith("rotation", StringComparison.Ordinal);
                Assert.AreEqual(rotation ? walk[10, c] : walk[10, c] * 0.01, m[10, c], 1e-12, walk.Skeleton.ChannelName(c));
            }
            Assert.AreEqual(walk.Skeleton.Joints[3].Offset.Y * 0.01, m.Skeleton.Joints[3].Offset.Y, 1e-12);
        }

        // The extraction brings a metre style to its centimetre neutrals and says so; the set then is the centimetre set.
        [Test]
        public void Extract_AMetreStyle_IsBroughtToTheNeutralsUnit()
        {
            MotionClip style = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_elderly_001.bvh"));
            MotionClip[] neutrals = { Walk, BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_002.bvh")) };
            ExtractionResult cm = FeatureExtractor.Extract(style, neutrals);
            ExtractionResult m = FeatureExtractor.Extract(ClipUnits.Scaled(style, 0.01), neutrals);
            Assert.AreEqual(0, cm.Warnings.Length);
            Assert.AreEqual(1, m.Warnings.Length);
            StringAssert.Contains("scaled by 100", m.Warnings[0]);
            Assert.AreEqual(cm.Set.Temporal.SpeedRatio!.Value, m.Set.Temporal.SpeedRatio!.Value, 1e-9);
            Assert.AreEqual(cm.Set.Timeline.PostureAverage[0], m.Set.Timeline.PostureAverage[0], 1e-6, "the root's first DOF, cm");
        }

        // Apply refuses a set whose skeleton is in another unit than the target's, naming both and the factor.
        [Test]
        public void Apply_ASetOnATargetInAnotherUnit_IsRefused()
        {
            MotionClip style = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_elderly_001.bvh"));
            var set = FeatureExtractor.Extract(style, new[] { Walk }).Set;
            var e = Assert.Throws<MotionDataException>(() => StyleTranslator.Apply(set, ClipUnits.Scaled(Walk, 0.01)));
            StringAssert.Contains("SF set of 'dataset-2_walk_elderly_001': every bone is 0.01 times", e!.Message);
        }
    }
}

using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class FrameMirrorTests
    {
        const double Tolerance = 1e-12;

        static Quat Mirror(Quat q) => new Quat(q.W, q.X, -q.Y, -q.Z);

        [Test]
        public void MirroredOffsets_OnAMirroredRig_GiveTheMirroredResult()
        {
            var random = new Random(5);
            for (int i = 0; i < 200; i++)
            {
                Quat reference = Quat.Exp(new Vec3(random.NextDouble(), random.NextDouble() - 0.5, random.NextDouble() * 2 - 1)).Normalized();
                Quat local = Quat.Exp(new Vec3(random.NextDouble() - 0.5, random.NextDouble(), random.NextDouble() - 0.5)).Normalized();
                var offset = new Vec3(random.NextDouble() * 20 - 10, random.NextDouble() * 20 - 10, random.NextDouble() * 20 - 10);
                Quat inBvh = RotationOffset.Apply(reference, local, offset);
                Quat onMirroredRig = RotationOffset.Apply(Mirror(reference), Mirror(local), new Vec3(offset.X, -offset.Y, -offset.Z));
                Assert.Less(Quat.AngleBetween(Mirror(inBvh), onMirroredRig), Tolerance);
            }
        }

        [Test]
        public void BvhToUnity_FlipsYAndZComponents_AndReferences_Once()
        {
            MotionClip walk = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_active_001.bvh"));
            SecondaryFeatureSet set = FeatureExtractor.Extract(walk, new[] { BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh")) }).Set;
            Assert.IsTrue(FrameMirror.IsBvhFrame(set));
            SecondaryFeatureSet mirrored = FrameMirror.BvhToUnity(set);
            Assert.IsFalse(FrameMirror.IsBvhFrame(mirrored), "converted sets are not converted again");
            int rx = Array.FindIndex(set.Dofs, d => d.Name == "Spine.rx"), ry = Array.FindIndex(set.Dofs, d => d.Name == "Spine.ry");
            int height = Array.FindIndex(set.Dofs, d => d.Name == "Hips.height");
            Assert.AreEqual(set.Cycle!.Posture[7][rx], mirrored.Cycle!.Posture[7][rx]);
            Assert.AreEqual(-set.Cycle.Posture[7][ry], mirrored.Cycle.Posture[7][ry]);
            Assert.AreEqual(set.Timeline.Movement[30][height] * 0.01, mirrored.Timeline.Movement[30][height], 1e-15, "the root height goes from BVH cm to the imported rig's metres (BvhClipConversion.DefaultScale)");
            int spine = Array.IndexOf(set.Skeleton.Joints, "Spine");
            Assert.AreEqual(set.Skeleton.Reference[spine][1], mirrored.Skeleton.Reference[spine][1]);
            Assert.AreEqual(-set.Skeleton.Reference[spine][2], mirrored.Skeleton.Reference[spine][2]);
            Assert.AreEqual(set.Cycle.Posture[7][ry], FrameMirror.BvhToUnity(set).Cycle!.Posture[7][ry] * -1, "the original is untouched");
        }

        [Test]
        public void BvhToUnity_KeepsTheDirectionOfTravel()
        {
            // It used to be dropped: every mirrored set read as forward, so a backward BVH set on a generic rig got the
            // direction rule of a forward one (its full cycle form on a backward clip, posture only on a forward one).
            MotionClip walk = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_active_001.bvh"));
            SecondaryFeatureSet set = FeatureExtractor.Extract(walk, new[] { BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh")) }).Set;
            foreach (TravelDirection travel in (TravelDirection[])Enum.GetValues(typeof(TravelDirection)))
            {
                set.Source.Travel = travel;
                Assert.AreEqual(travel, FrameMirror.BvhToUnity(set).Source.Travel, travel.ToString());
            }
        }
    }
}

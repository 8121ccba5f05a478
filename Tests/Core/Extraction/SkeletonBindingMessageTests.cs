#nullable enable
using System;
using System.IO;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>Binding a set to a clip of another skeleton says which entry of the set differs, by JSON path, once per name.</summary>
    public class SkeletonBindingMessageTests
    {
        // The shipped set (by its exact name: Samples~ now holds its .meta beside it).
        static SecondaryFeatureSet Sample() => SfSetJson.Read(
            File.ReadAllText(Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", "walk_feminine.sfset")), "sample.sfset");

        static MotionClip Clip() => BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_003.bvh"));

        [Test]
        public void SameNameOtherParent_NamesTheParentEntry_NotTheNameTwice()
        {
            SecondaryFeatureSet set = Sample();
            int j = Array.FindIndex(set.Skeleton.Parents, p => p > 0);
            set.Skeleton.Parents[j] = set.Skeleton.Parents[j] - 1;
            var e = Assert.Throws<ArgumentException>(() => SkeletonDescriptions.LayoutFor(set, Clip().Skeleton))!;
            StringAssert.StartsWith($"$.skeleton.parents[{j}]: ", e.Message);
            StringAssert.Contains($"from joint {set.Skeleton.Parents[j] + 1} in the clip but from joint {set.Skeleton.Parents[j]} in the SF set", e.Message);
        }

        [Test]
        public void OtherName_NamesTheJointEntryWithBothNames()
        {
            SecondaryFeatureSet set = Sample();
            string original = set.Skeleton.Joints[3];
            set.Skeleton.Joints[3] = "Torso";
            var e = Assert.Throws<ArgumentException>(() => SkeletonDescriptions.LayoutFor(set, Clip().Skeleton))!;
            StringAssert.StartsWith("$.skeleton.joints[3]: ", e.Message);
            StringAssert.Contains($"'{original}' in the clip but 'Torso' in the SF set", e.Message);
        }

        [Test]
        public void DofOfAJointTheClipLacks_NamesTheDofEntry()
        {
            SecondaryFeatureSet set = Sample();
            set.Dofs[4] = new DofFeature("Nobody.rx", set.Dofs[4].Weight, set.Dofs[4].Omega);
            var e = Assert.Throws<ArgumentException>(() => SkeletonDescriptions.LayoutFor(set, Clip().Skeleton))!;
            StringAssert.StartsWith("$.dofs[4].name: DOF 'Nobody.rx' names a joint", e.Message);
        }
    }
}

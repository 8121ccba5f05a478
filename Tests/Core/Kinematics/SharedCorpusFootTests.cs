using System.IO;
using System.Linq;
using MotionStyle.Authoring.Feet;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>Contacts, skate and correction over every walk of the shared corpus (skipped where it is absent).</summary>
    /// <remarks>Runs have their own test (<see cref="SharedCorpusRunContactTests"/>).</remarks>
    public class SharedCorpusFootTests
    {
        [Test]
        public void Corpus_EveryWalk_HasContactsOnBothFeet_AndCorrectionRemovesMostSkate()
        {
            string root = TestData.RequireSharedData();
            var files = Directory.GetFiles(root, "*_walk_*.bvh", SearchOption.AllDirectories).OrderBy(f => f).ToArray();
            Assert.That(files, Is.Not.Empty);
            foreach (string file in files)
            {
                MotionClip clip = BvhReader.ReadFile(file);
                LegRig legs = LegDetection.Detect(clip.Skeleton);
                FootContacts contacts = FootContactDetector.Detect(clip, legs);
                SkateReport before = SkateMetric.Measure(clip, legs, contacts);
                SkateReport after = SkateMetric.Measure(FootPlantCorrection.Apply(clip, legs, contacts), legs, contacts);
                TestContext.WriteLine($"{Path.GetFileNameWithoutExtension(file),-36} frames {clip.FrameCount,4}  contact L {before.Left.ContactShare,4:P0} R {before.Right.ContactShare,4:P0}  " +
                    $"stances L {contacts.Left.Intervals.Count,2} R {contacts.Right.Intervals.Count,2}  skate {before.Overall.MeanSlideCmPerFrame:F3} -> {after.Overall.MeanSlideCmPerFrame:F3} cm/frame " +
                    $"(max {before.Overall.MaxSlideCmPerFrame:F2} -> {after.Overall.MaxSlideCmPerFrame:F2})");
                Assert.That(contacts.Left.Intervals.Count, Is.GreaterThan(0), file);
                Assert.That(contacts.Right.Intervals.Count, Is.GreaterThan(0), file);
                Assert.That(after.Overall.MeanSlideCmPerFrame, Is.LessThanOrEqualTo(0.5 * before.Overall.MeanSlideCmPerFrame), file);
            }
        }
    }
}

using System;
using System.IO;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Motion
{
    public class BvhRoundTripTests
    {
        static void AssertSameClip(MotionClip expected, MotionClip actual, double tolerance)
        {
            Assert.IsTrue(expected.Skeleton.IsCompatibleWith(actual.Skeleton, out string why), why);
            for (int j = 0; j < expected.Skeleton.JointCount; j++)
            {
                Assert.AreEqual(expected.Skeleton.Joints[j].Offset, actual.Skeleton.Joints[j].Offset);
                Assert.AreEqual(expected.Skeleton.Joints[j].EndSite, actual.Skeleton.Joints[j].EndSite);
            }
            Assert.AreEqual(expected.FrameCount, actual.FrameCount);
            Assert.AreEqual(expected.FrameRate, actual.FrameRate, 1e-9);
            for (int i = 0; i < expected.Values.Length; i++)
                if (Math.Abs(expected.Values[i] - actual.Values[i]) > tolerance)
                    Assert.Fail($"value {i} (frame {i / expected.ChannelCount}): {expected.Values[i]} vs {actual.Values[i]}");
        }

        [Test]
        public void WriteThenRead_TinyChain_IsExact()
        {
            MotionClip clip = BvhReader.Parse(TinyBvh.Text, "tiny.bvh");
            AssertSameClip(clip, BvhReader.Parse(BvhWriter.Write(clip), "again.bvh"), 0.0);
        }

        [Test]
        public void WriteThenRead_ShippedClip_IsExact()
        {
            MotionClip clip = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh"));
            AssertSameClip(clip, BvhReader.Parse(BvhWriter.Write(clip), "again.bvh"), 0.0);
        }

        [Test]
        public void WriteWithDecimals_ReadsBackToThatPrecision()
        {
            MotionClip clip = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_active_001.bvh"));
            AssertSameClip(clip, BvhReader.Parse(BvhWriter.Write(clip, 6), "again.bvh"), 0.5e-6 + 1e-12);
        }

        [Test]
        public void WriteFile_LeavesNoTemporaryFiles()
        {
            string dir = Path.Combine(Path.GetTempPath(), "motionstyle-" + Guid.NewGuid().ToString("N"));
            try
            {
                MotionClip clip = BvhReader.Parse(TinyBvh.Text, "tiny.bvh");
                string path = Path.Combine(dir, "out.bvh");
                BvhWriter.WriteFile(clip, path);
                BvhWriter.WriteFile(clip, path); // overwrite goes through a rename too
                CollectionAssert.AreEqual(new[] { "out.bvh" }, Array.ConvertAll(Directory.GetFiles(dir), Path.GetFileName));
            }
            finally { if (Directory.Exists(dir)) Directory.Delete(dir, true); }
        }

        [Test]
        public void EveryCorpusClip_RoundTripsExactly()
        {
            string data = TestData.RequireSharedData();
            string[] files = Directory.GetFiles(data, "*.bvh", SearchOption.AllDirectories);
            Assert.GreaterOrEqual(files.Length, 68, "the shared corpus holds 68 BVH clips (45 in dataset 1, 23 in dataset 2)");
            foreach (string file in files)
            {
                MotionClip clip = BvhReader.ReadFile(file);
                AssertSameClip(clip, BvhReader.Parse(BvhWriter.Write(clip), file + " (rewritten)"), 0.0);
            }
        }
    }
}

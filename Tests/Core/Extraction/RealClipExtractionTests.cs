using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    public class RealClipExtractionTests
    {
        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
        static readonly Lazy<MotionClip[]> Neutrals = new Lazy<MotionClip[]>(() => new[] { Clip("normal_001"), Clip("normal_002") });

        [Test]
        public void Dataset2_LengthRatio_OrdersTheStylesAsTheDataDoes()
        {
            var ratio = new Dictionary<string, double>();
            foreach (string style in new[] { "elderly_001", "active_001", "feminine_001", "masculine_001" })
            {
                SecondaryFeatureSet set = FeatureExtractor.Extract(Clip(style), Neutrals.Value).Set;
                ratio[style] = set.Temporal.LengthRatio;
                TestContext.WriteLine($"{style}: length {set.Temporal.LengthRatio:F3}, cycle {set.Temporal.CycleRatio:F3}, neutral {set.Neutral.Name}");
            }
            Assert.AreEqual("elderly_001", ratio.OrderByDescending(kv => kv.Value).First().Key, "elderly is slowest");
            Assert.Greater(ratio["elderly_001"], 1.3);
            Assert.Less(ratio["active_001"], 1.0);
            Assert.Less(ratio["masculine_001"], 1.0);
            Assert.Less(ratio["active_001"], ratio["feminine_001"]);
            Assert.Less(ratio["masculine_001"], ratio["feminine_001"]);
        }

        [Test]
        public void Dataset1_CycleRatio_IsSaneWhereLengthsAreNot()
        {
            string data = TestData.RequireSharedData();
            string dir = Path.Combine(data, "bandai-namco-1");
            var neutrals = new[] { BvhReader.ReadFile(Path.Combine(dir, "dataset-1_walk_normal_001.bvh")), BvhReader.ReadFile(Path.Combine(dir, "dataset-1_walk_normal_002.bvh")) };
            foreach (string file in Directory.GetFiles(dir, "dataset-1_walk_*_001.bvh"))
            {
                if (file.Contains("_normal_")) continue;
                SecondaryFeatureSet set = FeatureExtractor.Extract(BvhReader.ReadFile(file), neutrals).Set;
                TestContext.WriteLine($"{Path.GetFileNameWithoutExtension(file)}: cycle {set.Temporal.CycleRatio:F3}, length {set.Temporal.LengthRatio:F3}, neutral {set.Neutral.Name}");
                Assert.IsNotNull(set.Temporal.CycleRatio, file);
                Assert.That(set.Temporal.CycleRatio!.Value, Is.InRange(0.5, 2.0), file);
                Assert.AreEqual(TemporalRatio.Cycle, set.Temporal.RatioSource);
            }
        }

        [Test]
        public void SfSetJson_RoundTripsExactly()
        {
            SecondaryFeatureSet set = FeatureExtractor.Extract(Clip("active_001"), Neutrals.Value).Set;
            string text = SfSetWriter.Write(set);
            SecondaryFeatureSet back = SfSetJson.Read(text, "set.sfset.json");
            Assert.AreEqual(text, SfSetWriter.Write(back), "write(read(write(x))) == write(x)");
            Assert.AreEqual(set.Temporal.Ratio, back.Temporal.Ratio);
            Assert.AreEqual(set.Timeline.Movement[17][5], back.Timeline.Movement[17][5]);
            Assert.AreEqual(set.Cycle!.Posture[3][2], back.Cycle!.Posture[3][2]);
            Assert.AreEqual(set.Skeleton.Reference[4][1], back.Skeleton.Reference[4][1]);
        }

        [Test]
        public void SfSetJson_IgnoresUnknownFields_AndRejectsBrokenOnes()
        {
            SecondaryFeatureSet set = FeatureExtractor.Extract(Clip("active_001"), Neutrals.Value).Set;
            string text = SfSetWriter.Write(set);
            string future = text.Replace("\"format\":", "\"someFutureField\": {\"x\": [1, 2]},\n  \"format\":");
            Assert.AreEqual(set.Temporal.Ratio, SfSetJson.Read(future, "future.sfset.json").Temporal.Ratio);
            var e = Assert.Throws<JsonException>(() => SfSetJson.Read(text.Replace("\"temporal\":", "\"temporalX\":"), "bad.sfset.json"))!;
            StringAssert.Contains("temporal", e.Message);
            e = Assert.Throws<JsonException>(() => SfSetJson.Read(text.Replace("\"version\": 1", "\"version\": 99"), "new.sfset.json"))!;
            StringAssert.Contains("version 99", e.Message);
        }

        [Test]
        public void ClipsWhoseEulerChannelsDifferBy360_GiveZeroPosture()
        {
            MotionClip neutral = Clip("normal_001");
            MotionClip shifted = neutral.WithName("shifted");
            for (int f = 0; f < neutral.FrameCount; f++)
                for (int c = 0; c < neutral.ChannelCount; c++)
                    if (neutral.Skeleton.ChannelName(c).EndsWith("rotation", StringComparison.Ordinal))
                        shifted.Values[f * neutral.ChannelCount + c] += 360.0;
            SecondaryFeatureSet set = FeatureExtractor.Extract(shifted, new[] { neutral }).Set;
            double worst = set.Timeline.PostureAverage.Max(Math.Abs);
            TestContext.WriteLine($"largest |posture average| {worst:E2}");
            Assert.Less(worst, 0.05, "degrees: the same motion has no posture offset");
        }
    }
}

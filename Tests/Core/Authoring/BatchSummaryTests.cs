using MotionStyle.Authoring;
using MotionStyle.Core.Serialization;
using NUnit.Framework;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Tests.Authoring
{
    public class BatchSummaryTests
    {
        static BatchSummary TwoClipsOneFailed()
        {
            var s = new BatchSummary();
            s.Add(new BatchEntry
            {
                Clip = "Sad Walk", Source = "Assets/In/Sad Walk.anim", Output = "Assets/Out/Sad Walk.sfset.asset",
                Neutral = "Walk 01", Score = 0.91234, Temporal = 1.25, TemporalSource = TemporalRatio.Cycle, ElapsedMs = 1234.56,
            });
            s.Add(new BatchEntry { Clip = "Broken", Source = "Assets/In/Broken.anim", ElapsedMs = 3, Error = "Clip lasts 0.1 s | too short\nsecond line" });
            return s;
        }

        [Test]
        public void Markdown_HasOneRowPerClip_AndEscapesPipes()
        {
            string md = TwoClipsOneFailed().ToMarkdown();
            StringAssert.Contains("| Clip | Neutral | Score | Temporal | Time (ms) | Result |", md);
            StringAssert.Contains("| Sad Walk | Walk 01 | 0.912 | 1.250 (cycle) | 1235 | ok: Assets/Out/Sad Walk.sfset.asset |", md);
            StringAssert.Contains("| Broken | - | - | - | 3 | FAILED: Clip lasts 0.1 s \\| too short second line |", md);
            StringAssert.Contains("1 of 2 clips converted, 1 failed", md);
        }

        [Test]
        public void Text_AlignsColumns()
        {
            string[] lines = TwoClipsOneFailed().ToText().Split('\n');
            // Header and both rows start the Neutral column at the same offset.
            int col = lines[1].IndexOf("Neutral", System.StringComparison.Ordinal);
            Assert.AreEqual(col, lines[2].IndexOf("Walk 01", System.StringComparison.Ordinal));
            Assert.AreEqual(col, lines[3].IndexOf("-", System.StringComparison.Ordinal));
        }

        [Test]
        public void Json_RoundTripsEveryField()
        {
            JsonValue root = JsonReader.Parse(TwoClipsOneFailed().ToJson(), "summary.json");
            Assert.AreEqual(2, root.Get("clips").AsInt());
            Assert.AreEqual(1, root.Get("failed").AsInt());
            Assert.AreEqual(BatchSummary.ExitFailures, root.Get("exitCode").AsInt());
            var entries = root.Get("entries").Items;
            Assert.AreEqual("Walk 01", entries[0].Get("neutral").AsString());
            Assert.AreEqual(0.91234, entries[0].Get("score").AsDouble(), 1e-12);
            Assert.AreEqual(1.25, entries[0].Get("temporal").AsDouble(), 1e-12);
            Assert.AreEqual(1234.6, entries[0].Get("ms").AsDouble(), 1e-9);
            Assert.AreEqual(JsonKind.Null, entries[0].Get("error").Kind);
            Assert.AreEqual(JsonKind.Null, entries[1].Get("neutral").Kind);
            StringAssert.StartsWith("Clip lasts 0.1 s", entries[1].Get("error").AsString());
        }

        [Test]
        public void ExitCode_IsZeroOnlyWhenEveryClipConverted()
        {
            var s = new BatchSummary();
            Assert.AreEqual(BatchSummary.ExitFailures, s.ExitCode, "nothing converted is a failure");
            s.Add(new BatchEntry { Clip = "a" });
            Assert.AreEqual(BatchSummary.ExitSuccess, s.ExitCode);
            s.Cancelled = true;
            Assert.AreEqual(BatchSummary.ExitFailures, s.ExitCode);
            Assert.AreEqual(BatchSummary.ExitFailures, TwoClipsOneFailed().ExitCode);
        }

        [Test]
        public void GeneralErrors_AreListed()
        {
            var s = TwoClipsOneFailed();
            s.GeneralErrors.Add("Neutral 'N3' could not be read: no curves.");
            StringAssert.Contains("- Neutral 'N3' could not be read", s.ToMarkdown());
            StringAssert.Contains("1 other error", s.Headline());
        }
    }
}

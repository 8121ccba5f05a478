using MotionStyle.Authoring.Reports;
using MotionStyle.Core.Serialization;
using NUnit.Framework;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Tests.Reports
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
            // The one results table (the CLI's summary.md has it too): no times, so split batches merge to the same bytes.
            StringAssert.Contains("| style clip | neutral chosen | G | temporal | result |\n| --- | --- | ---: | ---: | --- |\n", md);
            StringAssert.Contains("| Sad Walk | Walk 01 | 0.912 | 1.250 (cycle) | Assets/Out/Sad Walk.sfset.asset |", md);
            StringAssert.Contains("| Broken | - | - | - | FAILED: Clip lasts 0.1 s \\| too short second line |", md);
            StringAssert.Contains(BatchSummary.ResultsMarkdown(TwoClipsOneFailed().Entries), md);
            StringAssert.Contains("1 of 2 clips converted, 1 failed", md);
        }

        [Test]
        public void Text_AlignsColumns()
        {
            string[] lines = TwoClipsOneFailed().ToText().Split('\n');
            // Header and both rows start the Neutral column at the same offset.
            int col = lines[1].IndexOf("neutral chosen", System.StringComparison.Ordinal);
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

        // The CLI's rows carry the styled targets: the result cell lists each with its skate, and the JSON object (the
        // CLI's summary.json entry) holds them, with no time.
        [Test]
        public void AppliedTargets_AreListedInTheRowAndTheEntryJson()
        {
            var e = new BatchEntry { Clip = "elderly_001", Neutral = "normal_001", Score = 0.5741, Temporal = 0.9504, TemporalSource = TemporalRatio.Cycle, Output = "elderly_001.sfset", ElapsedMs = 812 };
            e.Applied.Add(new BatchAppliedTarget("normal_003", "elderly_001__on__normal_003.bvh", 0.7037, 0.0177));
            string md = BatchSummary.ResultsMarkdown(new[] { e });
            StringAssert.Contains("| elderly_001 | normal_001 | 0.574 | 0.950 (cycle) | elderly_001.sfset; elderly_001__on__normal_003.bvh (skate 0.704 -> 0.018 cm/frame) |\n", md);
            JsonValue json = BatchSummary.EntryJson(e);
            Assert.AreEqual("elderly_001", json.Get("style").AsString());
            Assert.AreEqual("cycle", json.Get("temporalSource").AsString());
            JsonValue applied = json.Get("applied").Items[0];
            Assert.AreEqual("normal_003", applied.Get("target").AsString());
            Assert.AreEqual(0.0177, applied.Get("skateAfter").AsDouble(), 0);
            Assert.IsFalse(json.TryGet("ms", out _), "no time in the shared entry");
        }
    }
}

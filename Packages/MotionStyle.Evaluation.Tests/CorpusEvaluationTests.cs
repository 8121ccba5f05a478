using System;
using System.IO;
using MotionStyle.Authoring.Files;
using MotionStyle.Evaluation;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

using MotionStyle.Core.Tests;

namespace MotionStyle.Evaluation.Tests
{
    public class CorpusEvaluationTests
    {
        [Test]
        public void FileNames_GiveContentStyleAndTake()
        {
            Corpus c = Corpus.FromPaths(new[]
            {
                "/d/dataset-2_walk_normal_002.bvh", "/d/dataset-2_walk_active_001.bvh", "/d/dataset-1_run_normal_001.bvh",
                "/d/notes.bvh", "/d/dataset-2_walk_normal_001.bvh",
            });
            Assert.AreEqual(4, c.Takes.Count);
            CollectionAssert.AreEqual(new[] { "/d/notes.bvh" }, c.Ignored);
            CollectionAssert.AreEqual(new[] { "run", "walk" }, c.Contents());
            CollectionAssert.AreEqual(new[] { "active" }, c.Styles());
            CorpusTake t = c.TakesOf("walk", "active")[0];
            Assert.AreEqual(("dataset-2_walk_active_001", "walk", "active", 1, false), (t.Name, t.Content, t.Style, t.Take, t.IsNeutral));
            Assert.AreEqual(new[] { 1, 2 }, Array.ConvertAll(new[] { c.Neutrals("walk")[0], c.Neutrals("walk")[1] }, x => x.Take));
        }

        [Test]
        public void SharedCorpus_TwoStyles_OnePairEach()
        {
            string dir = Path.Combine(TestData.RequireSharedData(), "bandai-namco-2");
            var options = new CorpusEvaluationOptions { Styles = new[] { "elderly", "feminine" }, MaxPairsPerStyle = 1, TemporalSurvey = false, MaxDegreeOfParallelism = 2 };
            EvaluationResults r = CorpusEvaluation.Run(dir, options);
            Assert.AreEqual(2, r.Pairs.Count);
            CollectionAssert.AreEqual(new[] { "elderly", "feminine" }, r.Styles);
            foreach (PairEvaluation p in r.Pairs)
            {
                Assert.AreNotEqual(p.Source, p.Target);
                Assert.AreEqual(p.Target.Substring(p.Target.Length - 3), p.TargetNeutral.Substring(p.TargetNeutral.Length - 3), "paired by take number");
                CollectionAssert.DoesNotContain(p.Library, p.TargetNeutral);
                Assert.AreEqual(4, p.Library.Length);
                CollectionAssert.Contains(p.Library, p.ChosenNeutral);
                Assert.Greater(p.Method.ErrorCm, 0);
                Assert.LessOrEqual(p.SkateAfterCmPerFrame, p.SkateBeforeCmPerFrame);
                TestContext.WriteLine($"{p.Source} -> {p.TargetNeutral} vs {p.Target}: method {p.Method.ErrorCm:F2} cm, neutral {p.Neutral.ErrorCm:F2}, additive {p.Additive.ErrorCm:F2}; recognised {p.Method.Predicted}");
            }
            PairEvaluation elderly = r.Pairs[0];
            Assert.AreEqual("dataset-2_walk_elderly_001", elderly.Source);
            Assert.AreEqual("dataset-2_walk_elderly_002", elderly.Target);
            Assert.Less(elderly.Method.ErrorCm, elderly.Neutral.ErrorCm, "the elderly style is far from neutral; translation must close part of the gap");
            Assert.AreEqual(1.0, r.RealLeaveOneOutAccuracy, 0.1, "the descriptors separate the real takes");

            string json = JsonWriter.Write(EvaluationReport.ToJson(r), true);
            JsonValue parsed = JsonReader.Parse(json, "results.json");
            Assert.AreEqual(2, parsed.Get("pairs").Items.Count);
            Assert.AreEqual(r.Overall.Method.MeanErrorCm, parsed.Get("overall").Get("method").Get("meanErrorCm").AsDouble(), 1e-6);
            string md = EvaluationReport.ToMarkdown(r);
            StringAssert.Contains("| **overall** | 2 |", md);
            StringAssert.Contains("## Foot skate", md);

            // Deterministic: one worker gives the same text.
            options.MaxDegreeOfParallelism = 1;
            Assert.AreEqual(json, JsonWriter.Write(EvaluationReport.ToJson(CorpusEvaluation.Run(dir, options)), true));
        }

        [Test]
        public void UnknownStyle_IsRejectedWithTheStylesThereAre()
        {
            string dir = Path.Combine(TestData.RequireSharedData(), "bandai-namco-2");
            var e = Assert.Throws<ArgumentException>(() => CorpusEvaluation.Run(dir, new CorpusEvaluationOptions { Styles = new[] { "sleepy" } }))!;
            StringAssert.Contains("elderly", e.Message);
        }
    }
}

#nullable enable
using System;
using System.IO;
using System.Threading.Tasks;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Tests;
using NUnit.Framework;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// Forward-walk styles on a backward walk, on the shared dataset-1 corpus: each of the seven styles with a backward
    /// take is extracted from each of its two forward takes against the two forward neutrals, applied to the backward
    /// neutral, and scored by <see cref="BodyFrameError"/> (CoTW alignment on matched gait cycles, as
    /// <see cref="CorpusEvaluation"/> scores) against the real styled backward take, beside the unchanged backward neutral.
    /// </summary>
    public class BackwardWalkTests
    {
        static readonly string[] Styles = { "active", "angry", "childish", "chimpira", "feminine", "giant", "happy" };
        static readonly string[] Takes = { "001", "002" };

        // In-sample pin: these 14 cases are the ones the rule's weight was selected on (DirectionTransferStudyTests), so
        // this detects regressions and shows nothing held out. Measured 2026-12-24 with every part at 0.6 (the nested
        // leave-one-style-out's choice): 12 of the 14 (style, source take) cases closer to the real backward take than the
        // unchanged neutral, mean 12.14 cm (at 0.4: 14 of 14, 12.18). The full cycle form, as before the rule: 4.
        // With the root skate removal taken frame by frame and the lock begun where the weight crossed (issue 21, second
        // round): 11 of 14, mean 12.16 cm (chimpira 002 and happy 001 miss the neutral by 0.03 and 0.01 cm).
        const int InSampleAfterBeatsNeutralAtLeast = 11;

        [Test]
        public void ForwardStyles_OnABackwardWalk_BeatTheUnchangedNeutral()
        {
            string dir = Path.Combine(TestData.RequireSharedData(), "bandai-namco-1");
            MotionClip Read(string n) => BvhReader.ReadFile(Path.Combine(dir, $"dataset-1_{n}.bvh"));
            MotionClip[] neutrals = { Read("walk_normal_001"), Read("walk_normal_002") };
            MotionClip target = Read("walk-back_normal_001");
            Assert.AreEqual(TravelDirection.Backward, TravelDirections.Classify(target), "the backward neutral");

            int cases = Styles.Length * Takes.Length;
            var neutral = new double[cases];
            var before = new double[cases];
            var after = new double[cases];
            var warnings = new string[cases][];
            Parallel.For(0, cases, new ParallelOptions { MaxDegreeOfParallelism = 2 }, i =>
            {
                string style = Styles[i / Takes.Length], take = Takes[i % Takes.Length];
                MotionClip real = Read($"walk-back_{style}_001");
                SecondaryFeatureSet set = FeatureExtractor.Extract(Read($"walk_{style}_{take}"), neutrals).Set;
                Assert.AreEqual(TravelDirection.Forward, set.Source.Travel, $"walk_{style}_{take} is recorded as a forward walk");
                neutral[i] = BodyFrameError.Measure(target, real).MeanCm;
                TranslationResult result = StyleTranslator.Apply(set, target);
                after[i] = BodyFrameError.Measure(result.Clip, real).MeanCm;
                warnings[i] = result.Warnings;
                // Before the rule: the whole cycle form, which the rule still applies when the set's direction is the
                // target's (so this is the translation as it was, unchanged in every other respect).
                set.Source.Travel = TravelDirection.Backward;
                before[i] = BodyFrameError.Measure(StyleTranslator.Apply(set, target).Clip, real).MeanCm;
            });

            int beatsBefore = 0, beatsAfter = 0;
            double meanNeutral = 0, meanBefore = 0, meanAfter = 0;
            TestContext.WriteLine("| style | source take | neutral cm | before cm | beats | after cm | beats |");
            TestContext.WriteLine("| --- | --- | --- | --- | --- | --- | --- |");
            for (int i = 0; i < cases; i++)
            {
                bool b = before[i] < neutral[i], a = after[i] < neutral[i];
                if (b) beatsBefore++;
                if (a) beatsAfter++;
                meanNeutral += neutral[i] / cases; meanBefore += before[i] / cases; meanAfter += after[i] / cases;
                TestContext.WriteLine($"| {Styles[i / Takes.Length]} | {Takes[i % Takes.Length]} | {neutral[i]:F2} | {before[i]:F2} | {(b ? "yes" : "no")} | {after[i]:F2} | {(a ? "yes" : "no")} |");
                CollectionAssert.AreEqual(new[] { DirectionRule.Note(TravelDirection.Forward, TravelDirection.Backward) }, warnings[i], "the result says what was left out");
            }
            TestContext.WriteLine($"| mean | | {meanNeutral:F2} | {meanBefore:F2} | {beatsBefore}/{cases} | {meanAfter:F2} | {beatsAfter}/{cases} |");
            Assert.GreaterOrEqual(beatsAfter, InSampleAfterBeatsNeutralAtLeast, "cases closer to the real backward take than the unchanged neutral");
            Assert.Less(meanAfter, meanNeutral, "mean error against the unchanged neutral");
            Assert.Less(beatsBefore, beatsAfter, "the rule helps where the full cycle form did not");
        }
    }
}

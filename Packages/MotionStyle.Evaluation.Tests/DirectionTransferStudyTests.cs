#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Tests;
using MotionStyle.Authoring.Translation;
using NUnit.Framework;
using Candidate = MotionStyle.Evaluation.Tests.DirectionTransferStudy.Candidate;
using Case = MotionStyle.Evaluation.Tests.DirectionTransferStudy.Case;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// The study behind <see cref="DirectionRule"/>'s weights, on the shared dataset-1 walks: every candidate (the cycle
    /// form's phase mean at a weight on the upper body and one on the legs) on every case, both ways, and the
    /// leave-one-style-out figures per family of candidates (choosing on six styles, scoring the seventh), and the nested
    /// leave-one-style-out that chooses the family inside the folds too, by the mean error. Asserts that the shipped
    /// weights are what that procedure selects on all seven styles, that the production path (<see cref="StyleTranslator"/>
    /// through the rule) is the candidate studied, and the nested held-out figures against the unchanged neutral and
    /// against timing alone (no posture).
    /// </summary>
    public class DirectionTransferStudyTests
    {
        // Nested held out, by the mean, measured on this corpus 2026-12-24 (after gait neutrals are chosen by phase): forward
        // styles on the backward walk 12.24 cm, 12 of 14 (timing alone 12.59, 8 of 14; neutral 12.64); backward styles on
        // the forward walks 9.13 cm, 12 of 14 (timing alone 9.40, 12 of 14; neutral 9.67). Held out on these clips, not on
        // another dataset: the corpus has one actor and 7 styles.
        // After the one foot plant (issue 21, apply's output moved): forward on backward 12.34 cm, 11 of 14 by the mean (13
        // of 14 by the count, 12.19 cm). Issue 21's second round (root skate removal frame by frame, locks begun where the
        // weight crossed): 12.35 cm, 10 of 14 by the mean (13 of 14 by the count, 12.22 cm).
        const int ForwardOnBackwardNestedBeats = 10;
        const int BackwardOnForwardNestedBeats = 12;
        // The candidate and the production rule build the same tables; what differs is float summation order at most.
        const double SamePathToleranceCm = 1e-6;

        [Test]
        public void LeaveOneStyleOut_HeldOut_BothWays()
        {
            string dir = Path.Combine(TestData.RequireSharedData(), "bandai-namco-1");
            var candidates = new List<Candidate>();
            for (int i = 0; i <= 10; i++) candidates.Add(new Candidate(i / 10.0, i / 10.0));
            for (int i = 1; i <= 10; i++) candidates.Add(new Candidate(i / 10.0, 0));
            for (int u = 0; u <= 5; u++)
                for (int l = 1; l <= 5; l++)
                    if (u != l) candidates.Add(new Candidate(u / 5.0, l / 5.0));
            int[] all = Enumerable.Range(0, candidates.Count).ToArray();
            int[] diagonal = all.Where(k => candidates[k].Upper == candidates[k].Lower).ToArray();
            int[] upperOnly = all.Where(k => candidates[k].Lower == 0).ToArray();
            int[] legsOnly = all.Where(k => candidates[k].Upper == 0).ToArray();
            var families = new[] { ("all parts, one weight", diagonal), ("upper body only", upperOnly), ("legs only", legsOnly), ("per part (upper, legs)", all) };

            foreach (bool forwardOnBackward in new[] { true, false })
            {
                Case[] cases = forwardOnBackward ? DirectionTransferStudy.ForwardOnBackward(dir) : DirectionTransferStudy.BackwardOnForward(dir);
                double[][] errors = DirectionTransferStudy.Errors(cases, candidates);
                double neutralMean = cases.Average(c => c.NeutralCm);
                TestContext.WriteLine($"## {(forwardOnBackward ? "forward style on backward target" : "backward style on forward target")}; neutral {neutralMean:F3} cm");
                TestContext.WriteLine("| candidate | mean cm | beats neutral |");
                for (int k = 0; k < candidates.Count; k++)
                {
                    double[] column = errors.Select(row => row[k]).ToArray();
                    TestContext.WriteLine($"| {candidates[k]} | {column.Average():F3} | {DirectionTransferStudy.Beats(cases, column)}/{cases.Length} |");
                }
                foreach (bool byCount in new[] { true, false })
                    foreach ((string name, int[] family) in families)
                    {
                        double[] held = DirectionTransferStudy.HeldOut(cases, errors, family, out int[] chosen, byCount);
                        string picks = string.Join(", ", DirectionTransferStudy.Styles.Select(s => $"{s}: {candidates[chosen[Array.FindIndex(cases, c => c.Style == s)]]}"));
                        TestContext.WriteLine($"held out ({(byCount ? "chosen by count" : "chosen by mean")}), {name}: {held.Average():F3} cm, beats {DirectionTransferStudy.Beats(cases, held)}/{cases.Length} ({picks})");
                    }

                // Nested: the family chosen inside the folds as well. And timing alone (no posture on any part: the
                // style's cadence and speed and the foot correction), the baseline posture has to beat.
                int[][] familyIndices = families.Select(f => f.Item2).ToArray();
                foreach (bool byCount in new[] { true, false })
                {
                    double[] nested = DirectionTransferStudy.NestedHeldOut(cases, errors, familyIndices, byCount, out int[] family, out int[] pick);
                    string picks = string.Join(", ", DirectionTransferStudy.Styles.Select(s =>
                    {
                        int i = Array.FindIndex(cases, c => c.Style == s);
                        return $"{s}: {families[family[i]].Item1} / {candidates[pick[i]]}";
                    }));
                    TestContext.WriteLine($"nested held out ({(byCount ? "chosen by count" : "chosen by mean")}): {nested.Average():F3} cm, beats {DirectionTransferStudy.Beats(cases, nested)}/{cases.Length} ({picks})");
                }
                int timingOnly = candidates.FindIndex(c => c.Upper == 0 && c.Lower == 0);
                double[] timing = errors.Select(row => row[timingOnly]).ToArray();
                TestContext.WriteLine($"timing alone (no posture): {timing.Average():F3} cm, beats {DirectionTransferStudy.Beats(cases, timing)}/{cases.Length}");

                // The rule as shipped, through the production path, is the candidate studied.
                Candidate rule = forwardOnBackward ? new Candidate(DirectionRule.PostureOnlyWeight, DirectionRule.PostureOnlyWeight) : new Candidate(0, DirectionRule.BackwardSourceLegWeight);
                int ruleColumn = candidates.FindIndex(c => Math.Abs(c.Upper - rule.Upper) < 1e-12 && Math.Abs(c.Lower - rule.Lower) < 1e-12);
                Assert.GreaterOrEqual(ruleColumn, 0, "the rule is among the candidates");
                for (int i = 0; i < cases.Length; i++)
                {
                    TranslationResult production = StyleTranslator.Apply(cases[i].Set, cases[i].Target);
                    Assert.AreEqual(errors[i][ruleColumn], BodyFrameError.Measure(production.Clip, cases[i].Real).MeanCm, SamePathToleranceCm, cases[i].Label);
                    CollectionAssert.AreEqual(new[] { DirectionRule.Note(cases[i].Set.Source.Travel, TravelDirections.Classify(cases[i].Target)) }, production.Warnings, cases[i].Label);
                }

                // What ships is what the procedure selects on all seven styles; its nested held-out figures beat the
                // unchanged neutral and timing alone.
                (int shippedFamily, int shippedCandidate) = DirectionTransferStudy.SelectOnAll(cases, errors, familyIndices, byCount: false);
                TestContext.WriteLine($"selected on all styles: {families[shippedFamily].Item1} / {candidates[shippedCandidate]}");
                Assert.AreEqual(ruleColumn, shippedCandidate, $"the shipped rule is the selection ({candidates[shippedCandidate]})");
                double[] adopted = DirectionTransferStudy.NestedHeldOut(cases, errors, familyIndices, false, out _, out _);
                Assert.GreaterOrEqual(DirectionTransferStudy.Beats(cases, adopted), forwardOnBackward ? ForwardOnBackwardNestedBeats : BackwardOnForwardNestedBeats, "nested held-out cases beating the neutral");
                Assert.Less(adopted.Average(), neutralMean, "nested held-out mean against the unchanged neutral");
                Assert.Less(adopted.Average(), timing.Average(), "nested held-out mean against timing alone: posture adds");
            }
        }
    }
}

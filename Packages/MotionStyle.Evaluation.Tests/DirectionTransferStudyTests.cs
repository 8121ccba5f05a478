#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Tests;
using MotionStyle.Authoring.Features;
using MotionStyle.Authoring.Translation;
using NUnit.Framework;
using Candidate = MotionStyle.Evaluation.Tests.DirectionTransferStudy.Candidate;
using Case = MotionStyle.Evaluation.Tests.DirectionTransferStudy.Case;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// The study behind <see cref="DirectionRule"/>'s weights, on the shared dataset-1 walks: every candidate (the cycle
    /// form's phase mean at a weight on the upper body and one on the legs) on every case, both ways, and the
    /// leave-one-style-out figures per family of candidates, choosing on six styles by the cases beating the unchanged
    /// neutral (ties to the lower mean) and scoring the seventh. Asserts the held-out figures of the rule adopted for each
    /// way and that the production path (<see cref="StyleTranslator"/> through the rule) is the candidate studied.
    /// </summary>
    public class DirectionTransferStudyTests
    {
        // Held out, forward styles on the backward walk: six folds chose 0.4 on every part (happy's 0.6); 12 of 14 beat the
        // neutral, mean 12.13 cm. Before the backward neutral's travel (on joint_Root) was read onto the hips
        // (MotionRoot.CarriedBy), 14 of 14 at 12.27 cm.
        const int ForwardOnBackwardHeldOutBeats = 12;
        // Held out, backward styles on the forward walks: the legs alone; 10 of 14, mean 9.26 cm (9.34 before CarriedBy).
        const int BackwardOnForwardHeldOutBeats = 10;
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
                var heldOut = new Dictionary<string, double[]>();
                foreach (bool byCount in new[] { true, false })
                    foreach ((string name, int[] family) in families)
                    {
                        double[] held = DirectionTransferStudy.HeldOut(cases, errors, family, out int[] chosen, byCount);
                        if (byCount) heldOut[name] = held;
                        string picks = string.Join(", ", DirectionTransferStudy.Styles.Select(s => $"{s}: {candidates[chosen[Array.FindIndex(cases, c => c.Style == s)]]}"));
                        TestContext.WriteLine($"held out ({(byCount ? "chosen by count" : "chosen by mean")}), {name}: {held.Average():F3} cm, beats {DirectionTransferStudy.Beats(cases, held)}/{cases.Length} ({picks})");
                    }

                // The rule as shipped, through the production path, is the candidate studied.
                Candidate rule = forwardOnBackward ? new Candidate(DirectionRule.PostureOnlyWeight, DirectionRule.PostureOnlyWeight) : new Candidate(0, DirectionRule.BackwardSourceLegWeight);
                int ruleColumn = candidates.FindIndex(c => Math.Abs(c.Upper - rule.Upper) < 1e-12 && Math.Abs(c.Lower - rule.Lower) < 1e-12);
                Assert.GreaterOrEqual(ruleColumn, 0, "the rule is among the candidates");
                for (int i = 0; i < cases.Length; i++)
                {
                    TranslationResult production = StyleTranslator.Apply(cases[i].Set, cases[i].Target);
                    Assert.AreEqual(errors[i][ruleColumn], BodyFrameError.Measure(production.Clip, cases[i].Real).MeanCm, SamePathToleranceCm, cases[i].Label);
                    CollectionAssert.AreEqual(new[] { DirectionRule.Note(cases[i].Set.Travel, TravelDirections.Classify(cases[i].Target)) }, production.Warnings, cases[i].Label);
                }

                double[] adopted = heldOut[forwardOnBackward ? "all parts, one weight" : "legs only"];
                Assert.GreaterOrEqual(DirectionTransferStudy.Beats(cases, adopted), forwardOnBackward ? ForwardOnBackwardHeldOutBeats : BackwardOnForwardHeldOutBeats, "held-out cases beating the neutral");
                Assert.Less(adopted.Average(), neutralMean, "held-out mean against the unchanged neutral");
                foreach ((string name, _) in families)
                    Assert.LessOrEqual(adopted.Average(), heldOut[name].Average() + 1e-9, $"the adopted family wins held out against '{name}'");
            }
        }
    }
}

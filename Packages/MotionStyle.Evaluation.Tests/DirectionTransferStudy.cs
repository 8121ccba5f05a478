#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Threading.Tasks;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Tests;
using MotionStyle.Authoring.Translation;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// The cases and candidate rules of the opposite-direction transfer study (shared dataset-1 walks): forward styles on
    /// the backward neutral, and backward styles on the forward neutrals, each candidate scored by
    /// <see cref="BodyFrameError"/> against the real styled take, and the leave-one-style-out cross-validation that picks a
    /// candidate on six styles and scores it on the seventh.
    /// </summary>
    static class DirectionTransferStudy
    {
        public static readonly string[] Styles = { "active", "angry", "childish", "chimpira", "feminine", "giant", "happy" };

        /// <summary>A candidate: the cycle form's phase mean at <see cref="Upper"/> on the upper body and <see cref="Lower"/> on the legs and root.</summary>
        public readonly struct Candidate
        {
            public Candidate(double upper, double lower) { Upper = upper; Lower = lower; }
            public double Upper { get; }
            public double Lower { get; }
            public override string ToString() => Upper == Lower ? $"all parts {Upper:0.0}" : $"upper {Upper:0.0}, legs {Lower:0.0}";
        }

        /// <summary>One (style, pair) case: the set, the target, the real styled take and the unchanged neutral's error.</summary>
        public sealed class Case
        {
            public string Style = "";
            public string Label = "";
            public SecondaryFeatureSet Set = null!;
            public MotionClip Target = null!;
            public MotionClip Real = null!;
            public double NeutralCm;
        }

        static MotionClip Read(string dir, string name) => BvhReader.ReadFile(Path.Combine(dir, $"dataset-1_{name}.bvh"));

        /// <summary>Forward styles (both forward takes, against the forward neutrals) on the backward neutral, scored against the real backward take.</summary>
        public static Case[] ForwardOnBackward(string dir)
        {
            MotionClip[] neutrals = { Read(dir, "walk_normal_001"), Read(dir, "walk_normal_002") };
            MotionClip target = Read(dir, "walk-back_normal_001");
            var cases = new List<Case>();
            foreach (string style in Styles)
                foreach (string take in new[] { "001", "002" })
                    cases.Add(new Case { Style = style, Label = $"{style} {take}", Target = target, Real = Read(dir, $"walk-back_{style}_001"),
                        Set = FeatureExtractor.Extract(Read(dir, $"walk_{style}_{take}"), neutrals).Set });
            return Score(cases);
        }

        /// <summary>Backward styles (against the one backward neutral) on each forward neutral, scored against that take's real forward walk.</summary>
        public static Case[] BackwardOnForward(string dir)
        {
            MotionClip[] neutrals = { Read(dir, "walk-back_normal_001") };
            var cases = new List<Case>();
            foreach (string style in Styles)
            {
                SecondaryFeatureSet set = FeatureExtractor.Extract(Read(dir, $"walk-back_{style}_001"), neutrals).Set;
                foreach (string take in new[] { "001", "002" })
                    cases.Add(new Case { Style = style, Label = $"{style} on {take}", Target = Read(dir, $"walk_normal_{take}"), Real = Read(dir, $"walk_{style}_{take}"), Set = set });
            }
            return Score(cases);
        }

        static Case[] Score(List<Case> cases)
        {
            Parallel.ForEach(cases, new ParallelOptions { MaxDegreeOfParallelism = 2 }, c => c.NeutralCm = BodyFrameError.Measure(c.Target, c.Real).MeanCm);
            return cases.ToArray();
        }

        /// <summary>The error of every case under every candidate, <c>[case][candidate]</c>, cm.</summary>
        public static double[][] Errors(Case[] cases, IReadOnlyList<Candidate> candidates)
        {
            var errors = new double[cases.Length][];
            for (int i = 0; i < cases.Length; i++) errors[i] = new double[candidates.Count];
            int jobs = cases.Length * candidates.Count;
            Parallel.For(0, jobs, new ParallelOptions { MaxDegreeOfParallelism = 2 }, j =>
            {
                Case c = cases[j / candidates.Count];
                SecondaryFeatureSet set = MeanPoseSet(c.Set, candidates[j % candidates.Count], TravelDirections.Classify(c.Target));
                errors[j / candidates.Count][j % candidates.Count] = BodyFrameError.Measure(StyleTranslator.Apply(set, c.Target).Clip, c.Real).MeanCm;
            });
            return errors;
        }

        /// <summary>
        /// A copy of <paramref name="set"/> whose cycle form is its phase mean (posture plus movement) scaled per body part,
        /// recorded as travelling <paramref name="travel"/> (so it applies whole) and without its residual: at equal weights,
        /// exactly what <see cref="DirectionRule"/>'s posture-only transfer tabulates.
        /// </summary>
        public static SecondaryFeatureSet MeanPoseSet(SecondaryFeatureSet set, Candidate candidate, TravelDirection travel)
        {
            SecondaryFeatureSet copy = Copy(set, travel);
            CycleForm cycle = set.Cycle!;
            double[][] full = DirectionRule.Offsets(cycle, DirectionTransfer.Full);
            int n = full.Length, dofs = set.DofCount;
            var mean = new double[dofs];
            for (int k = 0; k < n; k++)
                for (int d = 0; d < dofs; d++) mean[d] += full[k][d] / n;
            for (int d = 0; d < dofs; d++) mean[d] *= IsUpperBody(set.Dofs[d].Name) ? candidate.Upper : candidate.Lower;
            var posture = new double[n][];
            var movement = new double[n][];
            for (int k = 0; k < n; k++) { posture[k] = (double[])mean.Clone(); movement[k] = new double[dofs]; }
            copy.Cycle = new CycleForm
            {
                Posture = posture, Movement = movement, Cycles = cycle.Cycles,
                StylePeriodSeconds = cycle.StylePeriodSeconds, NeutralPeriodSeconds = cycle.NeutralPeriodSeconds,
            };
            copy.Residual = null;
            copy.Source.Travel = travel;
            return copy;
        }

        /// <summary>A shallow copy of <paramref name="set"/> recorded as travelling <paramref name="travel"/>.</summary>
        public static SecondaryFeatureSet Copy(SecondaryFeatureSet set, TravelDirection travel)
        {
            var copy = new SecondaryFeatureSet(set.Version);
            foreach (PropertyInfo p in typeof(SecondaryFeatureSet).GetProperties())
            {
                if (p.CanWrite) p.SetValue(copy, p.GetValue(set));
                // The groups (Source, Temporal, Timeline, Neutral) are read-only references: copy their members.
                else if (p.PropertyType.Namespace == typeof(SecondaryFeatureSet).Namespace && p.GetValue(set) is object group)
                    foreach (PropertyInfo q in p.PropertyType.GetProperties())
                        if (q.CanWrite) q.SetValue(p.GetValue(copy), q.GetValue(group));
            }
            copy.Source.Travel = travel;
            return copy;
        }

        /// <summary>Upper body: everything but the legs (<see cref="BodyParts.IsLeg"/>), the classifier the rule itself uses.</summary>
        public static bool IsUpperBody(string dof) => !BodyParts.IsLeg(BodyParts.OfDof(dof));

        /// <summary>
        /// Leave one style out: for each style, the candidate of <paramref name="family"/> (indices into the error columns)
        /// with the lowest mean error on the other styles' cases, scored on the held-out style's cases. Returns the
        /// held-out error per case and the chosen candidate per style. <paramref name="byCount"/> chooses by the number of
        /// training cases beating the neutral (ties to the lower mean) instead of by the mean.
        /// </summary>
        public static double[] HeldOut(Case[] cases, double[][] errors, int[] family, out int[] chosenPerCase, bool byCount = false)
        {
            var heldOut = new double[cases.Length];
            chosenPerCase = new int[cases.Length];
            foreach (string style in Styles)
            {
                int best = Choose(cases, errors, family, c => c.Style != style, byCount);
                for (int i = 0; i < cases.Length; i++)
                    if (cases[i].Style == style) { heldOut[i] = errors[i][best]; chosenPerCase[i] = best; }
            }
            return heldOut;
        }

        /// <summary>
        /// Nested leave one style out, so the family is chosen inside the folds too: for each held-out style, every family
        /// is scored by a leave-one-style-out over the six other styles alone (by the same criterion), the best family's
        /// candidate is then chosen on those six and scored on the held-out style. Returns the held-out error per case, the
        /// family (index into <paramref name="families"/>) and candidate chosen per case.
        /// </summary>
        public static double[] NestedHeldOut(Case[] cases, double[][] errors, int[][] families, bool byCount, out int[] familyPerCase, out int[] chosenPerCase)
        {
            var heldOut = new double[cases.Length];
            familyPerCase = new int[cases.Length];
            chosenPerCase = new int[cases.Length];
            foreach (string outer in Styles)
            {
                int bestFamily = 0, bestBeats = -1;
                double bestMean = double.PositiveInfinity;
                for (int f = 0; f < families.Length; f++)
                {
                    double sum = 0;
                    int count = 0, beats = 0;
                    foreach (string inner in Styles)
                    {
                        if (inner == outer) continue;
                        int k = Choose(cases, errors, families[f], c => c.Style != outer && c.Style != inner, byCount);
                        for (int i = 0; i < cases.Length; i++)
                            if (cases[i].Style == inner) { sum += errors[i][k]; count++; if (errors[i][k] < cases[i].NeutralCm) beats++; }
                    }
                    if (Better(byCount, beats, sum / count, bestBeats, bestMean)) { bestFamily = f; bestBeats = beats; bestMean = sum / count; }
                }
                int chosen = Choose(cases, errors, families[bestFamily], c => c.Style != outer, byCount);
                for (int i = 0; i < cases.Length; i++)
                    if (cases[i].Style == outer) { heldOut[i] = errors[i][chosen]; familyPerCase[i] = bestFamily; chosenPerCase[i] = chosen; }
            }
            return heldOut;
        }

        /// <summary>
        /// The procedure on every style (what ships): the family with the best leave-one-style-out figure, then its candidate
        /// best on all cases. Returns the family's index into <paramref name="families"/> and the candidate's column.
        /// </summary>
        public static (int Family, int Candidate) SelectOnAll(Case[] cases, double[][] errors, int[][] families, bool byCount)
        {
            int bestFamily = 0, bestBeats = -1;
            double bestMean = double.PositiveInfinity;
            for (int f = 0; f < families.Length; f++)
            {
                double[] held = HeldOut(cases, errors, families[f], out _, byCount);
                if (Better(byCount, Beats(cases, held), held.Average(), bestBeats, bestMean)) { bestFamily = f; bestBeats = Beats(cases, held); bestMean = held.Average(); }
            }
            return (bestFamily, Choose(cases, errors, families[bestFamily], _ => true, byCount));
        }

        /// <summary>The candidate of <paramref name="family"/> best on the cases <paramref name="training"/> admits.</summary>
        static int Choose(Case[] cases, double[][] errors, int[] family, Func<Case, bool> training, bool byCount)
        {
            int best = family[0], bestBeats = -1;
            double bestMean = double.PositiveInfinity;
            foreach (int k in family)
            {
                double sum = 0;
                int count = 0, beats = 0;
                for (int i = 0; i < cases.Length; i++)
                    if (training(cases[i]))
                    {
                        sum += errors[i][k];
                        count++;
                        if (errors[i][k] < cases[i].NeutralCm) beats++;
                    }
                if (Better(byCount, beats, sum / count, bestBeats, bestMean)) { bestMean = sum / count; bestBeats = beats; best = k; }
            }
            return best;
        }

        // By mean error, or (byCount) by cases beating the neutral, ties to the lower mean.
        static bool Better(bool byCount, int beats, double mean, int bestBeats, double bestMean) =>
            byCount ? beats > bestBeats || beats == bestBeats && mean < bestMean - 1e-12 : mean < bestMean - 1e-12;

        /// <summary>Cases closer to the real take than the unchanged neutral.</summary>
        public static int Beats(Case[] cases, double[] errors)
        {
            int n = 0;
            for (int i = 0; i < cases.Length; i++) if (errors[i] < cases[i].NeutralCm) n++;
            return n;
        }
    }
}

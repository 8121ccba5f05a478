#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Threading.Tasks;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Feet;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Evaluation
{
    /// <summary>
    /// Style translation measured on a corpus of real takes (file names <c>{prefix}_{content}_{style}_{take}.bvh</c>,
    /// <c>normal</c> the neutral style): for each style and each ordered pair of different takes A, B of it, the style
    /// is extracted from A, applied to B's neutral, and the output scored against B.
    /// </summary>
    /// <remarks>
    /// <para>Protocol, so the numbers can be reproduced:</para>
    /// <list type="bullet">
    /// <item>B's neutral is the neutral take with B's take number (takes are paired by number); a pair whose B has no
    /// such neutral is skipped and listed.</item>
    /// <item>A's library of neutrals is every neutral take of the content except B's neutral, so the clip the style is
    /// applied to is never seen by the extraction.</item>
    /// <item>The method: <see cref="FeatureExtractor.Extract(MotionClip, IReadOnlyList{MotionClip}, ExtractionOptions)"/> of
    /// A against the library, <see cref="StyleTranslator.Apply(SecondaryFeatureSet, MotionClip, TranslationOptions)"/> to B's neutral (foot correction on).</item>
    /// <item>Baseline 1: B's neutral unchanged. Baseline 2: <see cref="AdditiveLayer"/> of A against the neutral the
    /// extraction chose, on B's neutral.</item>
    /// <item>Every output is scored with <see cref="BodyFrameError"/> against B (CoTW alignment of B onto the output);
    /// G of the alignment is reported beside; the duration error is the output's duration minus B's.</item>
    /// <item>Pair order within a style with takes t_0..t_{n-1} (by number): for k = 1..n-1, for each i, (t_i, t_{(i+k) mod n}).
    /// So the first n pairs use every take once as source and once as target; <see cref="CorpusEvaluationOptions.MaxPairsPerStyle"/>
    /// keeps the first pairs of this order.</item>
    /// <item>Recognisability: a <see cref="NearestCentroidClassifier"/> over <see cref="StyleDescriptors"/>, trained per content
    /// on every real take (styled and neutral, all styles of the corpus), applied to each output; the intended style is A's.</item>
    /// <item>Summaries are means over pairs; the overall row pools every pair. The results do not depend on the degree of
    /// parallelism.</item>
    /// </list>
    /// </remarks>
    public static partial class CorpusEvaluation
    {
        /// <summary>Evaluates the corpus in <paramref name="folder"/>.</summary>
        /// <exception cref="DirectoryNotFoundException">The folder does not exist.</exception>
        /// <exception cref="ArgumentException">No styled takes with neutrals, or a requested style is absent.</exception>
        public static EvaluationResults Run(string folder, CorpusEvaluationOptions? options = null) => Run(Corpus.Scan(folder), options);

        /// <summary>Evaluates <paramref name="corpus"/>.</summary>
        public static EvaluationResults Run(Corpus corpus, CorpusEvaluationOptions? options = null)
        {
            if (corpus == null) throw new ArgumentNullException(nameof(corpus));
            options ??= new CorpusEvaluationOptions();
            options.Validate();
            var results = new EvaluationResults
            {
                Corpus = corpus.Folder.Length > 0 ? Path.GetFileName(Path.GetFullPath(corpus.Folder).TrimEnd(Path.DirectorySeparatorChar, '/')) : "",
                MaxPairsPerStyle = options.MaxPairsPerStyle,
            };

            IReadOnlyList<string> allStyles = corpus.Styles();
            var styles = new List<string>();
            if (options.Styles != null)
            {
                foreach (string s in options.Styles)
                {
                    string st = s.Trim().ToLowerInvariant();
                    if (st.Length == 0) continue;
                    if (!Contains(allStyles, st))
                        throw new ArgumentException($"Style '{s}' is not in the corpus (it has: {string.Join(", ", allStyles)}).", nameof(options));
                    if (!styles.Contains(st)) styles.Add(st);
                }
                styles.Sort(StringComparer.Ordinal);
            }
            else styles.AddRange(allStyles);
            if (styles.Count == 0) throw new ArgumentException("The corpus has no styled takes.", nameof(corpus));
            results.Styles = styles.ToArray();

            // The plan: every pair, in a fixed order.
            var plan = new List<Planned>();
            foreach (string content in corpus.Contents())
            {
                IReadOnlyList<CorpusTake> neutrals = corpus.Neutrals(content);
                foreach (string style in styles)
                {
                    IReadOnlyList<CorpusTake> takes = corpus.TakesOf(content, style);
                    int n = takes.Count, added = 0;
                    if (n < 2) { if (n == 1) results.Skipped.Add($"{content}/{style}: one take only, no pair"); continue; }
                    for (int k = 1; k < n; k++)
                        for (int i = 0; i < n; i++)
                        {
                            if (options.MaxPairsPerStyle.HasValue && added >= options.MaxPairsPerStyle.Value) break;
                            CorpusTake a = takes[i], b = takes[(i + k) % n];
                            CorpusTake? bn = null;
                            foreach (CorpusTake t in neutrals) if (t.Take == b.Take) bn = t;
                            if (bn == null) { results.Skipped.Add($"{a.Name} -> {b.Name}: no neutral take {b.Take:000}"); continue; }
                            var library = new List<CorpusTake>();
                            foreach (CorpusTake t in neutrals) if (t != bn) library.Add(t);
                            if (library.Count == 0) { results.Skipped.Add($"{a.Name} -> {b.Name}: no neutral left for the library"); continue; }
                            plan.Add(new Planned(content, style, a, b, bn, library));
                            added++;
                        }
                }
            }

            // Clips, read once.
            var clips = new Dictionary<string, MotionClip>(StringComparer.Ordinal);
            foreach (CorpusTake t in corpus.Takes) clips[t.Name] = BvhReader.ReadFile(t.Path);
            var parallel = new ParallelOptions { MaxDegreeOfParallelism = options.MaxDegreeOfParallelism };

            // Classifier per content, trained on every real take; and one without each take, for leave-one-out and for
            // recognising an output without its source take A among the training samples.
            var models = new Dictionary<string, ContentModel>(StringComparer.Ordinal);
            var labels = new SortedSet<string>(StringComparer.Ordinal);
            foreach (CorpusTake t in corpus.Takes) labels.Add(t.Style);
            var labelList = new List<string>(labels);
            results.RealConfusion = new ConfusionMatrix(labelList);
            results.MethodConfusion = new ConfusionMatrix(labelList);
            results.MethodConfusionHeldOut = new ConfusionMatrix(labelList);
            results.AdditiveConfusion = new ConfusionMatrix(labelList);
            foreach (string content in corpus.Contents())
            {
                var neutralClips = new List<MotionClip>();
                foreach (CorpusTake t in corpus.Neutrals(content)) neutralClips.Add(clips[t.Name]);
                if (neutralClips.Count == 0) continue;
                DescriptorBaseline baseline = DescriptorBaseline.Of(neutralClips);
                var takes = new List<CorpusTake>();
                foreach (CorpusTake t in corpus.Takes) if (t.Content == content) takes.Add(t);
                var features = new double[takes.Count][];
                Parallel.For(0, takes.Count, parallel, i => features[i] = StyleDescriptors.Compute(clips[takes[i].Name], baseline));
                var model = new ContentModel(baseline, takes, features);
                models[content] = model;
                if (results.DescriptorNames.Length == 0) results.DescriptorNames = StyleDescriptors.Names(BodyFrame.For(neutralClips[0].Skeleton));
                for (int i = 0; i < takes.Count; i++)
                {
                    NearestCentroidClassifier? without = model.Without(takes[i].Name);
                    if (without != null) results.RealConfusion.Add(takes[i].Style, without.Predict(features[i]));
                }
            }
            results.RealLeaveOneOutAccuracy = results.RealConfusion.Accuracy;

            // The neutral baseline and the real takes' own skate depend on B only.
            var targets = new List<(CorpusTake b, CorpusTake bn)>();
            var seen = new HashSet<string>(StringComparer.Ordinal);
            foreach (Planned p in plan) if (seen.Add(p.B.Name)) targets.Add((p.B, p.BN));
            var neutralScores = new ClipScore[targets.Count];
            var realSkates = new double[targets.Count];
            Parallel.For(0, targets.Count, parallel, i =>
            {
                MotionClip b = clips[targets[i].b.Name], bn = clips[targets[i].bn.Name];
                LegRig legs = LegDetection.Detect(b.Skeleton);
                ContentModel model = models[targets[i].b.Content];
                neutralScores[i] = Score(bn, b, options.Error, Skate(bn, legs, FootContactDetector.Detect(bn, legs)), model, null);
                realSkates[i] = Skate(b, legs, FootContactDetector.Detect(b, legs));
            });
            var targetIndex = new Dictionary<string, int>(StringComparer.Ordinal);
            for (int i = 0; i < targets.Count; i++) targetIndex[targets[i].b.Name] = i;

            var evaluated = new PairEvaluation[plan.Count];
            int done = 0;
            Parallel.For(0, plan.Count, parallel, i =>
            {
                Planned p = plan[i];
                evaluated[i] = EvaluatePair(p, clips, options, models[p.Content], neutralScores[targetIndex[p.B.Name]], realSkates[targetIndex[p.B.Name]]);
                int count = System.Threading.Interlocked.Increment(ref done);
                options.Progress?.Invoke($"[{count}/{plan.Count}] {p.A.Name} -> {p.BN.Name} vs {p.B.Name}: {evaluated[i].Method.ErrorCm:F2} cm (neutral {evaluated[i].Neutral.ErrorCm:F2}, additive {evaluated[i].Additive.ErrorCm:F2})");
            });
            results.Pairs.AddRange(evaluated);
            foreach (PairEvaluation e in evaluated)
            {
                results.MethodConfusion.Add(e.Style, e.Method.Predicted);
                results.MethodConfusionHeldOut.Add(e.Style, e.Method.PredictedHeldOut);
                results.AdditiveConfusion.Add(e.Style, e.Additive.Predicted);
            }

            foreach (string style in styles)
            {
                var group = results.Pairs.FindAll(e => e.Style == style);
                if (group.Count > 0) results.PerStyle.Add(Summarise(style, group));
            }
            results.Overall = Summarise("overall", results.Pairs);

            if (options.TemporalSurvey) results.Temporal = Temporal(corpus, styles, clips, options, parallel);
            return results;
        }

        static PairEvaluation EvaluatePair(Planned p, Dictionary<string, MotionClip> clips, CorpusEvaluationOptions options,
            ContentModel model, ClipScore neutralScore, double realSkate)
        {
            MotionClip a = clips[p.A.Name], b = clips[p.B.Name], bn = clips[p.BN.Name];
            var library = new List<MotionClip>();
            foreach (CorpusTake t in p.Library) library.Add(clips[t.Name]);
            ExtractionResult extraction = FeatureExtractor.Extract(a, library, options.Extraction);
            SecondaryFeatureSet set = extraction.Set;
            TranslationResult translation = StyleTranslator.Apply(set, bn, options.Translation);
            LegRig legs = LegDetection.Detect(b.Skeleton);
            double before = translation.SkateBefore?.Overall.MeanSlideCmPerFrame ?? double.NaN;
            double after = translation.SkateAfter?.Overall.MeanSlideCmPerFrame ?? before;
            MotionClip chosen = clips[set.Neutral.Name];
            MotionClip additive = AdditiveLayer.Apply(a, chosen, bn);
            FootContacts neutralContacts = FootContactDetector.Detect(bn, legs);
            var e = new PairEvaluation
            {
                Style = p.Style,
                Content = p.Content,
                Source = p.A.Name,
                Target = p.B.Name,
                TargetNeutral = p.BN.Name,
                Library = p.Library.ConvertAll(t => t.Name).ToArray(),
                ChosenNeutral = set.Neutral.Name,
                Alignment = translation.Alignment,
                RealDurationSeconds = b.DurationSeconds,
                TimeScale = translation.TimeScale,
                TemporalLength = set.Temporal.LengthRatio,
                TemporalCycle = set.Temporal.CycleRatio,
                Method = Score(translation.Clip, b, options.Error, after, model, p.A.Name),
                Neutral = neutralScore,
                Additive = Score(additive, b, options.Error, Skate(additive, legs, neutralContacts), model, p.A.Name),
                SkateBeforeCmPerFrame = before,
                SkateAfterCmPerFrame = after,
                RealSkateCmPerFrame = realSkate,
            };
            if (options.KeepClips)
                e.Clips = new PairClips
                {
                    Neutral = bn, Translated = translation.Clip, Real = b, Additive = additive, Extraction = extraction,
                    TranslatedContacts = translation.Contacts,
                };
            return e;
        }

        static ClipScore Score(MotionClip output, MotionClip real, BodyFrameErrorOptions error, double skate, ContentModel model, string? source)
        {
            BodyFrameErrorResult r = BodyFrameError.Measure(output, real, error);
            double d = output.DurationSeconds - real.DurationSeconds;
            double[] descriptors = StyleDescriptors.Compute(output, model.Baseline);
            string predicted = model.All.Predict(descriptors);
            NearestCentroidClassifier? heldOut = source != null ? model.Without(source) : null;
            return new ClipScore
            {
                ErrorCm = r.MeanCm,
                Similarity = r.Similarity,
                DurationSeconds = output.DurationSeconds,
                DurationErrorSeconds = d,
                DurationErrorRelative = real.DurationSeconds > 0 ? Math.Abs(d) / real.DurationSeconds : 0,
                SkateCmPerFrame = skate,
                Predicted = predicted,
                PredictedHeldOut = heldOut != null ? heldOut.Predict(descriptors) : predicted,
            };
        }

        static double Skate(MotionClip clip, LegRig legs, FootContacts contacts) => SkateMetric.Measure(clip, legs, contacts).Overall.MeanSlideCmPerFrame;

        static StyleSummary Summarise(string style, List<PairEvaluation> group)
        {
            int n = group.Count, beatsNeutral = 0, beatsAdditive = 0;
            double before = 0, after = 0, real = 0;
            foreach (PairEvaluation e in group)
            {
                if (e.Method.ErrorCm < e.Neutral.ErrorCm) beatsNeutral++;
                if (e.Method.ErrorCm < e.Additive.ErrorCm) beatsAdditive++;
                before += e.SkateBeforeCmPerFrame; after += e.SkateAfterCmPerFrame; real += e.RealSkateCmPerFrame;
            }
            return new StyleSummary
            {
                Style = style,
                Pairs = n,
                Method = Summary(group, e => e.Method),
                Neutral = Summary(group, e => e.Neutral),
                Additive = Summary(group, e => e.Additive),
                BeatsNeutralShare = n > 0 ? (double)beatsNeutral / n : 0,
                BeatsAdditiveShare = n > 0 ? (double)beatsAdditive / n : 0,
                SkateBeforeCmPerFrame = n > 0 ? before / n : 0,
                SkateAfterCmPerFrame = n > 0 ? after / n : 0,
                RealSkateCmPerFrame = n > 0 ? real / n : 0,
            };
        }

        static ScoreSummary Summary(List<PairEvaluation> group, Func<PairEvaluation, ClipScore> pick)
        {
            int n = group.Count;
            if (n == 0) return new ScoreSummary();
            double err = 0, g = 0, rel = 0, sec = 0, skate = 0;
            int hit = 0, hitHeldOut = 0;
            foreach (PairEvaluation e in group)
            {
                ClipScore s = pick(e);
                err += s.ErrorCm; g += s.Similarity; rel += s.DurationErrorRelative; sec += Math.Abs(s.DurationErrorSeconds); skate += s.SkateCmPerFrame;
                if (s.Predicted == e.Style) hit++;
                if (s.PredictedHeldOut == e.Style) hitHeldOut++;
            }
            double mean = err / n, ss = 0;
            foreach (PairEvaluation e in group) ss += (pick(e).ErrorCm - mean) * (pick(e).ErrorCm - mean);
            return new ScoreSummary
            {
                MeanErrorCm = mean,
                SdErrorCm = n > 1 ? Math.Sqrt(ss / (n - 1)) : 0,
                MeanSimilarity = g / n,
                MeanDurationErrorRelative = rel / n,
                MeanDurationErrorSeconds = sec / n,
                MeanSkateCmPerFrame = skate / n,
                RecognisedShare = (double)hit / n,
                RecognisedShareHeldOut = (double)hitHeldOut / n,
            };
        }

        static (double mean, double sd) MeanSd(List<double> values)
        {
            if (values.Count == 0) return (double.NaN, double.NaN);
            double mean = 0;
            foreach (double v in values) mean += v;
            mean /= values.Count;
            double ss = 0;
            foreach (double v in values) ss += (v - mean) * (v - mean);
            return (mean, values.Count > 1 ? Math.Sqrt(ss / (values.Count - 1)) : 0);
        }

        static bool Contains(IReadOnlyList<string> list, string s)
        {
            foreach (string x in list) if (x == s) return true;
            return false;
        }

        /// <summary>The descriptor classifier of one content, trained on all its real takes, and without each one.</summary>
        sealed class ContentModel
        {
            readonly Dictionary<string, NearestCentroidClassifier?> _without = new Dictionary<string, NearestCentroidClassifier?>(StringComparer.Ordinal);

            public ContentModel(DescriptorBaseline baseline, List<CorpusTake> takes, double[][] features)
            {
                Baseline = baseline;
                var labels = takes.ConvertAll(t => t.Style);
                All = NearestCentroidClassifier.Train(labels, features);
                for (int i = 0; i < takes.Count; i++)
                {
                    var l = new List<string>();
                    var f = new List<double[]>();
                    for (int j = 0; j < takes.Count; j++)
                        if (j != i) { l.Add(labels[j]); f.Add(features[j]); }
                    // Without its only take a style has no centroid: such a classifier cannot recognise it, so it is not made.
                    _without[takes[i].Name] = l.Contains(labels[i]) ? NearestCentroidClassifier.Train(l, f) : null;
                }
            }

            public DescriptorBaseline Baseline { get; }
            public NearestCentroidClassifier All { get; }
            public NearestCentroidClassifier? Without(string take) => _without.TryGetValue(take, out NearestCentroidClassifier? c) ? c : null;
        }

        sealed class Planned
        {
            public Planned(string content, string style, CorpusTake a, CorpusTake b, CorpusTake bn, List<CorpusTake> library)
            {
                Content = content; Style = style; A = a; B = b; BN = bn; Library = library;
            }
            public string Content { get; }
            public string Style { get; }
            public CorpusTake A { get; }
            public CorpusTake B { get; }
            public CorpusTake BN { get; }
            public List<CorpusTake> Library { get; }
        }
    }
}

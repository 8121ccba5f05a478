#nullable enable
using System;
using System.Collections.Generic;
using System.Threading.Tasks;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;

namespace MotionStyle.Evaluation
{
    // The temporal-ratio survey (the paper's Table 2), beside the corpus evaluation that also runs it.
    public static partial class CorpusEvaluation
    {
        /// <summary>
        /// The temporal-ratio survey alone (the paper's Table 2): every styled take of <paramref name="styles"/> (null: all)
        /// extracted against every neutral take of its content.
        /// </summary>
        public static List<TemporalRow> TemporalSurvey(Corpus corpus, IReadOnlyList<string>? styles = null, CorpusEvaluationOptions? options = null)
        {
            if (corpus == null) throw new ArgumentNullException(nameof(corpus));
            options ??= new CorpusEvaluationOptions();
            options.Validate();
            var list = new List<string>(styles ?? corpus.Styles());
            var clips = new Dictionary<string, MotionClip>(StringComparer.Ordinal);
            foreach (CorpusTake t in corpus.Takes)
                if (t.IsNeutral || list.Contains(t.Style)) clips[t.Name] = BvhReader.ReadFile(t.Path);
            return Temporal(corpus, list, clips, options, new ParallelOptions { MaxDegreeOfParallelism = options.MaxDegreeOfParallelism });
        }

        static List<TemporalRow> Temporal(Corpus corpus, List<string> styles, Dictionary<string, MotionClip> clips, CorpusEvaluationOptions options, ParallelOptions parallel)
        {
            var jobs = new List<(string style, CorpusTake take, List<MotionClip> neutrals)>();
            foreach (string content in corpus.Contents())
            {
                var neutrals = new List<MotionClip>();
                foreach (CorpusTake t in corpus.Neutrals(content)) neutrals.Add(clips[t.Name]);
                if (neutrals.Count == 0) continue;
                foreach (string style in styles)
                    foreach (CorpusTake t in corpus.TakesOf(content, style)) jobs.Add((style, t, neutrals));
            }
            var measured = new TemporalTake[jobs.Count];
            Parallel.For(0, jobs.Count, parallel, i =>
            {
                SecondaryFeatureSet set = FeatureExtractor.Extract(clips[jobs[i].take.Name], jobs[i].neutrals, options.Extraction).Set;
                measured[i] = new TemporalTake { Take = jobs[i].take.Name, Neutral = set.Neutral.Name, Length = set.Temporal.LengthRatio, Cycle = set.Temporal.CycleRatio ?? double.NaN };
            });
            var rows = new List<TemporalRow>();
            foreach (string style in styles)
            {
                var row = new TemporalRow { Style = style };
                for (int i = 0; i < jobs.Count; i++) if (jobs[i].style == style) row.PerTake.Add(measured[i]);
                if (row.PerTake.Count == 0) continue;
                row.Takes = row.PerTake.Count;
                (row.LengthMean, row.LengthSd) = MeanSd(row.PerTake.ConvertAll(t => t.Length));
                (row.CycleMean, row.CycleSd) = MeanSd(row.PerTake.FindAll(t => !double.IsNaN(t.Cycle)).ConvertAll(t => t.Cycle));
                rows.Add(row);
            }
            return rows;
        }
    }
}

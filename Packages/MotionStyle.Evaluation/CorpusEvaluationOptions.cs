#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;

namespace MotionStyle.Evaluation
{
    /// <summary>Settings of <see cref="CorpusEvaluation"/>.</summary>
    public sealed class CorpusEvaluationOptions
    {
        /// <summary>Styles to evaluate (null: every non-neutral style of the corpus).</summary>
        public IReadOnlyList<string>? Styles { get; set; }
        /// <summary>At most this many ordered pairs per style (null: all); see <see cref="CorpusEvaluation"/> for the order.</summary>
        public int? MaxPairsPerStyle { get; set; }
        /// <summary>Pairs evaluated at once (at least 1).</summary>
        public int MaxDegreeOfParallelism { get; set; } = Math.Max(1, Environment.ProcessorCount);
        /// <summary>Extraction settings.</summary>
        public ExtractionOptions Extraction { get; set; } = new ExtractionOptions();
        /// <summary>Translation settings (foot correction on by default).</summary>
        public TranslationOptions Translation { get; set; } = new TranslationOptions();
        /// <summary>Error metric settings.</summary>
        public BodyFrameErrorOptions Error { get; set; } = new BodyFrameErrorOptions();
        /// <summary>Also measure every styled take's temporal ratios against the whole neutral library (Table 2).</summary>
        public bool TemporalSurvey { get; set; } = true;
        /// <summary>Keep each pair's clips in <see cref="PairEvaluation.Clips"/> (for figures and the report).</summary>
        public bool KeepClips { get; set; }
        /// <summary>Called with a line of progress after each pair (from worker threads).</summary>
        public Action<string>? Progress { get; set; }

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first absurd setting.</summary>
        public void Validate()
        {
            if (MaxPairsPerStyle.HasValue && MaxPairsPerStyle.Value < 1)
                throw new ArgumentOutOfRangeException(nameof(MaxPairsPerStyle), MaxPairsPerStyle, "At least 1 pair per style.");
            if (MaxDegreeOfParallelism < 1)
                throw new ArgumentOutOfRangeException(nameof(MaxDegreeOfParallelism), MaxDegreeOfParallelism, "At least 1.");
            Extraction.Validate();
            Translation.Validate();
        }
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Evaluation
{
    /// <summary>One output (the method's or a baseline's) scored against the real styled take.</summary>
    public sealed class ClipScore
    {
        /// <summary>Mean body-frame position error against the real take after CoTW alignment, cm (<see cref="BodyFrameError"/>).</summary>
        public double ErrorCm { get; set; }
        /// <summary>The paper's G of the output and the aligned real take (reported beside the error, not a score).</summary>
        public double Similarity { get; set; }
        /// <summary>The output's duration, s.</summary>
        public double DurationSeconds { get; set; }
        /// <summary>Output duration minus the real take's, s.</summary>
        public double DurationErrorSeconds { get; set; }
        /// <summary>|duration error| over the real take's duration, 0..</summary>
        public double DurationErrorRelative { get; set; }
        /// <summary>Mean foot slide during the contacts of the target neutral, cm/frame (after correction for the method).</summary>
        public double SkateCmPerFrame { get; set; }
        /// <summary>The style the descriptor classifier (trained on every real take) recognises in the output.</summary>
        public string Predicted { get; set; } = "";
        /// <summary>The style recognised by the classifier trained without the source take A (so A's own descriptors are no centroid's sample).</summary>
        public string PredictedHeldOut { get; set; } = "";
    }

    /// <summary>One ordered pair of takes of a style: the style extracted from <see cref="Source"/>, applied to <see cref="TargetNeutral"/>, scored against <see cref="Target"/>.</summary>
    public sealed class PairEvaluation
    {
        /// <summary>The style.</summary>
        public string Style { get; set; } = "";
        /// <summary>The action ("walk").</summary>
        public string Content { get; set; } = "";
        /// <summary>Take A: the styled take the features come from.</summary>
        public string Source { get; set; } = "";
        /// <summary>Take B: the real styled take the output is scored against.</summary>
        public string Target { get; set; } = "";
        /// <summary>B's neutral: the neutral take with B's take number, which the style is applied to.</summary>
        public string TargetNeutral { get; set; } = "";
        /// <summary>The neutrals A's features were extracted against: every neutral of the content except <see cref="TargetNeutral"/>.</summary>
        public string[] Library { get; set; } = Array.Empty<string>();
        /// <summary>The neutral the extraction chose by G (also the additive layer's neutral).</summary>
        public string ChosenNeutral { get; set; } = "";
        /// <summary>How the translation mapped the features: <see cref="AlignmentMode.Phase"/> or <see cref="AlignmentMode.Cotw"/>.</summary>
        public AlignmentMode Alignment { get; set; } = AlignmentMode.Phase;
        /// <summary>The real take's duration, s.</summary>
        public double RealDurationSeconds { get; set; }
        /// <summary>The temporal ratio the translation applied.</summary>
        public double TimeScale { get; set; }
        /// <summary>Eq. 14 (length) ratio of A's extraction.</summary>
        public double TemporalLength { get; set; }
        /// <summary>Cycle-based ratio of A's extraction, or null.</summary>
        public double? TemporalCycle { get; set; }
        /// <summary>The method: extraction from A, translation of B's neutral, foot correction.</summary>
        public ClipScore Method { get; set; } = new ClipScore();
        /// <summary>Baseline 1: B's neutral unchanged.</summary>
        public ClipScore Neutral { get; set; } = new ClipScore();
        /// <summary>Baseline 2: A's additive rotation layer on B's neutral.</summary>
        public ClipScore Additive { get; set; } = new ClipScore();
        /// <summary>The method's foot slide before correction, cm/frame.</summary>
        public double SkateBeforeCmPerFrame { get; set; }
        /// <summary>The method's foot slide after correction, cm/frame.</summary>
        public double SkateAfterCmPerFrame { get; set; }
        /// <summary>The real take's own foot slide (its own contacts), cm/frame: the level of clean mocap.</summary>
        public double RealSkateCmPerFrame { get; set; }
        /// <summary>The clips behind the scores, kept only with <see cref="CorpusEvaluationOptions.KeepClips"/>; never serialised.</summary>
        public PairClips? Clips { get; set; }
    }

    /// <summary>The clips of one evaluated pair, for figures and the report's player.</summary>
    public sealed class PairClips
    {
        /// <summary>B's neutral (the input of the translation).</summary>
        public MotionClip Neutral { get; set; } = null!;
        /// <summary>The method's output.</summary>
        public MotionClip Translated { get; set; } = null!;
        /// <summary>The real styled take B.</summary>
        public MotionClip Real { get; set; } = null!;
        /// <summary>The additive baseline's output.</summary>
        public MotionClip Additive { get; set; } = null!;
        /// <summary>The extraction from A.</summary>
        public ExtractionResult Extraction { get; set; } = null!;
        /// <summary>Contacts on the translated clip's timeline (from the neutral), or null.</summary>
        public FootContacts? TranslatedContacts { get; set; }
    }

    /// <summary>Means of one output kind over a group of pairs.</summary>
    public sealed class ScoreSummary
    {
        /// <summary>Mean body-frame error, cm.</summary>
        public double MeanErrorCm { get; set; }
        /// <summary>Sample standard deviation of the error over pairs, cm (0 for one pair).</summary>
        public double SdErrorCm { get; set; }
        /// <summary>Mean G.</summary>
        public double MeanSimilarity { get; set; }
        /// <summary>Mean |duration error| over the real duration, 0..</summary>
        public double MeanDurationErrorRelative { get; set; }
        /// <summary>Mean |duration error|, s.</summary>
        public double MeanDurationErrorSeconds { get; set; }
        /// <summary>Mean foot slide, cm/frame.</summary>
        public double MeanSkateCmPerFrame { get; set; }
        /// <summary>Share of outputs the classifier recognises as the intended style, 0..1.</summary>
        public double RecognisedShare { get; set; }
        /// <summary>The same with the classifier trained without the source take A.</summary>
        public double RecognisedShareHeldOut { get; set; }
    }

    /// <summary>The scores of one style (or of every pair, for the overall row).</summary>
    public sealed class StyleSummary
    {
        /// <summary>The style, or "overall".</summary>
        public string Style { get; set; } = "";
        /// <summary>Pairs evaluated.</summary>
        public int Pairs { get; set; }
        /// <summary>The method.</summary>
        public ScoreSummary Method { get; set; } = new ScoreSummary();
        /// <summary>Baseline 1, the neutral unchanged.</summary>
        public ScoreSummary Neutral { get; set; } = new ScoreSummary();
        /// <summary>Baseline 2, the additive layer.</summary>
        public ScoreSummary Additive { get; set; } = new ScoreSummary();
        /// <summary>Share of pairs where the method's error is below the neutral's, 0..1.</summary>
        public double BeatsNeutralShare { get; set; }
        /// <summary>Share of pairs where the method's error is below the additive layer's, 0..1.</summary>
        public double BeatsAdditiveShare { get; set; }
        /// <summary>Mean foot slide of the method before correction, cm/frame.</summary>
        public double SkateBeforeCmPerFrame { get; set; }
        /// <summary>Mean foot slide of the method after correction, cm/frame.</summary>
        public double SkateAfterCmPerFrame { get; set; }
        /// <summary>Mean foot slide of the real takes, cm/frame.</summary>
        public double RealSkateCmPerFrame { get; set; }
    }

    /// <summary>Temporal ratios of one style (the paper's Table 2): Eq. 14 on lengths, and the ratio of gait-cycle periods.</summary>
    public sealed class TemporalRow
    {
        /// <summary>The style.</summary>
        public string Style { get; set; } = "";
        /// <summary>Styled takes measured.</summary>
        public int Takes { get; set; }
        /// <summary>Mean Eq. 14 ratio: take duration over its chosen neutral's.</summary>
        public double LengthMean { get; set; }
        /// <summary>Sample standard deviation of the length ratio.</summary>
        public double LengthSd { get; set; }
        /// <summary>Mean cycle ratio: mean gait period over the chosen neutral's (NaN when no take is a gait).</summary>
        public double CycleMean { get; set; }
        /// <summary>Sample standard deviation of the cycle ratio.</summary>
        public double CycleSd { get; set; }
        /// <summary>Per take: name, length ratio, cycle ratio (NaN when not a gait).</summary>
        public List<TemporalTake> PerTake { get; set; } = new List<TemporalTake>();
    }

    /// <summary>One take's temporal ratios.</summary>
    public sealed class TemporalTake
    {
        /// <summary>The take.</summary>
        public string Take { get; set; } = "";
        /// <summary>The neutral its extraction chose.</summary>
        public string Neutral { get; set; } = "";
        /// <summary>Eq. 14 ratio.</summary>
        public double Length { get; set; }
        /// <summary>Cycle ratio, NaN when either clip is not a gait.</summary>
        public double Cycle { get; set; } = double.NaN;
    }

    /// <summary>Everything <see cref="CorpusEvaluation"/> measured; render it with <see cref="EvaluationReport"/>.</summary>
    public sealed class EvaluationResults
    {
        /// <summary>The corpus folder's name.</summary>
        public string Corpus { get; set; } = "";
        /// <summary>The styles evaluated.</summary>
        public string[] Styles { get; set; } = Array.Empty<string>();
        /// <summary>The per-style pair limit, or null for every ordered pair.</summary>
        public int? MaxPairsPerStyle { get; set; }
        /// <summary>Every pair, in evaluation order (content, style, then pair order).</summary>
        public List<PairEvaluation> Pairs { get; set; } = new List<PairEvaluation>();
        /// <summary>Per style.</summary>
        public List<StyleSummary> PerStyle { get; set; } = new List<StyleSummary>();
        /// <summary>Over every pair.</summary>
        public StyleSummary Overall { get; set; } = new StyleSummary { Style = "overall" };
        /// <summary>Temporal ratios per style (every styled take against the whole neutral library), or empty.</summary>
        public List<TemporalRow> Temporal { get; set; } = new List<TemporalRow>();
        /// <summary>The classifier's descriptor names.</summary>
        public string[] DescriptorNames { get; set; } = Array.Empty<string>();
        /// <summary>Leave-one-out accuracy of the classifier on the real takes (its ceiling), 0..1.</summary>
        public double RealLeaveOneOutAccuracy { get; set; }
        /// <summary>Leave-one-out confusion on the real takes.</summary>
        public ConfusionMatrix RealConfusion { get; set; } = new ConfusionMatrix(Array.Empty<string>());
        /// <summary>Intended style (rows) against the style recognised in the method's outputs (columns).</summary>
        public ConfusionMatrix MethodConfusion { get; set; } = new ConfusionMatrix(Array.Empty<string>());
        /// <summary>The same with the classifier trained without each pair's source take A.</summary>
        public ConfusionMatrix MethodConfusionHeldOut { get; set; } = new ConfusionMatrix(Array.Empty<string>());
        /// <summary>Intended style against the style recognised in the additive layer's outputs (classifier on every real take).</summary>
        public ConfusionMatrix AdditiveConfusion { get; set; } = new ConfusionMatrix(Array.Empty<string>());
        /// <summary>Pairs that could not be evaluated, with the reason.</summary>
        public List<string> Skipped { get; set; } = new List<string>();
    }
}

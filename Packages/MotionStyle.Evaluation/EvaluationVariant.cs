using System;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;

namespace MotionStyle.Evaluation
{
    /// <summary>The method variants the README's evaluation table compares (one row each).</summary>
    public enum EvaluationVariant
    {
        /// <summary>The package's defaults: log-map DOFs, gait phase, least-squares cues, cycle cadence, speed-based duration.</summary>
        Default,
        /// <summary>The defaults with CoTW alignment instead of gait phase, in extraction and translation.</summary>
        CotwAlignment,
        /// <summary>
        /// The paper's settings: unwrapped Euler DOFs, CoTW alignment, interpolating cue splines and the temporal feature by
        /// Eq. 14 (take-length ratio). Not the paper's uniform time warp: with CoTW alignment the target is retimed along
        /// the set's warp composed with the target's CoTW (the timeline path), lasting the length ratio times the target.
        /// </summary>
        PaperSettings,
        /// <summary>The defaults without the movement residual (the cycle form alone, as before issue 12): what the residual changes.</summary>
        NoResidual,
    }

    /// <summary>Builds the evaluation settings of a <see cref="EvaluationVariant"/>.</summary>
    public static class EvaluationVariants
    {
        /// <summary>Sets <paramref name="options"/>' method settings to those of <paramref name="variant"/> and returns it.</summary>
        public static CorpusEvaluationOptions Configure(CorpusEvaluationOptions options, EvaluationVariant variant)
        {
            if (options == null) throw new ArgumentNullException(nameof(options));
            ExtractionOptions e = options.Extraction;
            TranslationOptions t = options.Translation;
            switch (variant)
            {
                case EvaluationVariant.Default:
                    break;
                case EvaluationVariant.CotwAlignment:
                    e.Alignment = AlignmentMode.Cotw;
                    t.Alignment = AlignmentMode.Cotw;
                    break;
                case EvaluationVariant.PaperSettings:
                    e.RotationMode = RotationMode.Euler;
                    e.Alignment = AlignmentMode.Cotw;
                    t.Alignment = AlignmentMode.Cotw;
                    e.CueFit = CueFit.Interpolating;
                    e.Temporal = TemporalRatio.Length;
                    t.GaitDuration = GaitDuration.Cadence; // duration by the set's Temporal (here Eq. 14), along the CoTW timeline map
                    break;
                case EvaluationVariant.NoResidual:
                    e.MovementResidual = false;
                    break;
                default:
                    throw new ArgumentOutOfRangeException(nameof(variant), variant, "Unknown evaluation variant.");
            }
            return options;
        }
    }
}

using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>An SF set plus the intermediate signals users plot (paper Figs. 2-4).</summary>
    public sealed class ExtractionResult
    {
        internal ExtractionResult(SecondaryFeatureSet set, DofMatrix style, DofMatrix approx, DofMatrix warpedNeutral, double[][] postureSegments, double elapsedMs, AlignmentMode alignment, ExtractionStages stages)
        {
            Set = set; Style = style; Approximation = approx; WarpedNeutral = warpedNeutral; PostureSegments = postureSegments; ElapsedMs = elapsedMs; Alignment = alignment; Stages = stages;
        }

        /// <summary>The features.</summary>
        public SecondaryFeatureSet Set { get; }
        /// <summary>Y: the stylistic clip's DOFs at the analysis rate.</summary>
        public DofMatrix Style { get; }
        /// <summary>Y_approx: the cue-spline approximation at each DOF's omega.</summary>
        public DofMatrix Approximation { get; }
        /// <summary>N~: the chosen neutral aligned onto Y.</summary>
        public DofMatrix WarpedNeutral { get; }
        /// <summary>Eq. 12's per-segment posture as a piecewise-constant signal, DOF-major.</summary>
        public double[][] PostureSegments { get; }
        /// <summary>Wall time of the extraction, milliseconds.</summary>
        public double ElapsedMs { get; }
        /// <summary>Milliseconds per stage of this extraction.</summary>
        public ExtractionStages Stages { get; }
        /// <summary>How N~ was aligned: <see cref="AlignmentMode.Phase"/> or <see cref="AlignmentMode.Cotw"/>.</summary>
        public AlignmentMode Alignment { get; }
        /// <summary>What the extraction changed about its input and the user should know (a style brought to its neutrals' length unit).</summary>
        public string[] Warnings { get; internal set; } = System.Array.Empty<string>();
    }
}

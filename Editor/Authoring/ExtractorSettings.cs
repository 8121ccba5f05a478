using System;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Features;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring
{
    /// <summary>How a Unity clip is read into DOFs.</summary>
    public enum RigType
    {
        /// <summary>Humanoid when the clip is humanoid motion (<c>AnimationClip.isHumanMotion</c>), generic otherwise.</summary>
        Auto,
        /// <summary>Muscle curves plus root height: retargetable across humanoid characters.</summary>
        Humanoid,
        /// <summary>Bone rotation curves as rotation vectors, plus the motion root's local height.</summary>
        Generic,
    }

    /// <summary>What generic-rig rotation vectors are measured from.</summary>
    public enum GenericReference
    {
        /// <summary>The first neutral's first-frame rotation of each bone, shared by every clip (posture offsets stay comparable).</summary>
        Neutral,
        /// <summary>Each clip's own first frame.</summary>
        FirstFrame,
    }

    /// <summary>
    /// What the extractor window and the batch entry point let users set, in one place: rig, DOF weights by body part,
    /// omega mode and grid, CoTW (searched or given), alignment. <see cref="ToExtractionOptions"/> builds Core's options.
    /// </summary>
    public sealed class ExtractorSettings
    {
        /// <summary>How clips are read.</summary>
        public RigType Rig { get; set; } = RigType.Auto;
        /// <summary>Reference of generic rotation vectors.</summary>
        public GenericReference GenericReference { get; set; } = GenericReference.Neutral;
        /// <summary>DOF weight per body part (default: the paper's gait preset).</summary>
        public BodyPartWeights Weights { get; set; } = BodyPartWeights.Gait();
        /// <summary>Keep the root height as a DOF.</summary>
        public bool IncludeRootHeight { get; set; } = true;
        /// <summary>Analysis rate, Hz (the conventions' 60).</summary>
        public double AnalysisRateHz { get; set; } = 60;
        /// <summary>Per-DOF omega (J) or one for the sequence (J_seq).</summary>
        public OmegaMode OmegaMode { get; set; } = OmegaMode.PerDof;
        /// <summary>Lowest omega of the grid, Hz.</summary>
        public double OmegaMinHz { get; set; } = 0.5;
        /// <summary>Highest omega of the grid, Hz.</summary>
        public double OmegaMaxHz { get; set; } = 15;
        /// <summary>Omega grid step, Hz.</summary>
        public double OmegaStepHz { get; set; } = 0.25;
        /// <summary>How the neutral is aligned to the style.</summary>
        public AlignmentMode Alignment { get; set; } = AlignmentMode.Auto;
        /// <summary>CoTW reference segment length, frames at the analysis rate; null searches the grid.</summary>
        public int? CotwSegmentFrames { get; set; }
        /// <summary>CoTW slack, frames at the analysis rate; null searches the grid.</summary>
        public int? CotwSlackFrames { get; set; }

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first absurd setting.</summary>
        public void Validate()
        {
            if (Weights == null) throw new ArgumentOutOfRangeException(nameof(Weights), "Weights are required.");
            if (CotwSegmentFrames.HasValue != CotwSlackFrames.HasValue)
                throw new ArgumentOutOfRangeException(nameof(CotwSlackFrames), "Give both the CoTW segment length and the slack, or neither (searched).");
            if (CotwSlackFrames.HasValue && CotwSlackFrames.Value < 0)
                throw new ArgumentOutOfRangeException(nameof(CotwSlackFrames), CotwSlackFrames.Value, "The CoTW slack cannot be negative.");
            if (CotwSegmentFrames.HasValue && CotwSegmentFrames.Value < CotwSlackFrames!.Value + 4)
                throw new ArgumentOutOfRangeException(nameof(CotwSegmentFrames), CotwSegmentFrames.Value, $"CoTW segments must be at least slack + 4 = {CotwSlackFrames.Value + 4} frames.");
            ToExtractionOptions().Validate();
        }

        /// <summary>Core's options for these settings (weights are not part of them: they travel in the DOF matrices).</summary>
        public ExtractionOptions ToExtractionOptions() => new ExtractionOptions
        {
            AnalysisFrameRate = AnalysisRateHz,
            OmegaMode = OmegaMode,
            OmegaMinHz = OmegaMinHz,
            OmegaMaxHz = OmegaMaxHz,
            OmegaStepHz = OmegaStepHz,
            Alignment = Alignment,
            Cotw = new CotwOptions { SegmentLengthFrames = CotwSegmentFrames, SlackFrames = CotwSlackFrames },
        };

        /// <summary>An independent copy.</summary>
        public ExtractorSettings Clone()
        {
            var copy = (ExtractorSettings)MemberwiseClone();
            copy.Weights = Weights.Clone();
            return copy;
        }
    }
}

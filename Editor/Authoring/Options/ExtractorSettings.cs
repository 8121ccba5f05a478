using System;
using System.Globalization;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Options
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
    /// What the extractor window and the batch entry point let users set, in one place: how clips are read (rig, generic
    /// reference, body-part weights, root height) and the extraction options, which are the CLI's
    /// (<see cref="Choices"/>, the one option surface; the typed properties below read and write it).
    /// <see cref="ToExtractionOptions"/> builds Core's options.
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
        /// <summary>The 15 extraction options as words (the CLI's and the batch's); unset ones take Core's defaults.</summary>
        public ExtractionChoices Choices { get; set; } = new ExtractionChoices();

        /// <summary>Analysis rate, Hz (<c>fps</c>).</summary>
        public double AnalysisRateHz
        {
            get => Choices["fps"] is string w && NumberText.TryParse(w.Trim().AsSpan(), out double v) ? v : Defaults.AnalysisFrameRate;
            set => Choices["fps"] = NumberText.Format(value);
        }
        /// <summary>Per-DOF omega (J) or one for the sequence (J_seq) (<c>omega-mode</c>).</summary>
        public OmegaMode OmegaMode
        {
            get => Choices["omega-mode"] is string w && OptionWord<OmegaMode>(w, out OmegaMode m) ? m : Defaults.OmegaMode;
            set => Choices["omega-mode"] = OptionChoices.Word(value);
        }
        /// <summary>Lowest omega of the grid, Hz (<c>omega-grid</c>).</summary>
        public double OmegaMinHz { get => Grid()[0]; set => SetGrid(value, Grid()[1], Grid()[2]); }
        /// <summary>Omega grid step, Hz.</summary>
        public double OmegaStepHz { get => Grid()[1]; set => SetGrid(Grid()[0], value, Grid()[2]); }
        /// <summary>Highest omega of the grid, Hz.</summary>
        public double OmegaMaxHz { get => Grid()[2]; set => SetGrid(Grid()[0], Grid()[1], value); }
        /// <summary>How the neutral is aligned to the style (<c>alignment</c>).</summary>
        public AlignmentMode Alignment
        {
            get => Choices["alignment"] is string w && OptionWord<AlignmentMode>(w, out AlignmentMode m) ? m : Defaults.Alignment;
            set => Choices["alignment"] = OptionChoices.Word(value);
        }
        /// <summary>CoTW reference segment length, frames at the analysis rate; null searches the grid (<c>cotw-segment</c>).</summary>
        public int? CotwSegmentFrames { get => Frames("cotw-segment"); set => Choices["cotw-segment"] = value?.ToString(CultureInfo.InvariantCulture); }
        /// <summary>CoTW slack, frames at the analysis rate; null searches the grid (<c>cotw-slack</c>).</summary>
        public int? CotwSlackFrames { get => Frames("cotw-slack"); set => Choices["cotw-slack"] = value?.ToString(CultureInfo.InvariantCulture); }

        static readonly ExtractionOptions Defaults = new ExtractionOptions();

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first absurd setting.</summary>
        public void Validate()
        {
            if (Weights == null) throw new ArgumentOutOfRangeException(nameof(Weights), "Weights are required.");
            if (Choices == null) throw new ArgumentOutOfRangeException(nameof(Choices), "Choices are required.");
            if (CotwSegmentFrames.HasValue != CotwSlackFrames.HasValue)
                throw new ArgumentOutOfRangeException(nameof(CotwSlackFrames), "Give both the CoTW segment length and the slack, or neither (searched).");
            if (CotwSlackFrames.HasValue && CotwSlackFrames.Value < 0)
                throw new ArgumentOutOfRangeException(nameof(CotwSlackFrames), CotwSlackFrames.Value, "The CoTW slack cannot be negative.");
            if (CotwSegmentFrames.HasValue && CotwSegmentFrames.Value < CotwSlackFrames!.Value + 4)
                throw new ArgumentOutOfRangeException(nameof(CotwSegmentFrames), CotwSegmentFrames.Value, $"CoTW segments must be at least slack + 4 = {CotwSlackFrames.Value + 4} frames.");
            ToExtractionOptions();
        }

        /// <summary>Core's options for these settings, through the one option parser (body-part weights are not part of them: they travel in the DOF matrices).</summary>
        /// <exception cref="ArgumentException">An option's word is not one of its words or out of range (named by its batch name).</exception>
        public ExtractionOptions ToExtractionOptions() => Choices.ToOptions(o => o.BatchName);

        /// <summary>An independent copy.</summary>
        public ExtractorSettings Clone()
        {
            var copy = (ExtractorSettings)MemberwiseClone();
            copy.Weights = Weights.Clone();
            copy.Choices = Choices.Clone();
            return copy;
        }

        double[] Grid()
        {
            if (Choices["omega-grid"] is string g)
            {
                string[] p = g.Split(':');
                if (p.Length == 3 && NumberText.TryParse(p[0].Trim().AsSpan(), out double lo)
                    && NumberText.TryParse(p[1].Trim().AsSpan(), out double step)
                    && NumberText.TryParse(p[2].Trim().AsSpan(), out double hi)) return new[] { lo, step, hi };
            }
            return new[] { Defaults.OmegaMinHz, Defaults.OmegaStepHz, Defaults.OmegaMaxHz };
        }

        void SetGrid(double lo, double step, double hi) =>
            Choices["omega-grid"] = string.Join(":", NumberText.Format(lo), NumberText.Format(step), NumberText.Format(hi));

        int? Frames(string key) => Choices[key] is string w && int.TryParse(w, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n) ? n : (int?)null;

        static bool OptionWord<T>(string word, out T value) where T : struct, Enum
        {
            try { value = OptionChoices.Parse<T>(word, ""); return true; }
            catch (ArgumentException) { value = default; return false; }
        }
    }
}

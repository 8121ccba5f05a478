using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using UnityEngine;

namespace MotionStyle.Internal
{
    /// <summary>
    /// How a set was extracted (Core's <see cref="ExtractionSettings"/>) and its J(omega) curves. The modes are kept as
    /// the words <c>.sfset</c> files use (<see cref="SetModeWords"/>), so assets saved before the settings were enums keep
    /// their data; a word no mode has (an asset edited by hand) reads as the default.
    /// </summary>
    [Serializable]
    sealed class SerializedExtraction
    {
        [SerializeField, Tooltip("\"perDof\" (J) or \"sequence\" (J_seq).")]
        string m_OmegaMode = SetModeWords.Omega.Word(OmegaMode.PerDof);
        [SerializeField, Tooltip("Where omega stopped on J: 0 at the first maximum, else the paper's \"as soon as\" within this correlation difference, 0..1.")]
        double m_OmegaTolerance;
        [SerializeField, Tooltip("\"leastSquares\" or \"interpolating\" (the paper).")]
        string m_CueFit = SetModeWords.CueFit.Word(CueFit.LeastSquares);
        [SerializeField, Tooltip("CoTW reference segment length, frames at the analysis rate.")]
        int m_CotwSegmentFrames;
        [SerializeField, Tooltip("CoTW slack, frames.")]
        int m_CotwSlackFrames;
        [SerializeField, Tooltip("\"screened\" or \"exhaustive\": how the neutral was searched.")]
        string m_NeutralSearch = SetModeWords.NeutralSearch.Word(NeutralSearch.Screened);
        [SerializeField, Tooltip("Posture smoothing r of Eq. 13, 0..1.")]
        double m_PostureSmoothing = 0.01;
        [SerializeField, Tooltip("\"phase\" or \"cotw\": how the features map onto a target.")]
        string m_Alignment = SetModeWords.Alignment.Word(AlignmentMode.Phase);
        [SerializeField, Tooltip("Whether the J(omega) curves are stored.")]
        bool m_HasOmegaCurves;
        [SerializeField, Tooltip("The omega grid, Hz.")]
        double[] m_OmegaHz = Array.Empty<double>();
        [SerializeField, Tooltip("J per DOF and grid value, [dof * grid + index].")]
        double[] m_J = Array.Empty<double>();
        [SerializeField, Tooltip("Rows of J (one per DOF).")]
        int m_JRows;
        [SerializeField, Tooltip("J_seq per grid value.")]
        double[] m_JSeq = Array.Empty<double>();

        public void From(SecondaryFeatureSet set)
        {
            ExtractionSettings s = set.Settings;
            m_OmegaMode = SetModeWords.Omega.Word(s.OmegaMode);
            m_OmegaTolerance = s.OmegaTolerance;
            m_CueFit = SetModeWords.CueFit.Word(s.CueFit);
            m_CotwSegmentFrames = s.CotwSegmentFrames;
            m_CotwSlackFrames = s.CotwSlackFrames;
            m_PostureSmoothing = s.PostureSmoothing;
            m_NeutralSearch = SetModeWords.NeutralSearch.Word(s.NeutralSearch);
            m_Alignment = SetModeWords.Alignment.Word(s.Alignment);
            m_HasOmegaCurves = set.Omega != null;
            m_OmegaHz = set.Omega != null ? (double[])set.Omega.OmegaHz.Clone() : Array.Empty<double>();
            m_J = set.Omega != null ? FlatArrays.Flatten(set.Omega.J, set.Omega.OmegaHz.Length) : Array.Empty<double>();
            m_JRows = set.Omega != null ? set.Omega.J.Length : 0;
            m_JSeq = set.Omega != null ? (double[])set.Omega.JSeq.Clone() : Array.Empty<double>();
        }

        public void To(SecondaryFeatureSet set)
        {
            ExtractionSettings s = set.Settings;
            s.OmegaMode = SetModeWords.Omega.ParseOr(m_OmegaMode, OmegaMode.PerDof);
            // Assets saved before the field existed read 0, the default (the first maximum), as files without it do.
            s.OmegaTolerance = m_OmegaTolerance;
            s.CueFit = SetModeWords.CueFit.ParseOr(m_CueFit, CueFit.LeastSquares);
            s.CotwSegmentFrames = m_CotwSegmentFrames;
            s.CotwSlackFrames = m_CotwSlackFrames;
            s.PostureSmoothing = m_PostureSmoothing;
            s.NeutralSearch = SetModeWords.NeutralSearch.ParseOr(m_NeutralSearch, NeutralSearch.Screened);
            s.Alignment = SetModeWords.Alignment.ParseOr(m_Alignment, AlignmentMode.Phase);
            int grid = m_OmegaHz.Length;
            set.Omega = m_HasOmegaCurves
                ? new OmegaCurves((double[])m_OmegaHz.Clone(), FlatArrays.Unflatten(m_J, m_JRows, grid), (double[])m_JSeq.Clone())
                : null;
        }

        /// <summary>Null when consistent, else what is wrong.</summary>
        public string Check()
        {
            string unknown = Unknown(SetModeWords.Omega, m_OmegaMode, "omega mode") ?? Unknown(SetModeWords.CueFit, m_CueFit, "cue fit")
                ?? Unknown(SetModeWords.NeutralSearch, m_NeutralSearch, "neutral search") ?? Unknown(SetModeWords.Alignment, m_Alignment, "alignment");
            if (unknown != null) return unknown;
            if (!m_HasOmegaCurves) return null;
            int grid = m_OmegaHz.Length;
            if (m_J.Length != grid * m_JRows) return $"J holds {m_J.Length} values, {m_JRows} rows x {grid} omegas need {grid * m_JRows}";
            if (m_JSeq.Length != grid) return $"J_seq holds {m_JSeq.Length} values for {grid} omegas";
            return null;
        }

        static string Unknown<T>(ModeWords<T> words, string word, string what) where T : struct, Enum =>
            words.TryParse(word, StringComparison.Ordinal, out _) ? null : $"{what} '{word}' is not one of {string.Join(", ", words.Words)}";
    }
}

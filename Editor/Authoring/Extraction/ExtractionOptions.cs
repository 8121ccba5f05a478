#nullable enable
using System;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>Settings of an extraction. Defaults follow the architecture's conventions.</summary>
    public sealed class ExtractionOptions
    {
        /// <summary>Analysis rate clips are resampled to, Hz (the paper's fs = 60).</summary>
        public double AnalysisFrameRate { get; set; } = 60;
        /// <summary>Rotation encoding.</summary>
        public RotationMode RotationMode { get; set; } = RotationMode.LogMap;
        /// <summary>
        /// Cue spline fit. Default least squares: the paper's interpolating spline aliases everything above omega/2 into
        /// Y_approx (measured in CueSplineTests: on a 0.9 Hz walk-like signal plus an 8 Hz wiggle the least-squares fit
        /// separates the wiggle better at every omega of the grid).
        /// </summary>
        public CueFit CueFit { get; set; } = CueFit.LeastSquares;
        /// <summary>Per-DOF or sequence omega.</summary>
        public OmegaMode OmegaMode { get; set; } = OmegaMode.PerDof;
        /// <summary>Lowest omega of the grid, Hz.</summary>
        public double OmegaMinHz { get; set; } = 0.5;
        /// <summary>Highest omega of the grid, Hz.</summary>
        public double OmegaMaxHz { get; set; } = 15;
        /// <summary>Grid step, Hz.</summary>
        public double OmegaStepHz { get; set; } = 0.25;
        /// <summary>
        /// Where omega stops on J(omega): 0, the first strict maximum over the grid; above 0, the lowest omega whose J is
        /// within this of the maximum (the paper: "stop increasing omega as soon as the modelled signal resembles the
        /// neutral"). J is a correlation, so the tolerance is in correlation units.
        /// </summary>
        public double OmegaTolerance { get; set; } = DefaultOmegaTolerance;

        /// <summary>Default of <see cref="OmegaTolerance"/>.</summary>
        public const double DefaultOmegaTolerance = 0;
        /// <summary>CoTW segment length and slack (null: searched over the documented grid).</summary>
        public CotwOptions Cotw { get; set; } = new CotwOptions();
        /// <summary>How the CoTW grid is spent on the neutral library.</summary>
        public NeutralSearch NeutralSearch { get; set; } = NeutralSearch.Screened;
        /// <summary>Smoothing parameter r of Eq. 13 over frame indices (0.01).</summary>
        public double PostureSmoothing { get; set; } = SmoothingSpline.DefaultR;
        /// <summary>How the neutral is aligned to the style.</summary>
        public AlignmentMode Alignment { get; set; } = AlignmentMode.Auto;
        /// <summary>DOF weight of a joint's DOFs (default: the paper's gait weights).</summary>
        public Func<string, double>? WeightOfJoint { get; set; }
        /// <summary>
        /// The temporal feature: cycle-period ratio for gaits (default) or the paper's Eq. 14 length ratio. The speed
        /// ratio (<see cref="TemporalFeatures.SpeedRatio"/>) is measured either way.
        /// </summary>
        public TemporalRatio Temporal { get; set; } = TemporalRatio.Cycle;
        /// <summary>Harmonics of the gait frequency kept in the cycle form.</summary>
        public int CycleHarmonics { get; set; } = CycleFolding.DefaultHarmonics;
        /// <summary>
        /// Gaits: whether the movement the cycle form does not explain is kept (<see cref="SecondaryFeatureSet.Residual"/>)
        /// and played on the output's own time.
        /// </summary>
        public bool MovementResidual { get; set; } = true;
        /// <summary>
        /// The residual keeps only components above this multiple of the gait frequency (a zero-phase high-pass; 0 keeps
        /// everything): below the fold's harmonics it is mostly step-to-step variation, out of step with another take.
        /// </summary>
        public double ResidualCutoffHarmonics { get; set; } = DefaultResidualCutoffHarmonics;
        /// <summary>
        /// DOFs whose residual RMS is at or below this are not kept: degrees for rotation DOFs, the same in cm of a 90 cm
        /// leg for positions and in muscle units of that rotation for humanoid muscles (<see cref="ResidualExtraction.GateOf"/>).
        /// </summary>
        public double ResidualThreshold { get; set; } = DefaultResidualThreshold;

        /// <summary>Default of <see cref="ResidualCutoffHarmonics"/>: half a harmonic above the fold's six.</summary>
        public const double DefaultResidualCutoffHarmonics = CycleFolding.DefaultHarmonics + 0.5;
        /// <summary>Default of <see cref="ResidualThreshold"/>, degrees: a tenth of a degree, below what a viewer sees of a joint.</summary>
        public const double DefaultResidualThreshold = 0.1;

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first absurd setting.</summary>
        public void Validate()
        {
            if (!(AnalysisFrameRate >= 10 && AnalysisFrameRate <= 1000))
                throw new ArgumentOutOfRangeException(nameof(AnalysisFrameRate), AnalysisFrameRate, "The analysis rate must be 10..1000 Hz.");
            if (!(OmegaMinHz > 0) || !(OmegaMaxHz >= OmegaMinHz) || OmegaMaxHz > AnalysisFrameRate)
                throw new ArgumentOutOfRangeException(nameof(OmegaMaxHz), $"{OmegaMinHz}..{OmegaMaxHz}", "The omega grid must satisfy 0 < min <= max <= the analysis rate.");
            if (!(OmegaStepHz > 0) || (OmegaMaxHz - OmegaMinHz) / OmegaStepHz > 10000)
                throw new ArgumentOutOfRangeException(nameof(OmegaStepHz), OmegaStepHz, "The omega step must be positive and give at most 10000 grid values.");
            if (!(OmegaTolerance >= 0 && OmegaTolerance <= 1))
                throw new ArgumentOutOfRangeException(nameof(OmegaTolerance), OmegaTolerance, "The omega tolerance is a correlation difference: 0..1.");
            if (!(PostureSmoothing >= 0 && PostureSmoothing <= 1))
                throw new ArgumentOutOfRangeException(nameof(PostureSmoothing), PostureSmoothing, "r must be in [0, 1].");
            if (CycleHarmonics < 0 || CycleHarmonics > 32)
                throw new ArgumentOutOfRangeException(nameof(CycleHarmonics), CycleHarmonics, "Harmonics must be 0..32.");
            if (!(ResidualCutoffHarmonics >= 0 && ResidualCutoffHarmonics <= 100))
                throw new ArgumentOutOfRangeException(nameof(ResidualCutoffHarmonics), ResidualCutoffHarmonics, "The residual cutoff must be 0..100 harmonics of the gait.");
            if (!(ResidualThreshold >= 0 && ResidualThreshold <= 1000))
                throw new ArgumentOutOfRangeException(nameof(ResidualThreshold), ResidualThreshold, "The residual threshold must be 0..1000 DOF units.");
        }
    }
}

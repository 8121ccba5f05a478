namespace MotionStyle.Core.Features
{
    // The modes an extraction runs in. They live with the set's data because the set records them
    // (ExtractionSettings, SecondaryFeatureSet.TemporalSource) and playback reads one (Alignment); the words they are
    // written as in .sfset files, Unity assets and on command lines are in ModeWords.

    /// <summary>How omega is chosen: per DOF (argmax J) or one for the sequence (argmax J_seq).</summary>
    public enum OmegaMode
    {
        /// <summary>argmax_omega J = rho(Y_approx, N~) for each DOF (the paper's choice for translation).</summary>
        PerDof,
        /// <summary>argmax_omega J_seq = sum u_i rho_i / sum u_i, one omega for every DOF.</summary>
        Sequence,
    }

    /// <summary>How a cue spline gets its values at the cues.</summary>
    public enum CueFit
    {
        /// <summary>The paper's choice: a natural cubic spline through the signal's own samples at the cue frames.</summary>
        Interpolating = 0,

        /// <summary>
        /// The natural cubic spline with knots at the cue frames closest to the signal over every frame (least
        /// squares): it ignores what happens to lie on a cue, so fast wiggles alias less into the approximation.
        /// </summary>
        LeastSquares = 1,
    }

    /// <summary>How the extraction's neutral selection spends the CoTW grid on a library of neutrals.</summary>
    public enum NeutralSearch
    {
        /// <summary>
        /// Default. Every candidate is warped with one fixed configuration (0.67 s segments, 0.1 s slack) and scored; the
        /// best is then aligned over the whole grid. Measured: on a 10 s, 64-DOF clip against 5 neutrals this takes the
        /// extraction from ~55 to ~38 ms (the 50 ms budget); on the 18 dataset-2 styled takes against its 5 neutrals it
        /// picks the exhaustive search's neutral in 13 of 18, and where it differs the exhaustive winner's G is at most
        /// 0.03 higher (the phase path, the default for gaits, does not depend on which neutral wins by that little).
        /// </summary>
        Screened,
        /// <summary>The whole CoTW grid on every candidate; every reported score is its grid maximum.</summary>
        Exhaustive,
    }

    /// <summary>
    /// How the neutral is aligned to the style for feature extraction and translation. A set records the mode it was
    /// extracted with (<see cref="ExtractionSettings.Alignment"/>: <see cref="Phase"/> or <see cref="Cotw"/>, never Auto).
    /// </summary>
    public enum AlignmentMode
    {
        /// <summary>Gait phase when both clips are gaits, CoTW otherwise.</summary>
        Auto,
        /// <summary>By gait phase from the feet's swing peaks (cyclic actions).</summary>
        Phase,
        /// <summary>By correlation optimised warping (the paper; any action).</summary>
        Cotw,
    }

    /// <summary>Which ratio becomes the set's temporal feature (<see cref="TemporalFeatures.Ratio"/>).</summary>
    public enum TemporalRatio
    {
        /// <summary>
        /// Default. The ratio of mean gait-cycle periods where both clips are gaits, else Eq. 14. The whole-take ratio says
        /// little about cadence when the takes hold different numbers of cycles (dataset 1's neutrals hold one, its styled
        /// takes 4-7).
        /// </summary>
        Cycle,
        /// <summary>The paper's Eq. 14, m_Y / m_N (take durations in seconds), for every action.</summary>
        Length,
    }
}

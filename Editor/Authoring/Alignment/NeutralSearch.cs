namespace MotionStyle.Authoring.Alignment
{
    /// <summary>How <see cref="NeutralSelection"/> spends the CoTW grid on a library of neutrals.</summary>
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
}

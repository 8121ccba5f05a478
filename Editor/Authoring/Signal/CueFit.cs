namespace MotionStyle.Authoring.Signal
{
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
}

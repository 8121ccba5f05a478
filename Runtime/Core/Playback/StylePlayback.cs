namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// One frame of a styled character's main-thread work, the same wherever it runs (the Unity player's update, the
    /// CLI's <c>apply --runtime</c>, the benchmark): advance the weight fade, write the weights the job reads, blend the
    /// sets' rates at the intensity, advance the clock by the frame's time step and sample the model. The job then adds
    /// the offsets at <see cref="StyleFrame.Pose"/>'s phase (or <see cref="StyleFrame.Progress"/>). Allocation-free.
    /// </summary>
    public static class StylePlayback
    {
        /// <summary>Advances one frame of <paramref name="deltaSeconds"/>.</summary>
        /// <param name="model">The bound application model.</param>
        /// <param name="fader">The sets' weights, faded (<see cref="WeightFader"/>); at least <see cref="StyleApplication.SetCount"/> of them.</param>
        /// <param name="clock">The playback's clock, advanced.</param>
        /// <param name="deltaSeconds">The frame's time step, seconds (variable; negative or non-finite counts as 0).</param>
        /// <param name="intensity">0 = neutral, 1 = as extracted.</param>
        /// <param name="weights">Receives the current weights (what the job reads).</param>
        /// <param name="rates">The rates used for this step.</param>
        /// <param name="frame">What the model shows after the step.</param>
        public static void Step<TFloats>(StyleApplication model, WeightFader fader, ref StyleClock clock, double deltaSeconds, double intensity,
            TFloats weights, out StyleRates rates, out StyleFrame frame) where TFloats : struct, IBuffer<float>
        {
            fader.Step(deltaSeconds);
            fader.CopyTo(weights);
            rates = model.Rates(weights, intensity);
            model.Advance(ref clock, deltaSeconds, rates);
            model.Sample(clock, rates, out frame);
        }
    }
}

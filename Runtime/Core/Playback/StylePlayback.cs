using System.Runtime.CompilerServices;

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
        [MethodImpl(MethodImplOptions.AggressiveInlining)] // into the direction-following overload: a call fewer on Mono
        public static void Step<TFloats>(StyleApplication model, WeightFader fader, ref StyleClock clock, double deltaSeconds, double intensity,
            TFloats weights, out StyleRates rates, out StyleFrame frame) where TFloats : struct, IBuffer<float>
        {
            fader.Step(deltaSeconds);
            fader.CopyTo(weights);
            rates = model.Rates(weights, intensity);
            model.Advance(ref clock, deltaSeconds, rates);
            model.Sample(clock, rates, out frame);
        }

        /// <summary>
        /// <see cref="Step{TFloats}"/>, then the direction of travel: <paramref name="direction"/> follows the root's
        /// velocity of the frame just shown (cm/s in the body's heading frame; the job measures it, one frame behind, as
        /// the CLI's runtime path does) and splits the set weights over each set's full and posture-only tables into
        /// <paramref name="slotWeights"/>, which the job's blend reads. The rates use the set weights: the timing transfers
        /// whichever way the body travels.
        /// </summary>
        public static void Step<TSets, TSlots>(StyleApplication model, WeightFader fader, DirectionFollower direction,
            double forwardCmPerSecond, double leftCmPerSecond, ref StyleClock clock, double deltaSeconds, double intensity,
            TSets weights, TSlots slotWeights, out StyleRates rates, out StyleFrame frame)
            where TSets : struct, IBuffer<float>
            where TSlots : struct, IBuffer<float>
        {
            Step(model, fader, ref clock, deltaSeconds, intensity, weights, out rates, out frame);
            direction.Step(deltaSeconds, forwardCmPerSecond, leftCmPerSecond);
            direction.Split(weights, slotWeights);
        }
    }
}
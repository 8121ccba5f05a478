using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// The per-frame blend of several tabulated SF sets: the offset added to each DOF is
    /// <c>intensity * sum_i weight_i * table_i(coordinate_i)</c>, each table read at the gait phase or at the clip's
    /// normalised time as its slot says. Weights are not normalised: 0 for every set is the neutral, one set at 1
    /// is that set as extracted, and two sets at 0.5 are their mean. Allocation-free.
    /// </summary>
    internal static class StyleBlend
    {
        /// <summary>
        /// Writes the blended offsets of <paramref name="channels"/> DOFs to <paramref name="output"/>[0..channels).
        /// Sets whose weight times intensity is exactly 0 are skipped, so they add exactly nothing.
        /// </summary>
        /// <param name="slots">One slot per set, in the same order as <paramref name="weights"/>.</param>
        /// <param name="tables">The flat sample-major tables the slots point into, <paramref name="channels"/> values per sample.</param>
        /// <param name="weights">Blend weight per set (at least as many as slots).</param>
        /// <param name="channels">DOFs per sample, the same for every table.</param>
        /// <param name="phaseCycles">Gait phase of the neutral clip now, cycles (read by <see cref="TableCoordinate.GaitPhase"/> slots).</param>
        /// <param name="clipTime">Normalised time of the neutral clip now, 0..1 (read by <see cref="TableCoordinate.ClipTime"/> slots).</param>
        /// <param name="intensity">0 = neutral, 1 = as extracted, above 1 exaggerates.</param>
        /// <param name="output">Receives the offsets.</param>
        public static void Mix<TSlots>(TSlots slots, PinnedFloats tables, PinnedFloats weights, int channels,
            double phaseCycles, double clipTime, float intensity, PinnedFloats output)
            where TSlots : struct, IBuffer<StyleSlot>
        {
            // Live sets in pairs, each pair in one pass over the output (TableSampling.AccumulatePair); the first pass
            // writes onto zeros rather than zeroing first. Same operations in the same order as one set at a time.
            int count = slots.Length;
            bool first = true;
            for (int i = NextLive(weights, intensity, 0, count, out float wa); i < count;)
            {
                StyleSlot a = slots[i];
                double coordinateA = a.Coordinate == TableCoordinate.GaitPhase ? phaseCycles : clipTime;
                int j = NextLive(weights, intensity, i + 1, count, out float wb);
                if (j >= count)
                {
                    TableSampling.Accumulate(a, coordinateA, wa, tables, channels, first, output);
                    first = false;
                    break;
                }
                StyleSlot b = slots[j];
                double coordinateB = b.Coordinate == TableCoordinate.GaitPhase ? phaseCycles : clipTime;
                TableSampling.AccumulatePair(a, coordinateA, wa, b, coordinateB, wb, tables, channels, first, output);
                first = false;
                i = NextLive(weights, intensity, j + 1, count, out wa);
            }
            if (first)
                for (int c = 0; c < channels; c++) output[c] = 0f;
        }

        // The first set at or after start whose weight times intensity is not exactly 0 (count when none), and that product.
        // Inlined: Mono's JIT does not inline a method with a loop by itself, and the call is a third of its cost.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static int NextLive(PinnedFloats weights, float intensity, int start, int count, out float weight)
        {
            for (int i = start; i < count; i++)
            {
                weight = weights[i] * intensity;
                if (weight != 0f) return i;
            }
            weight = 0f;
            return count;
        }

        /// <summary>
        /// <see cref="Mix{TSlots}"/> over managed arrays, pinned for the call (<see cref="StyleMixer"/>; the native
        /// player pins its native arrays instead).
        /// </summary>
        public static unsafe void Mix(StyleSlot[] slots, float[] tables, float[] weights, int channels,
            double phaseCycles, double clipTime, float intensity, float[] output)
        {
            fixed (float* t = tables, w = weights, o = output)
                Mix(new ArrayBuffer<StyleSlot>(slots), new PinnedFloats(t, tables.Length), new PinnedFloats(w, weights.Length), channels,
                    phaseCycles, clipTime, intensity, new PinnedFloats(o, output.Length));
        }

        /// <summary>The residual form of <see cref="Mix(StyleSlot[], float[], float[], int, double, double, float, float[])"/>.</summary>
        public static unsafe void Mix(StyleSlot[] slots, float[] tables, float[] weights, int channels,
            double phaseCycles, double clipTime, float intensity, float[] output,
            ResidualSlot[] residualSlots, float[] residualValues, int[] residualChannels, double seconds)
        {
            // The two steps of the residual Mix called here rather than through it: one call fewer, each copying a dozen
            // arguments on Mono.
            fixed (float* t = tables, w = weights, o = output, r = residualValues)
            {
                var pinnedWeights = new PinnedFloats(w, weights.Length);
                var pinnedOutput = new PinnedFloats(o, output.Length);
                Mix(new ArrayBuffer<StyleSlot>(slots), new PinnedFloats(t, tables.Length), pinnedWeights, channels, phaseCycles, clipTime, intensity, pinnedOutput);
                AddResidual(new ArrayBuffer<ResidualSlot>(residualSlots), new PinnedFloats(r, residualValues.Length), new ArrayBuffer<int>(residualChannels),
                    pinnedWeights, seconds, intensity, pinnedOutput);
            }
        }

        /// <summary>
        /// <see cref="Mix{TSlots}"/>, then each set's movement residual at output time <paramref name="seconds"/>
        /// (<see cref="AddResidual"/>): the full per-frame offset every player writes. The residual slots are per set, in
        /// the order of <paramref name="weights"/>.
        /// </summary>
        public static void Mix<TSlots, TResiduals, TInts>(TSlots slots, PinnedFloats tables, PinnedFloats weights, int channels,
            double phaseCycles, double clipTime, float intensity, PinnedFloats output,
            TResiduals residualSlots, PinnedFloats residualValues, TInts residualChannels, double seconds)
            where TSlots : struct, IBuffer<StyleSlot>
            where TResiduals : struct, IBuffer<ResidualSlot>
            where TInts : struct, IBuffer<int>
        {
            Mix(slots, tables, weights, channels, phaseCycles, clipTime, intensity, output);
            AddResidual(residualSlots, residualValues, residualChannels, weights, seconds, intensity, output);
        }

        /// <summary>
        /// Adds <c>intensity * weight_i * residual_i(seconds)</c> to the channels each set's residual drives: the table is
        /// periodic in output time (tiled over a long output), read by linear interpolation. Slots without samples and
        /// sets of weight times intensity exactly 0 add nothing. Allocation-free.
        /// </summary>
        public static void AddResidual<TResiduals, TInts>(TResiduals slots, PinnedFloats values, TInts channelOf, PinnedFloats weights,
            double seconds, float intensity, PinnedFloats output)
            where TResiduals : struct, IBuffer<ResidualSlot>
            where TInts : struct, IBuffer<int>
        {
            // No residual values: no slot can add anything (a slot with samples and channels would read some), and the
            // loop below would copy every live set's slot to find that out.
            if (values.Length == 0) return;
            int count = slots.Length < weights.Length ? slots.Length : weights.Length;
            for (int i = 0; i < count; i++)
            {
                // The weight first: a set at 0 (a posture-only table while walking forward) copies no slot.
                float w = weights[i] * intensity;
                if (w == 0f) continue;
                ResidualSlot slot = slots[i];
                if (slot.Samples < 1 || !(slot.PeriodSeconds > 0)) continue;
                TableSampling.Locate(seconds / slot.PeriodSeconds, slot.Samples, true, out int k0, out int k1, out double t);
                int n = slot.ChannelCount, a = slot.Start + k0 * n, b = slot.Start + k1 * n;
                float ft = (float)t;
                for (int j = 0; j < n; j++)
                {
                    float x0 = values[a + j];
                    output[channelOf[slot.ChannelStart + j]] += w * (x0 + (values[b + j] - x0) * ft);
                }
            }
        }
    }
}

using System;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Linear interpolation in sample-major playback tables (see <see cref="StyleSlot"/>): periodic tables wrap, so a
    /// coordinate going 0.999 -&gt; 1.001 moves smoothly from the last sample back to the first; open tables clamp.
    /// Allocation-free. Buffers are passed by value: implement <see cref="IBuffer{T}"/> on a struct that refers to
    /// its storage (an array, a native array), so the copy writes where the original does.
    /// </summary>
    public static class TableSampling
    {
        /// <summary>
        /// The two samples around <paramref name="coordinate"/> and the fraction between them.
        /// Non-finite coordinates read sample 0.
        /// </summary>
        /// <param name="coordinate">Phase in cycles (periodic) or normalised time (open).</param>
        /// <param name="samples">Samples in the table, at least 1.</param>
        /// <param name="periodic">Whether the table wraps.</param>
        /// <param name="k0">Sample at or before the coordinate.</param>
        /// <param name="k1">Sample after it (wrapped for periodic tables).</param>
        /// <param name="fraction">Position between the two, 0..1.</param>
        public static void Locate(double coordinate, int samples, bool periodic, out int k0, out int k1, out double fraction)
        {
            if (samples <= 1 || !(coordinate - coordinate == 0)) // NaN or infinite: x - x is NaN (one compare, no calls on Mono)
            {
                k0 = 0; k1 = 0; fraction = 0;
                return;
            }
            // In locals, the outs written once at the end: each read of an out is a load through its pointer on Mono.
            double x;
            int k, next;
            if (periodic)
            {
                x = (coordinate - Math.Floor(coordinate)) * samples;
                k = (int)x;
                if (k >= samples) k = samples - 1; // coordinate a hair below an integer rounds up to 1.0
                next = k + 1;
                if (next == samples) next = 0;
            }
            else
            {
                double c = coordinate < 0 ? 0 : coordinate > 1 ? 1 : coordinate;
                x = c * (samples - 1);
                k = OpenPairStart(x, samples);
                next = k + 1;
            }
            k0 = k;
            k1 = next;
            // x - k is exact and already in [0, 1]: x lies in [0, samples] (periodic) or [0, samples - 1] (open), and
            // k is its integer part except at the top end, where x is that end and the fraction 1.
            fraction = x - k;
        }

        /// <summary>
        /// The first sample of the pair an open table interpolates at fractional sample <paramref name="x"/>
        /// (0..<paramref name="samples"/> - 1): its integer part, held at the last pair at the table's end. The
        /// fraction is <c>x - start</c>. <see cref="Locate"/> and <see cref="PhaseMap"/> (which splits its time itself)
        /// both take the pair from here.
        /// </summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        internal static int OpenPairStart(double x, int samples)
        {
            int k = (int)x;
            return k >= samples - 1 ? samples - 2 : k;
        }

        /// <summary>
        /// Adds <paramref name="weight"/> times the table of <paramref name="slot"/> at <paramref name="coordinate"/>
        /// to <paramref name="output"/>[0..channels). The reference the blend's pointer loops are tested against.
        /// </summary>
        public static void Accumulate<TFloats>(in StyleSlot slot, TFloats table, int channels, double coordinate, float weight, TFloats output)
            where TFloats : struct, IBuffer<float>
        {
            Locate(coordinate, slot.Samples, slot.Periodic != 0, out int k0, out int k1, out double t);
            int a = slot.Start + k0 * channels, b = slot.Start + k1 * channels;
            float ft = (float)t;
            for (int c = 0; c < channels; c++)
            {
                float x0 = table[a + c];
                output[c] += weight * (x0 + (table[b + c] - x0) * ft);
            }
        }

        /// <summary>
        /// <see cref="Accumulate{TFloats}(in StyleSlot, TFloats, int, double, float, TFloats)"/> by pointer, each row
        /// checked once (<see cref="PinnedFloats.Row"/>); when <paramref name="first"/>, onto zeros instead of the
        /// output's values (0 + x: the bits of zeroing it first).
        /// </summary>
        internal static unsafe void Accumulate(in StyleSlot slot, double coordinate, float weight, PinnedFloats table, int channels, bool first, PinnedFloats output)
        {
            Locate(coordinate, slot.Samples, slot.Periodic != 0, out int k0, out int k1, out double t);
            float* a = table.Row(slot.Start + k0 * channels, channels), b = table.Row(slot.Start + k1 * channels, channels);
            float* o = output.Row(0, channels), end = o + channels;
            float ft = (float)t;
            if (first)
                for (; o < end; o++, a++, b++) *o = 0f + weight * (*a + (*b - *a) * ft);
            else
                for (; o < end; o++, a++, b++) *o += weight * (*a + (*b - *a) * ft);
        }

        /// <summary>
        /// Two slots' <see cref="Accumulate(in StyleSlot, double, float, PinnedFloats, int, bool, PinnedFloats)"/> in one
        /// pass over the output, the first slot's term added first (the same operations, so the same bits): a blend of
        /// two sets reads and writes each output once instead of twice.
        /// </summary>
        internal static unsafe void AccumulatePair(in StyleSlot slotA, double coordinateA, float weightA,
            in StyleSlot slotB, double coordinateB, float weightB, PinnedFloats table, int channels, bool first, PinnedFloats output)
        {
            Locate(coordinateA, slotA.Samples, slotA.Periodic != 0, out int a0, out int a1, out double ta);
            Locate(coordinateB, slotB.Samples, slotB.Periodic != 0, out int b0, out int b1, out double tb);
            float* a = table.Row(slotA.Start + a0 * channels, channels), a2 = table.Row(slotA.Start + a1 * channels, channels);
            float* b = table.Row(slotB.Start + b0 * channels, channels), b2 = table.Row(slotB.Start + b1 * channels, channels);
            float* o = output.Row(0, channels), end = o + channels;
            float fa = (float)ta, fb = (float)tb;
            // For Mono's JIT: four channels a step (a quarter of the loop's bookkeeping and GC polls, paid per iteration),
            // two loops rather than a test of first per element (it does not unswitch), and no named float locals in the
            // loop (each would be stored to and reloaded from the stack; an element read twice is two loads instead).
            // The first term is rounded to float by its cast (the bits a float local gave); 0f + x keeps the bits of
            // adding onto zeros (-0 becomes +0).
            if (first)
            {
                for (; o + 3 < end; o += 4, a += 4, a2 += 4, b += 4, b2 += 4)
                {
                    o[0] = (float)(0f + weightA * (a[0] + (a2[0] - a[0]) * fa)) + weightB * (b[0] + (b2[0] - b[0]) * fb);
                    o[1] = (float)(0f + weightA * (a[1] + (a2[1] - a[1]) * fa)) + weightB * (b[1] + (b2[1] - b[1]) * fb);
                    o[2] = (float)(0f + weightA * (a[2] + (a2[2] - a[2]) * fa)) + weightB * (b[2] + (b2[2] - b[2]) * fb);
                    o[3] = (float)(0f + weightA * (a[3] + (a2[3] - a[3]) * fa)) + weightB * (b[3] + (b2[3] - b[3]) * fb);
                }
                for (; o < end; o++, a++, a2++, b++, b2++)
                    *o = (float)(0f + weightA * (*a + (*a2 - *a) * fa)) + weightB * (*b + (*b2 - *b) * fb);
            }
            else
            {
                for (; o + 3 < end; o += 4, a += 4, a2 += 4, b += 4, b2 += 4)
                {
                    o[0] = (float)(o[0] + weightA * (a[0] + (a2[0] - a[0]) * fa)) + weightB * (b[0] + (b2[0] - b[0]) * fb);
                    o[1] = (float)(o[1] + weightA * (a[1] + (a2[1] - a[1]) * fa)) + weightB * (b[1] + (b2[1] - b[1]) * fb);
                    o[2] = (float)(o[2] + weightA * (a[2] + (a2[2] - a[2]) * fa)) + weightB * (b[2] + (b2[2] - b[2]) * fb);
                    o[3] = (float)(o[3] + weightA * (a[3] + (a2[3] - a[3]) * fa)) + weightB * (b[3] + (b2[3] - b[3]) * fb);
                }
                for (; o < end; o++, a++, a2++, b++, b2++)
                    *o = (float)(*o + weightA * (*a + (*a2 - *a) * fa)) + weightB * (*b + (*b2 - *b) * fb);
            }
        }

        /// <summary>Channel <paramref name="channel"/> of the table of <paramref name="slot"/> at <paramref name="coordinate"/>.</summary>
        public static float Sample<TFloats>(in StyleSlot slot, TFloats table, int channels, int channel, double coordinate)
            where TFloats : struct, IBuffer<float>
        {
            Locate(coordinate, slot.Samples, slot.Periodic != 0, out int k0, out int k1, out double t);
            float x0 = table[slot.Start + k0 * channels + channel];
            return x0 + (table[slot.Start + k1 * channels + channel] - x0) * (float)t;
        }
    }
}

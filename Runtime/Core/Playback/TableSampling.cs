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
            double x;
            if (periodic)
            {
                x = (coordinate - Math.Floor(coordinate)) * samples;
                k0 = (int)x;
                if (k0 >= samples) k0 = samples - 1; // coordinate a hair below an integer rounds up to 1.0
                k1 = k0 + 1 == samples ? 0 : k0 + 1;
            }
            else
            {
                double c = coordinate < 0 ? 0 : coordinate > 1 ? 1 : coordinate;
                x = c * (samples - 1);
                k0 = (int)x;
                if (k0 >= samples - 1) k0 = samples - 2;
                k1 = k0 + 1;
            }
            fraction = x - k0;
            if (fraction < 0) fraction = 0;
            else if (fraction > 1) fraction = 1;
        }

        /// <summary>
        /// Adds <paramref name="weight"/> times the table of <paramref name="slot"/> at <paramref name="coordinate"/>
        /// to <paramref name="output"/>[0..channels).
        /// </summary>
        public static void Accumulate<TFloats>(in StyleSlot slot, TFloats table, int channels, double coordinate, float weight, TFloats output)
            where TFloats : struct, IBuffer<float> =>
            Accumulate(slot, coordinate, weight, table, channels, false, output);

        /// <summary>
        /// <see cref="Accumulate{TFloats}(in StyleSlot, TFloats, int, double, float, TFloats)"/>; when
        /// <paramref name="first"/>, onto zeros instead of the output's values (0 + x: the bits of zeroing it first).
        /// </summary>
        internal static void Accumulate<TFloats>(in StyleSlot slot, double coordinate, float weight, TFloats table, int channels, bool first, TFloats output)
            where TFloats : struct, IBuffer<float>
        {
            Locate(coordinate, slot.Samples, slot.Periodic != 0, out int k0, out int k1, out double t);
            int a = slot.Start + k0 * channels, b = slot.Start + k1 * channels;
            float ft = (float)t;
            for (int c = 0; c < channels; c++)
            {
                float x0 = table[a + c];
                output[c] = (first ? 0f : output[c]) + weight * (x0 + (table[b + c] - x0) * ft);
            }
        }

        /// <summary>
        /// Two slots' <see cref="Accumulate{TFloats}(in StyleSlot, double, float, TFloats, int, bool, TFloats)"/> in one
        /// pass over the output, the first slot's term added first (the same operations, so the same bits): per-element
        /// buffer access is the cost on Mono's JIT (a call-free but bounds-checked load or store each), and a blend of two
        /// sets reads and writes each output once instead of twice.
        /// </summary>
        internal static void AccumulatePair<TFloats>(in StyleSlot slotA, double coordinateA, float weightA,
            in StyleSlot slotB, double coordinateB, float weightB, TFloats table, int channels, bool first, TFloats output)
            where TFloats : struct, IBuffer<float>
        {
            Locate(coordinateA, slotA.Samples, slotA.Periodic != 0, out int a0, out int a1, out double ta);
            Locate(coordinateB, slotB.Samples, slotB.Periodic != 0, out int b0, out int b1, out double tb);
            int a = slotA.Start + a0 * channels, a2 = slotA.Start + a1 * channels;
            int b = slotB.Start + b0 * channels, b2 = slotB.Start + b1 * channels;
            float fa = (float)ta, fb = (float)tb;
            // Two loops rather than a test per element (Mono's JIT does not unswitch); 0f + x keeps the bits of
            // adding onto zeros (-0 becomes +0). The four read positions step with the channel.
            if (first)
            {
                // Four channels a step here (the every-frame case: the blend's first pass).
                // The first term is rounded to float by its cast (the bits a float local gave) and added in place.
                int c = 0;
                for (; c + 3 < channels; c += 4, a += 4, a2 += 4, b += 4, b2 += 4)
                {
                    float xa = table[a], xb = table[b];
                    output[c] = (float)(0f + weightA * (xa + (table[a2] - xa) * fa)) + weightB * (xb + (table[b2] - xb) * fb);
                    xa = table[a + 1]; xb = table[b + 1];
                    output[c + 1] = (float)(0f + weightA * (xa + (table[a2 + 1] - xa) * fa)) + weightB * (xb + (table[b2 + 1] - xb) * fb);
                    xa = table[a + 2]; xb = table[b + 2];
                    output[c + 2] = (float)(0f + weightA * (xa + (table[a2 + 2] - xa) * fa)) + weightB * (xb + (table[b2 + 2] - xb) * fb);
                    xa = table[a + 3]; xb = table[b + 3];
                    output[c + 3] = (float)(0f + weightA * (xa + (table[a2 + 3] - xa) * fa)) + weightB * (xb + (table[b2 + 3] - xb) * fb);
                }
                for (; c < channels; c++, a++, a2++, b++, b2++)
                {
                    float xa = table[a], xb = table[b];
                    float o = 0f + weightA * (xa + (table[a2] - xa) * fa);
                    output[c] = o + weightB * (xb + (table[b2] - xb) * fb);
                }
            }
            else
            {
                // Two channels a step: half the loop's bookkeeping and GC poll, which Mono's JIT pays per iteration.
                int c = 0;
                for (; c + 1 < channels; c += 2, a += 2, a2 += 2, b += 2, b2 += 2)
                {
                    float xa = table[a], xb = table[b];
                    float o = output[c] + weightA * (xa + (table[a2] - xa) * fa);
                    output[c] = o + weightB * (xb + (table[b2] - xb) * fb);
                    xa = table[a + 1]; xb = table[b + 1];
                    o = output[c + 1] + weightA * (xa + (table[a2 + 1] - xa) * fa);
                    output[c + 1] = o + weightB * (xb + (table[b2 + 1] - xb) * fb);
                }
                if (c < channels)
                {
                    float xa = table[a], xb = table[b];
                    float o = output[c] + weightA * (xa + (table[a2] - xa) * fa);
                    output[c] = o + weightB * (xb + (table[b2] - xb) * fb);
                }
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

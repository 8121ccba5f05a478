using System;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>
    /// StyleBlend.Mix reads the live sets two at a time in one pass over the output, onto zeros at first, by pointer over
    /// pinned rows (for Mono's JIT, where each buffer access costs); it must give the bits of zeroing the output and
    /// adding one set at a time through the bounds-checked indexer path,
    /// <see cref="TableSampling.Accumulate{TFloats}(in StyleSlot, TFloats, int, double, float, TFloats)"/>.
    /// </summary>
    public class StyleBlendPairTests
    {
        [Test]
        public void Mix_IsOneSetAtATime_BitForBit([Values(1, 2, 3, 4, 5)] int sets, [Values(12, 13, 14, 15)] int channels)
        {
            // Every remainder of the first pass's four channels a step (12 + 0..3).
            const int samples = 9;
            var random = new Random(sets);
            var slots = new StyleSlot[sets];
            var tables = new float[sets * samples * channels];
            for (int i = 0; i < tables.Length; i++) tables[i] = (float)(random.NextDouble() * 20 - 10);
            for (int s = 0; s < sets; s++)
                slots[s] = new StyleSlot(s * samples * channels, samples, s % 2 == 0, s % 3 == 1 ? TableCoordinate.ClipTime : TableCoordinate.GaitPhase);
            int compared = 0;
            for (int trial = 0; trial < 200; trial++)
            {
                var weights = new float[sets];
                for (int s = 0; s < sets; s++)
                    weights[s] = random.Next(3) == 0 ? 0f : random.Next(9) == 0 ? -0f : (float)(random.NextDouble() * 1.5 - 0.25);
                double phase = random.NextDouble() * 4 - 2, clipTime = random.NextDouble() * 1.2 - 0.1;
                float intensity = trial % 10 == 0 ? 0f : (float)(random.NextDouble() * 2);
                var output = new float[channels];
                for (int c = 0; c < channels; c++) output[c] = float.NaN; // Mix must overwrite every channel
                StyleBlend.Mix(slots, tables, weights, channels, phase, clipTime, intensity, output);

                var expected = new float[channels];
                for (int s = 0; s < sets; s++)
                {
                    float w = weights[s] * intensity;
                    if (w == 0f) continue;
                    double coordinate = slots[s].Coordinate == TableCoordinate.GaitPhase ? phase : clipTime;
                    TableSampling.Accumulate(slots[s], new ArrayBuffer<float>(tables), channels, coordinate, w, new ArrayBuffer<float>(expected));
                }
                for (int c = 0; c < channels; c++)
                    Assert.AreEqual(BitConverter.SingleToInt32Bits(expected[c]), BitConverter.SingleToInt32Bits(output[c]), $"trial {trial}, channel {c}");
                compared++;
            }
            Assert.AreEqual(200, compared);
        }

        [Test]
        public void Mix_ARowOutsideTheTables_Throws_AndReadsNothingOutside()
        {
            // The pointer loops check each row once instead of each element: a slot whose last sample would run past the
            // table (8 samples x 4 channels declared over 31 floats), or an output shorter than the channels, must throw
            // as the indexer did, never read or write outside.
            var tables = new float[31];
            var slots = new[] { new StyleSlot(0, 8, false, TableCoordinate.ClipTime) };
            var output = new float[4];
            Assert.Throws<IndexOutOfRangeException>(() => StyleBlend.Mix(slots, tables, new[] { 1f }, 4, 0, 1.0, 1f, output));
            Assert.DoesNotThrow(() => StyleBlend.Mix(slots, new float[32], new[] { 1f }, 4, 0, 1.0, 1f, output));
            Assert.Throws<IndexOutOfRangeException>(() => StyleBlend.Mix(slots, new float[32], new[] { 1f }, 4, 0, 1.0, 1f, new float[3]));
            var pair = new[] { slots[0], new StyleSlot(-4, 8, true, TableCoordinate.GaitPhase) };
            Assert.Throws<IndexOutOfRangeException>(() => StyleBlend.Mix(pair, new float[32], new[] { 1f, 1f }, 4, 0, 0.5, 1f, output));
        }
    }
}

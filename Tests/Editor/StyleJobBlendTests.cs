using System;
using MotionStyle.Core.Playback;
using MotionStyle.Internal;
using NUnit.Framework;
using Unity.Collections;

namespace MotionStyle.Tests
{
    /// <summary>
    /// EditMode: the style job's blend reads its native arrays by address (<see cref="NativeFloats"/>:
    /// <c>GetUnsafeReadOnlyPtr</c> / <c>GetUnsafePtr</c>, under the Editor's safety system) and must give
    /// <see cref="StyleMixer"/>'s bits (the same Core blend over pinned managed arrays) on random tables: four sets with
    /// one at weight 0, so a pair is read onto zeros and the last set added after it.
    /// </summary>
    public class StyleJobBlendTests
    {
        [Test]
        public void MixOffsets_GivesStyleMixersBits_OnRandomTables()
        {
            const int channels = 13, samples = 9;
            var random = new Random(22);
            var tables = new StyleTable[4];
            var map = new int[channels];
            for (int d = 0; d < channels; d++) map[d] = d;
            for (int t = 0; t < tables.Length; t++)
            {
                var posture = new double[samples][];
                var movement = new double[samples][];
                for (int k = 0; k < samples; k++)
                {
                    posture[k] = new double[channels];
                    movement[k] = new double[channels];
                    for (int d = 0; d < channels; d++)
                    {
                        posture[k][d] = random.NextDouble() * 20 - 10;
                        movement[k][d] = random.NextDouble() - 0.5;
                    }
                }
                tables[t] = StyleTable.FromPhaseMajor(posture, movement, map, channels);
            }
            var mixer = new StyleMixer(tables);
            var weights = new[] { 0.7f, 0.3f, 0f, 1.2f };
            var job = new StyleJob
            {
                Slots = Native(mixer.Slots), Tables = Native(mixer.Tables), Weights = Native(weights),
                Offsets = new NativeArray<float>(channels, Allocator.Temp),
                ResidualSlots = Native(mixer.ResidualSlots), ResidualValues = Native(mixer.ResidualValues),
                ResidualChannels = Native(mixer.ResidualChannels), Channels = channels, Intensity = 0.8f,
            };
            try
            {
                var expected = new float[channels];
                for (int trial = 0; trial < 50; trial++)
                {
                    job.Phase = random.NextDouble() * 4 - 2;
                    mixer.Evaluate(job.Phase, job.ClipTime, weights, job.Intensity, expected);
                    job.MixOffsets();
                    for (int c = 0; c < channels; c++)
                        Assert.AreEqual(BitConverter.SingleToInt32Bits(expected[c]), BitConverter.SingleToInt32Bits(job.Offsets[c]), $"trial {trial}, channel {c}");
                }
            }
            finally
            {
                job.Slots.Dispose(); job.Tables.Dispose(); job.Weights.Dispose(); job.Offsets.Dispose();
                job.ResidualSlots.Dispose(); job.ResidualValues.Dispose(); job.ResidualChannels.Dispose();
            }
        }

        static NativeArray<T> Native<T>(T[] values) where T : struct
        {
            var array = new NativeArray<T>(values.Length, Allocator.Temp);
            for (int i = 0; i < values.Length; i++) array[i] = values[i];
            return array;
        }
    }
}

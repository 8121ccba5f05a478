using System;
using System.Collections.Generic;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Several baked SF sets side by side in one flat table, ready for <see cref="StyleBlend.Mix{TSlots, TFloats}"/>:
    /// the managed form of what the Unity style job holds in native arrays (and what the benchmark measures).
    /// Building allocates; <see cref="Evaluate"/> does not.
    /// </summary>
    public sealed class StyleMixer
    {
        readonly StyleSlot[] _slots;
        readonly float[] _tables;

        /// <summary>Lays out <paramref name="tables"/>, which must share a channel count.</summary>
        /// <exception cref="ArgumentException">No tables, or their channel counts differ.</exception>
        public StyleMixer(IReadOnlyList<StyleTable> tables)
        {
            if (tables == null) throw new ArgumentNullException(nameof(tables));
            if (tables.Count == 0) throw new ArgumentException("At least one table is needed.", nameof(tables));
            Channels = tables[0].Channels;
            _slots = new StyleSlot[tables.Count];
            int total = 0;
            for (int i = 0; i < tables.Count; i++)
            {
                if (tables[i].Channels != Channels)
                    throw new ArgumentException($"Table {i} has {tables[i].Channels} channels, table 0 has {Channels}.", nameof(tables));
                _slots[i] = tables[i].SlotAt(total);
                total += tables[i].Values.Length;
            }
            _tables = new float[total];
            for (int i = 0; i < tables.Count; i++)
                Array.Copy(tables[i].Values, 0, _tables, _slots[i].Start, tables[i].Values.Length);
        }

        /// <summary>Channels (target DOFs) per sample.</summary>
        public int Channels { get; }
        /// <summary>Number of sets.</summary>
        public int Count => _slots.Length;
        /// <summary>The slots, in set order.</summary>
        public StyleSlot[] Slots => _slots;
        /// <summary>The flat table the slots point into.</summary>
        public float[] Tables => _tables;

        /// <summary>
        /// Writes the blended offset per channel to <paramref name="output"/> (at least <see cref="Channels"/> long)
        /// for the weights given (at least <see cref="Count"/>).
        /// </summary>
        public void Evaluate(double phaseCycles, double clipTime, float[] weights, float intensity, float[] output)
        {
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            if (output == null) throw new ArgumentNullException(nameof(output));
            if (weights.Length < Count) throw new ArgumentException($"{weights.Length} weights for {Count} sets.", nameof(weights));
            if (output.Length < Channels) throw new ArgumentException($"The output holds {output.Length} values, {Channels} are needed.", nameof(output));
            StyleBlend.Mix(new ArrayBuffer<StyleSlot>(_slots), new ArrayBuffer<float>(_tables), new ArrayBuffer<float>(weights), Channels,
                phaseCycles, clipTime, intensity, new ArrayBuffer<float>(output));
        }
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Several tabulated SF sets side by side in one flat table, ready for <see cref="StyleBlend.Mix{TSlots}"/>:
    /// the managed form of what the Unity style job holds in native arrays (and what the benchmark measures).
    /// Building allocates; <see cref="Evaluate(double, double, double, float[], float, float[])"/> does not.
    /// </summary>
    public sealed class StyleMixer
    {
        readonly StyleSlot[] _slots;
        readonly float[] _tables;
        readonly ResidualSlot[] _residualSlots;
        readonly float[] _residualValues;
        readonly int[] _residualChannels;

        /// <summary>Lays out <paramref name="tables"/>, which must share a channel count.</summary>
        /// <exception cref="ArgumentException">No tables, or their channel counts differ.</exception>
        public StyleMixer(IReadOnlyList<StyleTable> tables) : this(tables, null) { }

        /// <summary>
        /// Lays out <paramref name="tables"/> and, per set in the same order, its movement residual
        /// (<paramref name="residuals"/>; null entries or a null list: none).
        /// </summary>
        /// <exception cref="ArgumentException">No tables, their channel counts differ, or a residual drives a channel out of range.</exception>
        public StyleMixer(IReadOnlyList<StyleTable> tables, IReadOnlyList<ResidualTable?>? residuals)
        {
            if (tables == null) throw new ArgumentNullException(nameof(tables));
            if (tables.Count == 0) throw new ArgumentException("At least one table is needed.", nameof(tables));
            Channels = tables[0].Channels;
            _slots = new StyleSlot[tables.Count];
            int total = 0;
            for (int i = 0; i < tables.Count; i++)
            {
                if (tables[i] == null) throw new ArgumentNullException(nameof(tables));
                if (tables[i].Channels != Channels)
                    throw new ArgumentException($"Table {i} has {tables[i].Channels} channels, table 0 has {Channels}.", nameof(tables));
                // The same table object twice (a set's full and posture-only tables when it has no direction rule) is stored once.
                int same = FirstIndexOf(tables, i);
                if (same < i) { _slots[i] = _slots[same]; continue; }
                _slots[i] = tables[i].SlotAt(total);
                total += tables[i].Values.Length;
            }
            _tables = new float[total];
            for (int i = 0; i < tables.Count; i++)
                if (FirstIndexOf(tables, i) == i) Array.Copy(tables[i].Values, 0, _tables, _slots[i].Start, tables[i].Values.Length);
            if (residuals != null && residuals.Count != tables.Count)
                throw new ArgumentException($"{residuals.Count} residuals for {tables.Count} tables.", nameof(residuals));
            _residualSlots = new ResidualSlot[tables.Count];
            int values = 0, columns = 0;
            for (int i = 0; residuals != null && i < residuals.Count; i++)
            {
                ResidualTable? r = residuals[i];
                if (r == null) continue;
                foreach (int c in r.Channels)
                    if (c < 0 || c >= Channels) throw new ArgumentException($"Residual {i} drives channel {c}; the tables have {Channels}.", nameof(residuals));
                _residualSlots[i] = r.SlotAt(values, columns);
                values += r.Values.Length;
                columns += r.Channels.Length;
            }
            _residualValues = new float[values];
            _residualChannels = new int[columns];
            for (int i = 0; residuals != null && i < residuals.Count; i++)
            {
                ResidualTable? r = residuals[i];
                if (r == null) continue;
                Array.Copy(r.Values, 0, _residualValues, _residualSlots[i].Start, r.Values.Length);
                Array.Copy(r.Channels, 0, _residualChannels, _residualSlots[i].ChannelStart, r.Channels.Length);
            }
        }

        static int FirstIndexOf(IReadOnlyList<StyleTable> tables, int i)
        {
            for (int j = 0; j < i; j++)
                if (ReferenceEquals(tables[j], tables[i])) return j;
            return i;
        }

        /// <summary>Channels (target DOFs) per sample.</summary>
        public int Channels { get; }
        /// <summary>Number of sets.</summary>
        public int Count => _slots.Length;
        /// <summary>The slots, in set order.</summary>
        public StyleSlot[] Slots => _slots;
        /// <summary>The flat table the slots point into.</summary>
        public float[] Tables => _tables;

        /// <summary>Per set, where its movement residual lies (default slots: none).</summary>
        public ResidualSlot[] ResidualSlots => _residualSlots;
        /// <summary>The flat residual values the residual slots point into.</summary>
        public float[] ResidualValues => _residualValues;
        /// <summary>The flat target channels of the residuals' columns.</summary>
        public int[] ResidualChannels => _residualChannels;

        /// <summary>
        /// Writes the blended offset per channel to <paramref name="output"/> (at least <see cref="Channels"/> long)
        /// for the weights given (at least <see cref="Count"/>), the residuals read at output time 0.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)] // a per-frame call: Mono's JIT inlines only what is asked for
        public void Evaluate(double phaseCycles, double clipTime, float[] weights, float intensity, float[] output) =>
            Evaluate(phaseCycles, clipTime, 0, weights, intensity, output);

        /// <summary>
        /// Writes the blended offset per channel (tables at <paramref name="phaseCycles"/> or <paramref name="clipTime"/>,
        /// residuals at output time <paramref name="seconds"/>) to <paramref name="output"/>.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public void Evaluate(double phaseCycles, double clipTime, double seconds, float[] weights, float intensity, float[] output)
        {
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            if (output == null) throw new ArgumentNullException(nameof(output));
            if (weights.Length < Count) throw new ArgumentException($"{weights.Length} weights for {Count} sets.", nameof(weights));
            if (output.Length < Channels) throw new ArgumentException($"The output holds {output.Length} values, {Channels} are needed.", nameof(output));
            StyleBlend.Mix(_slots, _tables, weights, Channels, phaseCycles, clipTime, intensity, output,
                _residualSlots, _residualValues, _residualChannels, seconds);
        }
    }
}

#nullable enable
using System;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Where one set's tabulated movement residual lies in the flat arrays shared by several sets: its values
    /// (sample-major, <see cref="ChannelCount"/> per sample) from <see cref="Start"/>, the target channel of each column
    /// from <see cref="ChannelStart"/>. Periodic in output time with period <see cref="PeriodSeconds"/>. Blittable, so it
    /// fits in a native array. A default slot (no samples) adds nothing.
    /// </summary>
    public struct ResidualSlot
    {
        /// <summary>Index of the first value in the flat value array.</summary>
        public int Start;
        /// <summary>Samples per period (0: the set has no residual).</summary>
        public int Samples;
        /// <summary>Index of the first column's channel in the flat channel array.</summary>
        public int ChannelStart;
        /// <summary>Columns (target channels driven).</summary>
        public int ChannelCount;
        /// <summary>Output seconds one period covers.</summary>
        public double PeriodSeconds;
    }

    /// <summary>
    /// One set's movement residual (<see cref="MovementResidual"/>) tabulated for playback on a bound target: only the DOFs
    /// the set kept that drive a target channel, looped with <see cref="SeamBlend"/> so a long output tiles it without a
    /// jump, keyed by the output's own time (it is not in step with anything: a tremor keeps its own clock). Built once
    /// at bind time; <see cref="StyleBlend.AddResidual"/> samples it per frame without allocating.
    /// </summary>
    public sealed class ResidualTable
    {
        ResidualTable(float[] values, int[] channels, int samples, double periodSeconds)
        {
            Values = values;
            Channels = channels;
            Samples = samples;
            PeriodSeconds = periodSeconds;
        }

        /// <summary>Sample-major values, <see cref="Samples"/> x <see cref="Channels"/>.Length, DOF units.</summary>
        public float[] Values { get; }
        /// <summary>The target channel of each column.</summary>
        public int[] Channels { get; }
        /// <summary>Samples per period (sample k at output time k / rate).</summary>
        public int Samples { get; }
        /// <summary>Output seconds one period covers.</summary>
        public double PeriodSeconds { get; }

        /// <summary>The slot of this table stored from <paramref name="start"/> (values) and <paramref name="channelStart"/> (channels).</summary>
        public ResidualSlot SlotAt(int start, int channelStart) => new ResidualSlot
        {
            Start = start, Samples = Samples, ChannelStart = channelStart, ChannelCount = Channels.Length, PeriodSeconds = PeriodSeconds,
        };

        /// <summary>
        /// Tabulates <paramref name="set"/>'s residual for the channels <paramref name="channelOfDof"/> maps its DOFs to
        /// (-1 drops a DOF), times <paramref name="movementScale"/>; null when the set has none, none of its DOFs is bound,
        /// or the target travels the other way (<see cref="DirectionRule"/>: then only posture transfers, not movement).
        /// </summary>
        /// <exception cref="ArgumentException">The mapping does not match the set, or the residual's shape is inconsistent.</exception>
        public static ResidualTable? Tabulate(SecondaryFeatureSet set, int[] channelOfDof, double movementScale = 1,
            Kinematics.TravelDirection targetTravel = Kinematics.TravelDirection.Forward)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (channelOfDof == null) throw new ArgumentNullException(nameof(channelOfDof));
            if (DirectionRule.For(set.Source.Travel, targetTravel) == DirectionTransfer.PostureOnly) return null;
            MovementResidual? r = set.Residual;
            if (r == null || r.FrameCount < 2 || !(set.Source.FrameRate > 0)) return null;
            if (channelOfDof.Length != set.DofCount)
                throw new ArgumentException($"The mapping has {channelOfDof.Length} DOFs, the set {set.DofCount}.", nameof(channelOfDof));
            int kept = 0;
            foreach (int d in r.Dofs)
            {
                if (d < 0 || d >= channelOfDof.Length) throw new ArgumentException($"Residual DOF index {d} is outside the set's {set.DofCount} DOFs.", nameof(set));
                if (channelOfDof[d] >= 0) kept++;
            }
            if (kept == 0) return null;
            int frames = r.FrameCount;
            var channels = new int[kept];
            var open = new float[frames * kept];
            int j = 0;
            for (int k = 0; k < r.Dofs.Length; k++)
            {
                int c = channelOfDof[r.Dofs[k]];
                if (c < 0) continue;
                channels[j] = c;
                for (int f = 0; f < frames; f++)
                {
                    double[] row = r.Values[f];
                    if (row == null || row.Length != r.Dofs.Length) throw new ArgumentException($"Residual row {f} does not hold {r.Dofs.Length} values.", nameof(set));
                    open[f * kept + j] = (float)(movementScale * row[k]);
                }
                j++;
            }
            int window = (int)Math.Ceiling(SeamBlend.DefaultWindowFraction * frames);
            float[] periodic = SeamBlend.MakePeriodic(open, frames, kept, window);
            return new ResidualTable(periodic, channels, frames - 1, (frames - 1) / set.Source.FrameRate);
        }
    }
}

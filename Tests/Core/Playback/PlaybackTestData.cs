using System;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>Small synthetic SF sets whose tabulated values can be worked out by hand.</summary>
    static class PlaybackTestData
    {
        public const int CycleSamples = 64;

        /// <summary>
        /// A cyclic set of <paramref name="dofs"/> DOFs: posture_d(phase) = offset + d + amplitude sin(2 pi phase),
        /// movement_d(phase) = 0.1 (d + 1) cos(2 pi phase), temporal ratio <paramref name="temporal"/>.
        /// </summary>
        public static SecondaryFeatureSet Cyclic(int dofs, double offset, double amplitude, double temporal)
        {
            var posture = new double[CycleSamples][];
            var movement = new double[CycleSamples][];
            for (int k = 0; k < CycleSamples; k++)
            {
                double a = 2 * Math.PI * k / CycleSamples;
                posture[k] = new double[dofs];
                movement[k] = new double[dofs];
                for (int d = 0; d < dofs; d++)
                {
                    posture[k][d] = offset + d + amplitude * Math.Sin(a);
                    movement[k][d] = 0.1 * (d + 1) * Math.Cos(a);
                }
            }
            return new SecondaryFeatureSet
            {
                Source = { FrameRate = 60 },
                Temporal = { Ratio = temporal, RatioSource = TemporalRatio.Cycle },
                Dofs = Dofs(dofs),
                Cycle = new CycleForm { Posture = posture, Movement = movement, StylePeriodSeconds = 1.2, NeutralPeriodSeconds = 1.0, Cycles = 3 },
            };
        }

        /// <summary>A non-cyclic set: posture_d(frame) = d + frame / (frames - 1), movement 0.</summary>
        public static SecondaryFeatureSet Timeline(int dofs, int frames, double temporal)
        {
            var posture = new double[frames][];
            var movement = new double[frames][];
            for (int f = 0; f < frames; f++)
            {
                posture[f] = new double[dofs];
                movement[f] = new double[dofs];
                for (int d = 0; d < dofs; d++) posture[f][d] = d + f / (double)(frames - 1);
            }
            return new SecondaryFeatureSet
            {
                Source = { FrameRate = 60, FrameCount = frames },
                Temporal = { Ratio = temporal },
                Dofs = Dofs(dofs),
                Timeline = { Posture = posture, Movement = movement },
            };
        }

        public static DofFeature[] Dofs(int count)
        {
            var dofs = new DofFeature[count];
            for (int d = 0; d < count; d++) dofs[d] = new DofFeature("Joint" + d + ".rx", 1, 4);
            return dofs;
        }

        public static int[] Identity(int count)
        {
            var map = new int[count];
            for (int i = 0; i < count; i++) map[i] = i;
            return map;
        }
    }
}

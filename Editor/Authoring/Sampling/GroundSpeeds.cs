#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Authoring.Sampling
{
    /// <summary>
    /// Ground speeds of sampled Unity clips for extraction's speed ratio: the horizontal part of each clip's mean
    /// root-motion velocity (<c>Motion.averageSpeed</c>, x and z). Only the ratio of style to neutral enters the set, so
    /// the unit (metres per second for generic rigs, the humanoid's normalised units for humanoids) cancels out, as long
    /// as every clip is measured the same way.
    /// </summary>
    public static class GroundSpeeds
    {
        /// <summary>Below this horizontal speed (units per second) a clip is treated as walking in place.</summary>
        public const double InPlaceBelow = 1e-3;

        /// <summary>Centimetres per unit the speeds are reported in (extraction documents its speeds in cm/s).</summary>
        public const double CentimetresPerUnit = RigScale.CentimetresPerUnityUnit;

        /// <summary>
        /// The style's and the neutrals' speeds in cm/s from their mean root-motion velocities (x, z in units per second),
        /// or false when any clip walks in place (no root motion: the ratio would be 0 / 0). Then the set gets no speed
        /// ratio and a translated gait covers ground at its cadence.
        /// </summary>
        /// <exception cref="ArgumentNullException">An argument is null.</exception>
        public static bool TryFromAverageVelocities((double X, double Z) style, IReadOnlyList<(double X, double Z)> neutrals,
            out double styleCmPerSecond, out double[] neutralCmPerSecond)
        {
            if (neutrals == null) throw new ArgumentNullException(nameof(neutrals));
            styleCmPerSecond = 0;
            neutralCmPerSecond = Array.Empty<double>();
            double s = Horizontal(style);
            if (!(s >= InPlaceBelow)) return false;
            var n = new double[neutrals.Count];
            for (int i = 0; i < n.Length; i++)
            {
                n[i] = Horizontal(neutrals[i]);
                if (!(n[i] >= InPlaceBelow)) return false;
                n[i] *= CentimetresPerUnit;
            }
            styleCmPerSecond = s * CentimetresPerUnit;
            neutralCmPerSecond = n;
            return true;
        }

        static double Horizontal((double X, double Z) v) => Math.Sqrt(v.X * v.X + v.Z * v.Z);
    }
}

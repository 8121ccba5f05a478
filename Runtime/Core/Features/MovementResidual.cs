#nullable enable
using System;

namespace MotionStyle.Core.Features
{
    /// <summary>
    /// The part of the movement feature (Eq. 10) that the cycle form does not explain: per frame, the movement minus the
    /// folded cycle movement at that frame's gait phase. A tremor, a shiver or a twitch does not repeat every step, so
    /// the fold (a few harmonics of the gait) averages it away; this keeps it, to be played on the output's own time.
    /// </summary>
    /// <remarks>
    /// Stored compactly: only the DOFs whose residual RMS exceeds the extraction's threshold, at the set's analysis rate
    /// (<see cref="SetSource.FrameRate"/>), values rounded to <see cref="Resolution"/> (DOF units: degrees,
    /// cm or muscle units). Frame-major like the set's other per-frame features: <c>Values[frame][k]</c> is DOF
    /// <c>Dofs[k]</c>.
    /// </remarks>
    public sealed class MovementResidual
    {
        /// <summary>Rounding step of the stored values, DOF units (1e-3 degrees: far below what a pose shows).</summary>
        public const double Resolution = 1e-3;

        /// <summary>Indices (into <see cref="SecondaryFeatureSet.Dofs"/>) of the DOFs kept, strictly increasing.</summary>
        public int[] Dofs { get; set; } = Array.Empty<int>();
        /// <summary>The residual per frame of the stylistic clip at the analysis rate, frame-major <c>[frame][k]</c>.</summary>
        public double[][] Values { get; set; } = Array.Empty<double[]>();

        /// <summary>Frames stored.</summary>
        public int FrameCount => Values.Length;

        /// <summary><paramref name="value"/> rounded to <see cref="Resolution"/> (what extraction stores).</summary>
        public static double Round(double value) => Math.Round(value / Resolution) * Resolution;
    }
}

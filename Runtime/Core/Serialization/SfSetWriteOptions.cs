#nullable enable
using System;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// How <see cref="SfSetJson"/> writes a set. <see cref="Compact"/> (what extraction writes) keeps everything
    /// application reads and leaves out the per-frame data a gait set's cycle form already carries; <see cref="Full"/>
    /// writes every field the set holds at double precision (the asset's round trip, research).
    /// </summary>
    /// <remarks>
    /// Only the fields named here are ever left out: any other field of the set (one added later) is written as it is.
    /// </remarks>
    public sealed class SfSetWriteOptions
    {
        /// <summary>
        /// Write the per-frame movement, posture, warp path, neutral signals and J(omega) curves even when a cycle form
        /// carries what application reads (figures, research, <c>apply --alignment cotw</c> on a gait set).
        /// </summary>
        public bool KeepSignals { get; set; }

        /// <summary>
        /// Write feature and signal matrices (movement, posture, cycle form, neutral signals, J(omega)) at float32
        /// precision: the player tabulates features as floats, so nothing it reads changes. Scalars, DOF omegas and weights,
        /// the skeleton and the warp path keep double precision: they drive timing, decoding and where on the timeline a
        /// frame falls (a float warp, 6e-5 frames coarse at frame 800, moved CoTW results by 1.4e-4 instead of 1e-5).
        /// </summary>
        public bool SinglePrecision { get; set; }

        /// <summary>What extraction writes: no redundant per-frame data, float32 matrices.</summary>
        public static SfSetWriteOptions Compact => new SfSetWriteOptions { KeepSignals = false, SinglePrecision = true };

        /// <summary>Every field the set holds, every number at double precision (<see cref="SfSetJson.Write(SecondaryFeatureSet)"/>).</summary>
        public static SfSetWriteOptions Full => new SfSetWriteOptions { KeepSignals = true, SinglePrecision = false };

        /// <summary>
        /// True when application reads <paramref name="set"/>'s cycle form, not its per-frame features: a cycle form
        /// not extracted by CoTW (the gait path of <c>StyleTable.Tabulate</c> and <c>BoundStyle</c>). Then per-frame
        /// movement, posture, warp path and neutral signals may be absent.
        /// </summary>
        public static bool CycleFormCarries(SecondaryFeatureSet set)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            // Null-safe: validation asks before it has checked the cycle form of a set built in code.
            return set.Cycle?.Movement != null && set.Cycle.Movement.Length > 0 && set.Settings.Alignment != AlignmentMode.Cotw;
        }
    }
}

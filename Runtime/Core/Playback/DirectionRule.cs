#nullable enable
using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>What of a set transfers to a target travelling another way than the set's source clip.</summary>
    public enum DirectionTransfer
    {
        /// <summary>The whole cycle form, keyed to the target's gait phase (same direction, or a quarter turn).</summary>
        Full,
        /// <summary>
        /// The posture only: the cycle form's mean over the phase, at <see cref="DirectionRule.PostureOnlyWeight"/>, with
        /// no phase-locked movement (opposite directions: forward against backward, left against right).
        /// </summary>
        PostureOnly,
    }

    /// <summary>
    /// The application model's one rule for the direction of travel (<see cref="TravelDirection"/>): what of a gait set
    /// extracted from a clip travelling one way is applied to a target travelling another, and what the result says
    /// about it. Every caller bakes cycle forms through <see cref="StyleTable.FromCycle"/>, which applies it.
    /// </summary>
    /// <remarks>
    /// Measured on the shared dataset-1 backward walks (7 styles x 2 forward source takes, the forward neutrals as the
    /// library, the backward neutral as the target, body-frame error against the real styled backward take): the full
    /// cycle form beat the unchanged neutral in 2 of 14 cases; the cycle read time-reversed in 5, shifted by half a cycle
    /// in 5, the cycle's posture without movement in 2, the phase mean at full weight in 9, at 40 % in 13. A forward
    /// walk's phase-locked swing (knee and hip curves, arm swing against the leading leg) is the wrong shape for a
    /// backward step whichever way it is keyed; its mean pose (lean, arm carriage, head) is what carries over, and at full
    /// weight it over-states the leg part that forward travel itself puts into it. Quarter turns keep the full form: the
    /// issue's measure on strafing walks had the full form beating the neutral in 86-93 % of styles.
    /// </remarks>
    public static class DirectionRule
    {
        /// <summary>
        /// Weight of the posture-only offset, on top of the blend weight: the best of 0.3-0.7 on the measure above
        /// (13 of 14 beat the neutral at 0.4, 12 at 0.3, 11 at 0.5 and 0.6, 9 at 0.7 and 1); tuned on that set, no held-out data.
        /// </summary>
        public const double PostureOnlyWeight = 0.4;

        /// <summary>What transfers from a set extracted from a <paramref name="style"/> clip to a <paramref name="target"/> travelling as given.</summary>
        public static DirectionTransfer For(TravelDirection style, TravelDirection target) =>
            Opposite(style, target) ? DirectionTransfer.PostureOnly : DirectionTransfer.Full;

        /// <summary>
        /// The sentence a result carries about the direction (e.g. "target walks backward; style from a forward walk:
        /// posture only (40 %)"), or null when everything transfers.
        /// </summary>
        public static string? Note(TravelDirection style, TravelDirection target)
        {
            if (For(style, target) == DirectionTransfer.Full) return null;
            return $"target walks {TravelDirections.Name(target)}; style from a {TravelDirections.Name(style)} walk: posture only ({PostureOnlyWeight * 100:0} %)";
        }

        /// <summary>
        /// The cycle form as applied under <paramref name="transfer"/>, phase-major <c>[sample][dof]</c>: posture plus
        /// <paramref name="movementScale"/> times movement (Full), or that sum's mean over the phase times
        /// <see cref="PostureOnlyWeight"/> in every sample (PostureOnly).
        /// </summary>
        public static double[][] Offsets(CycleForm cycle, DirectionTransfer transfer, double movementScale = 1)
        {
            if (cycle == null) throw new ArgumentNullException(nameof(cycle));
            int n = cycle.Samples, dofs = n > 0 ? cycle.Posture[0].Length : 0;
            var result = new double[n][];
            for (int k = 0; k < n; k++)
            {
                result[k] = new double[dofs];
                for (int d = 0; d < dofs; d++) result[k][d] = cycle.Posture[k][d] + movementScale * cycle.Movement[k][d];
            }
            if (transfer == DirectionTransfer.Full || n == 0) return result;
            var mean = new double[dofs];
            for (int k = 0; k < n; k++)
                for (int d = 0; d < dofs; d++) mean[d] += result[k][d] / n;
            for (int k = 0; k < n; k++)
                for (int d = 0; d < dofs; d++) result[k][d] = PostureOnlyWeight * mean[d];
            return result;
        }

        static bool Opposite(TravelDirection a, TravelDirection b) =>
            (a == TravelDirection.Forward && b == TravelDirection.Backward) || (a == TravelDirection.Backward && b == TravelDirection.Forward)
            || (a == TravelDirection.Left && b == TravelDirection.Right) || (a == TravelDirection.Right && b == TravelDirection.Left);
    }
}

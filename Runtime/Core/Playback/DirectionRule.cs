#nullable enable
using System;
using MotionStyle.Core.Dofs;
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
        /// The posture only: the cycle form's mean over the phase, weighted per body part by
        /// <see cref="DirectionRule.PostureWeight"/>, with no phase-locked movement (opposite directions: forward against
        /// backward, left against right).
        /// </summary>
        PostureOnly,
    }

    /// <summary>
    /// The application model's one rule for the direction of travel (<see cref="TravelDirection"/>): what of a gait set
    /// extracted from a clip travelling one way is applied to a target travelling another, and what the result says
    /// about it. Every caller tabulates cycle forms through <see cref="StyleTable.FromCycle"/>, which applies it.
    /// </summary>
    /// <remarks>
    /// Measured on the shared dataset-1 walks, body-frame error against the real styled take, each candidate a weight on
    /// the cycle form's phase mean per body part (upper body, legs); held-out figures by leaving one of the seven styles out,
    /// choosing the candidate on the other six (most cases beating the unchanged neutral, ties to the lower mean) and
    /// scoring the seventh (<c>DirectionTransferStudyTests</c>).
    /// <para>A forward style on a backward walk (7 styles x 2 forward source takes, the backward neutral as the target): the
    /// full cycle form beat the unchanged neutral in 2 of 14 cases; read time-reversed 5, shifted by half a cycle 5; the
    /// phase mean on every part at 40 %: 13 of 14 in-sample and 13 of 14 held out (12.28 cm against the neutral's 12.64;
    /// every fold chose 40 %); on the upper body only 9 held out, on the legs only 8, per part 12. A forward walk's
    /// phase-locked swing is the wrong shape for a backward step whichever way it is keyed; its mean pose is what carries
    /// over, and at full weight it over-states the leg part that forward travel itself puts into it.</para>
    /// <para>A backward style on a forward walk (7 styles from their backward takes, each on the two forward neutrals): the
    /// full cycle form 0 of 14, every part at 40 % 5 (9.84 cm against 9.67), the best single weight (20 %) 9 held out
    /// (9.51); the legs' mean alone at 60 %, nothing above the hips, 10 of 14 held out (9.34 cm; every fold chose 60 %):
    /// a backward walk's torso and arms (leaning, looking back) do not carry forward, its leg carriage does.</para>
    /// <para>The figures above were measured before two fixes of 2026-12-17 that changed the dataset-1 sets (one motion root
    /// for clips that carry their travel on different joints; the walking speed of one-cycle loops).</para>
    /// <para>Selected by nested leave-one-style-out (2026-12-24, issue 20, after gait neutrals are chosen by phase): for each
    /// held-out style the family (one weight on every part, upper body only, legs only, per part) is chosen by a
    /// leave-one-style-out on the other six, its weight on those six, by the mean error (by the count of cases beating the
    /// neutral, the nested figures are worse: 12.31 cm, 10 of 14 forward on backward). Forward on backward: held out 12.24
    /// cm, 12 of 14 (neutral 12.64; timing alone, no posture: 12.59, 8 of 14), five folds choosing every part at 0.6; the
    /// procedure on all seven styles: every part at 0.6 (in sample 12.14, 12 of 14; 0.4 gave 12.18, 14 of 14). Backward on
    /// forward: held out 9.13 cm, 12 of 14 (neutral 9.67; timing alone 9.40, 12 of 14), legs only in five folds; on all
    /// seven: the legs at 0.6 (in sample 9.08, 12 of 14). One actor, one dataset, 7 styles: effectively n = 7.</para>
    /// <para>Quarter turns keep the full form (the measure on strafing walks had it beating the neutral in
    /// 86-93 % of styles; the corpus has no strafing takes to re-measure it); left against right uses the forward
    /// style's weights (not measured).</para>
    /// </remarks>
    public static class DirectionRule
    {
        /// <summary>
        /// Weight of the posture-only offset on every body part, on top of the blend weight, for a set from a forward
        /// (or sideways) walk on a target travelling the opposite way: what the nested leave-one-style-out selects (see the
        /// remarks; 0.4 before 2026-12-24).
        /// </summary>
        public const double PostureOnlyWeight = 0.6;

        /// <summary>
        /// Weight of the posture-only offset on the legs for a set from a backward walk on a forward target; its upper
        /// body gets none: what the nested leave-one-style-out selects (see the remarks).
        /// </summary>
        public const double BackwardSourceLegWeight = 0.6;

        /// <summary>What transfers from a set extracted from a <paramref name="style"/> clip to a <paramref name="target"/> travelling as given.</summary>
        public static DirectionTransfer For(TravelDirection style, TravelDirection target) =>
            Opposite(style, target) ? DirectionTransfer.PostureOnly : DirectionTransfer.Full;

        /// <summary>
        /// The weight of the phase-mean offset of a DOF of <paramref name="part"/> under the posture-only transfer from a
        /// <paramref name="style"/> set to a <paramref name="target"/> (1 under the full transfer).
        /// </summary>
        public static double PostureWeight(TravelDirection style, TravelDirection target, BodyPart part)
        {
            if (For(style, target) == DirectionTransfer.Full) return 1;
            if (style == TravelDirection.Backward) return BodyParts.IsLeg(part) ? BackwardSourceLegWeight : 0;
            return PostureOnlyWeight;
        }

        /// <summary>
        /// The sentence a result carries about the direction (e.g. "target walks backward; style from a forward walk:
        /// posture only (60 %)"), or null when everything transfers.
        /// </summary>
        public static string? Note(TravelDirection style, TravelDirection target)
        {
            if (For(style, target) == DirectionTransfer.Full) return null;
            string what = style == TravelDirection.Backward ? $"the legs' posture only ({BackwardSourceLegWeight * 100:0} %)" : $"posture only ({PostureOnlyWeight * 100:0} %)";
            return $"target walks {TravelDirections.Name(target)}; style from a {TravelDirections.Name(style)} walk: {what}";
        }

        /// <summary>
        /// <paramref name="set"/>'s cycle form as applied to a <paramref name="target"/> travelling as given, phase-major
        /// <c>[sample][dof]</c> (see <see cref="Offsets(CycleForm, DirectionTransfer, double, double[])"/>), each DOF's
        /// posture-only weight from its body part (<see cref="BodyParts.OfDof"/>).
        /// </summary>
        /// <exception cref="ArgumentException">The set has no cycle form.</exception>
        public static double[][] Offsets(SecondaryFeatureSet set, TravelDirection target, double movementScale = 1)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (set.Cycle == null) throw new ArgumentException("The SF set has no cycle form.", nameof(set));
            DirectionTransfer transfer = For(set.Source.Travel, target);
            var weights = new double[set.DofCount];
            for (int d = 0; d < weights.Length; d++) weights[d] = PostureWeight(set.Source.Travel, target, BodyParts.OfDof(set.Dofs[d].Name));
            return Offsets(set.Cycle, transfer, movementScale, transfer == DirectionTransfer.PostureOnly ? weights : null);
        }

        /// <summary>
        /// The cycle form as applied under <paramref name="transfer"/>, phase-major <c>[sample][dof]</c>: posture plus
        /// <paramref name="movementScale"/> times movement (Full), or that sum's mean over the phase times
        /// <paramref name="postureWeights"/> (per DOF; null: <see cref="PostureOnlyWeight"/> on every DOF) in every sample (PostureOnly).
        /// </summary>
        /// <exception cref="ArgumentException">The weights do not match the cycle's DOFs.</exception>
        public static double[][] Offsets(CycleForm cycle, DirectionTransfer transfer, double movementScale = 1, double[]? postureWeights = null)
        {
            if (cycle == null) throw new ArgumentNullException(nameof(cycle));
            int n = cycle.Samples, dofs = n > 0 ? cycle.Posture[0].Length : 0;
            if (postureWeights != null && n > 0 && postureWeights.Length != dofs)
                throw new ArgumentException($"{postureWeights.Length} posture weights for {dofs} DOFs.", nameof(postureWeights));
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
                for (int d = 0; d < dofs; d++) result[k][d] = (postureWeights?[d] ?? PostureOnlyWeight) * mean[d];
            return result;
        }

        /// <summary>The direction opposite to <paramref name="direction"/> (<see cref="TravelDirection.InPlace"/> is its own).</summary>
        public static TravelDirection OppositeOf(TravelDirection direction) => direction switch
        {
            TravelDirection.Forward => TravelDirection.Backward,
            TravelDirection.Backward => TravelDirection.Forward,
            TravelDirection.Left => TravelDirection.Right,
            TravelDirection.Right => TravelDirection.Left,
            _ => direction,
        };

        static bool Opposite(TravelDirection a, TravelDirection b) =>
            (a == TravelDirection.Forward && b == TravelDirection.Backward) || (a == TravelDirection.Backward && b == TravelDirection.Forward)
            || (a == TravelDirection.Left && b == TravelDirection.Right) || (a == TravelDirection.Right && b == TravelDirection.Left);
    }
}

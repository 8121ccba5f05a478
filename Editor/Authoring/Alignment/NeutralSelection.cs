#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Alignment
{
    /// <summary>Picks the neutral that best corresponds to a stylistic input (the paper's correspondence step).</summary>
    public static class NeutralSelection
    {
        /// <summary>
        /// Warps each neutral onto <paramref name="input"/> by CoTW with the input's weights (the paper uses one weight
        /// set for warping and similarity) and scores it with G.
        /// </summary>
        /// <exception cref="ArgumentException">No neutrals, or a neutral's DOF names or frame rate differ from the input's (the message names the neutral and the mismatch), or a fixed CoTW configuration is infeasible.</exception>
        public static NeutralSelectionResult Select(DofMatrix input, IReadOnlyList<DofMatrix> neutrals, CotwOptions? options = null)
        {
            if (input == null) throw new ArgumentNullException(nameof(input));
            if (neutrals == null) throw new ArgumentNullException(nameof(neutrals));
            if (neutrals.Count == 0) throw new ArgumentException("At least one neutral is needed.", nameof(neutrals));
            for (int i = 0; i < neutrals.Count; i++) CheckCompatible(input, neutrals[i], i);

            var alignments = new CotwResult[neutrals.Count];
            int best = 0;
            for (int i = 0; i < alignments.Length; i++)
            {
                alignments[i] = Cotw.Align(input.Signals, neutrals[i].Signals, input.Weights, input.FrameRate, options);
                if (alignments[i].Score > alignments[best].Score) best = i;
            }
            return new NeutralSelectionResult(alignments, best);
        }

        static void CheckCompatible(DofMatrix input, DofMatrix neutral, int index)
        {
            if (neutral == null) throw new ArgumentException($"Neutral {index} is null.", "neutrals");
            if (Math.Abs(neutral.FrameRate - input.FrameRate) > 1e-9 * input.FrameRate)
                throw new ArgumentException($"Neutral {index} is at {neutral.FrameRate} Hz, the input at {input.FrameRate} Hz.", "neutrals");
            if (neutral.DofCount != input.DofCount)
                throw new ArgumentException($"Neutral {index} has {neutral.DofCount} DOFs, the input {input.DofCount}.", "neutrals");
            for (int d = 0; d < input.DofCount; d++)
                if (!string.Equals(input.Names[d], neutral.Names[d], StringComparison.Ordinal))
                    throw new ArgumentException($"Neutral {index}'s DOF {d} is '{neutral.Names[d]}', the input's is '{input.Names[d]}'.", "neutrals");
        }
    }
}

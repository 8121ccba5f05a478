using System.Collections.Generic;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>Every candidate neutral's alignment onto the input and the best one.</summary>
    public sealed class NeutralSelectionResult
    {
        internal NeutralSelectionResult(CotwResult[] alignments, int bestIndex, bool screened)
        {
            Screened = screened;
            Alignments = alignments;
            BestIndex = bestIndex;
            var scores = new double[alignments.Length];
            for (int i = 0; i < scores.Length; i++) scores[i] = alignments[i].Score;
            Scores = scores;
        }

        /// <summary>Index of the neutral with the highest score G (ties: the lowest index).</summary>
        public int BestIndex { get; }

        /// <summary>Score G (Eq. 3) of each neutral after CoTW, in the order given.</summary>
        public IReadOnlyList<double> Scores { get; }

        /// <summary>Each neutral's CoTW alignment onto the input, in the order given.</summary>
        public IReadOnlyList<CotwResult> Alignments { get; }

        /// <summary>
        /// Whether candidates were screened with one fixed configuration (<see cref="NeutralSearch.Screened"/> where there
        /// was a choice): then only the best one's alignment is its grid maximum.
        /// </summary>
        public bool Screened { get; }

        /// <summary>The best neutral's alignment (its <see cref="CotwResult.Warped"/> is N~).</summary>
        public CotwResult Best => Alignments[BestIndex];
    }
}

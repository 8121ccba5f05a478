#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// Eq. 3's correspondence step: picks the neutral that best corresponds to a stylistic input, by the score G of
    /// each neutral after CoTW. The extraction (<c>FeatureExtractor</c>) selects its neutral here unless the style and every
    /// candidate are gaits: then it scores G after the gait-phase alignment its features use.
    /// </summary>
    public static class NeutralSelection
    {
        /// <summary>
        /// Warps each neutral onto <paramref name="input"/> by CoTW with the input's weights (the paper uses one weight
        /// set for warping and similarity) and scores it with G; every candidate gets the whole grid of <paramref name="options"/>.
        /// </summary>
        /// <exception cref="ArgumentException">No neutrals, or a neutral's DOF names or frame rate differ from the input's (the message names the neutral and the mismatch), or a fixed CoTW configuration is infeasible.</exception>
        public static NeutralSelectionResult Select(DofMatrix input, IReadOnlyList<DofMatrix> neutrals, CotwOptions? options = null) =>
            Select(input, neutrals, options, NeutralSearch.Exhaustive);

        /// <summary>
        /// As <see cref="Select(DofMatrix, IReadOnlyList{DofMatrix}, CotwOptions?)"/>, with <paramref name="search"/> saying
        /// how the CoTW grid is spent. <see cref="NeutralSearch.Screened"/> applies only where there is a choice (more
        /// than one neutral, and a segment length or slack left to search): each candidate is warped with
        /// <see cref="ScreeningOptions"/> (the whole grid where that does not fit a very short clip), and the winner is then
        /// aligned over the whole grid, keeping the better of its two alignments, so its score can only rise. The other
        /// candidates keep their screening alignments and scores.
        /// </summary>
        /// <exception cref="ArgumentException">As <see cref="Select(DofMatrix, IReadOnlyList{DofMatrix}, CotwOptions?)"/>.</exception>
        public static NeutralSelectionResult Select(DofMatrix input, IReadOnlyList<DofMatrix> neutrals, CotwOptions? options, NeutralSearch search)
        {
            if (input == null) throw new ArgumentNullException(nameof(input));
            if (neutrals == null) throw new ArgumentNullException(nameof(neutrals));
            if (neutrals.Count == 0) throw new ArgumentException("At least one neutral is needed.", nameof(neutrals));
            for (int i = 0; i < neutrals.Count; i++) CheckCompatible(input, neutrals[i], i);
            options ??= new CotwOptions();

            bool screened = search == NeutralSearch.Screened && !options.IsFixed && neutrals.Count > 1;
            CotwOptions screening = ScreeningOptions(input.FrameRate, options);
            var alignments = new CotwResult[neutrals.Count];
            // The input's side of every alignment is the same: prepared once; the winner's pair is reused to refine.
            Cotw.Validate(input.Signals, neutrals[0].Signals, input.Weights, input.FrameRate); // before the input is read
            var reference = new CotwReference(input.Signals, input.Weights);
            var problems = new CotwProblem[neutrals.Count];
            int best = 0;
            for (int i = 0; i < alignments.Length; i++)
            {
                CotwOptions used = screened && Cotw.IsFeasible(input.FrameCount, neutrals[i].FrameCount, input.FrameRate, screening) ? screening : options;
                problems[i] = Cotw.Prepare(reference, neutrals[i].Signals, input.FrameRate, options.Kernel);
                alignments[i] = Cotw.Align(problems[i], input.FrameRate, used);
                if (alignments[i].Score > alignments[best].Score) best = i;
            }
            if (screened)
            {
                CotwResult refined = Cotw.Align(problems[best], input.FrameRate, options);
                if (refined.Score >= alignments[best].Score) alignments[best] = refined;
            }
            return new NeutralSelectionResult(alignments, best, screened);
        }

        /// <summary>
        /// The fixed CoTW configuration candidates are screened with: 20 frames at 30 Hz (0.67 s) and slack 3, scaled to
        /// <paramref name="frameRate"/>, with the slack mode and kernel of <paramref name="searched"/>.
        /// </summary>
        public static CotwOptions ScreeningOptions(double frameRate, CotwOptions searched)
        {
            if (searched == null) throw new ArgumentNullException(nameof(searched));
            double scale = frameRate / 30.0;
            return new CotwOptions
            {
                SegmentLengthFrames = Math.Max(8, (int)Math.Round(20 * scale)), SlackFrames = Math.Max(1, (int)Math.Round(3 * scale)),
                SlackMode = searched.SlackMode, Kernel = searched.Kernel,
            };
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

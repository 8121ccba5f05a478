#nullable enable
using System;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// Correlation optimised warping (Nielsen, Carstensen and Smedsgaard 1998) of a multi-DOF sample onto a reference
    /// with per-DOF weights: the neutral N is warped onto the input Y, so the result has Y's length.
    /// </summary>
    /// <remarks>
    /// Both clips are cut into the same number of segments, each at its own nominal length (reference boundaries
    /// round(i (m_ref - 1) / N), nominal sample boundaries likewise); the end points stay fixed. Each interior sample
    /// segment may change its nominal length by up to slack frames (COW's slack); each interior sample boundary may move
    /// up to slack frames from its nominal position (<see cref="CotwSlackMode.PerBoundary"/>, default) or up to the sum
    /// of the shifts, min(i, N - i) x slack (<see cref="CotwSlackMode.Cumulative"/>, Nielsen's form). Dynamic programming maximises the sum over segments of the weighted
    /// correlation (Eq. 3 form, weights normalised) between the reference segment and the sample segment linearly
    /// interpolated onto it. Configurations with a segment shorter than slack + 4 frames are infeasible.
    /// <para>
    /// Speed: above 45 Hz the programme first runs on a search grid of q = round(frameRate / 30) frames (boundaries
    /// at multiples of q from nominal, correlations over every q-th reference frame), then again at the full rate
    /// with each boundary free within q - 1 frames of the coarse solution (and the same constraints). Every
    /// configuration of a search is solved this way and scored by G over the whole length, so a searched result
    /// scores at least as high as any fixed configuration of its grid.
    /// </para>
    /// </remarks>
    public static class Cotw
    {
        /// <summary>Warps <paramref name="sample"/> onto <paramref name="reference"/> using the reference's weights and rate.</summary>
        /// <exception cref="ArgumentException">DOF counts or frame rates differ, or a clip has fewer than 2 frames, or a fixed configuration is infeasible.</exception>
        public static CotwResult Align(DofMatrix reference, DofMatrix sample, CotwOptions? options = null)
        {
            if (reference == null) throw new ArgumentNullException(nameof(reference));
            if (sample == null) throw new ArgumentNullException(nameof(sample));
            if (Math.Abs(reference.FrameRate - sample.FrameRate) > 1e-9 * reference.FrameRate)
                throw new ArgumentException($"Frame rates differ: reference {reference.FrameRate} Hz, sample {sample.FrameRate} Hz.", nameof(sample));
            return Align(reference.Signals, sample.Signals, reference.Weights, reference.FrameRate, options);
        }

        /// <summary>
        /// Warps <paramref name="sample"/> (DOF-major, m_sample frames) onto <paramref name="reference"/> (DOF-major,
        /// m_ref frames). DOFs of weight 0 do not influence the warp but are warped too. With no positive weight the
        /// warp is uniform and the score 0. When a searched grid has no feasible configuration (very short clips) the
        /// result is a single segment, i.e. a uniform time warp, with slack 0.
        /// </summary>
        /// <param name="reference">The input Y, <c>[dof][frame]</c>.</param>
        /// <param name="sample">The neutral N, same DOFs.</param>
        /// <param name="weights">Per-DOF weights u, finite and non-negative.</param>
        /// <param name="frameRate">Rate of both signals, Hz: scales the search grid and sets the coarse search step.</param>
        /// <param name="options">Segment length and slack, frames; null values are searched (see <see cref="CotwOptions"/>).</param>
        /// <exception cref="ArgumentException">Shapes differ, a clip has fewer than 2 frames, a weight is negative, or a fixed configuration is infeasible.</exception>
        public static CotwResult Align(double[][] reference, double[][] sample, double[] weights, double frameRate, CotwOptions? options = null)
        {
            Validate(reference, sample, weights, frameRate);
            options ??= new CotwOptions();
            return Align(new CotwProblem(reference, sample, weights, options.Kernel == CotwKernelPath.Scalar), frameRate, options);
        }

        /// <summary>
        /// <paramref name="sample"/> prepared for warping onto <paramref name="reference"/> (prepared once for several
        /// samples), after the checks of <see cref="Align(double[][], double[][], double[], double, CotwOptions?)"/>.
        /// </summary>
        /// <exception cref="ArgumentException">As <see cref="Align(double[][], double[][], double[], double, CotwOptions?)"/>.</exception>
        internal static CotwProblem Prepare(CotwReference reference, double[][] sample, double frameRate, CotwKernelPath kernel)
        {
            Validate(reference.Signals, sample, reference.Weights, frameRate);
            return new CotwProblem(reference, sample, kernel == CotwKernelPath.Scalar);
        }

        /// <summary>The search of <see cref="Align(double[][], double[][], double[], double, CotwOptions?)"/> on a prepared pair.</summary>
        internal static CotwResult Align(CotwProblem problem, double frameRate, CotwOptions options)
        {
            int[] lengths = options.SegmentLengths(frameRate), slacks = options.Slacks(frameRate);
            int q = Math.Max(1, (int)Math.Round(frameRate / 30, MidpointRounding.AwayFromZero));
            int mR = problem.ReferenceFrames, mS = problem.SampleFrames;

            var search = new CotwSearch(problem, q);
            CotwSegmentation? bestSeg = null;
            int[]? bestBoundaries = null;
            double bestScore = double.NegativeInfinity;
            int bestLength = 0, bestSlack = 0, lastCount = -1;
            foreach (int length in lengths)
            {
                int count = CotwSegmentation.CountFor(mR, length);
                if (count == lastCount) continue; // the same segmentation as the previous length: already searched
                lastCount = count;
                var seg = new CotwSegmentation(mR, mS, count, options.SlackMode);
                int maxSlack = -1;
                foreach (int slack in slacks)
                    if (seg.Allows(slack)) maxSlack = Math.Max(maxSlack, slack);
                if (maxSlack < 0) continue;
                search.Prepare(seg, maxSlack);
                foreach (int slack in slacks)
                {
                    if (!seg.Allows(slack)) continue;
                    int[] boundaries = search.Solve(slack);
                    double score = problem.Score(seg.Reference, boundaries);
                    if (bestSeg == null || score > bestScore)
                    {
                        bestScore = score;
                        bestSeg = seg;
                        bestBoundaries = boundaries;
                        // One segment is a uniform warp whatever the slack: report it as such.
                        bestLength = count == 1 ? mR - 1 : length;
                        bestSlack = count == 1 ? 0 : slack;
                    }
                }
            }

            if (bestSeg == null)
            {
                if (options.IsFixed)
                    throw new ArgumentException(
                        $"CoTW with {options.SegmentLengthFrames}-frame segments and slack {options.SlackFrames} is infeasible for clips of {mR} and {mS} frames: every segment needs at least slack + 4 frames.",
                        nameof(options));
                var single = new CotwSegmentation(mR, mS, 1);
                return problem.Result(single.Reference, single.Nominal, mR - 1, 0);
            }
            return problem.Result(bestSeg.Reference, bestBoundaries!, bestLength, bestSlack);
        }

        /// <summary>
        /// Whether the fixed configuration <paramref name="fixedOptions"/> fits clips of <paramref name="referenceFrames"/>
        /// and <paramref name="sampleFrames"/> frames (every segment at least slack + 4 frames), i.e. whether
        /// <see cref="Align(double[][], double[][], double[], double, CotwOptions?)"/> accepts it rather than throwing.
        /// </summary>
        internal static bool IsFeasible(int referenceFrames, int sampleFrames, double frameRate, CotwOptions fixedOptions)
        {
            if (!fixedOptions.IsFixed) throw new ArgumentException("Only a fixed configuration has a feasibility to check.", nameof(fixedOptions));
            int count = CotwSegmentation.CountFor(referenceFrames, fixedOptions.SegmentLengths(frameRate)[0]);
            return new CotwSegmentation(referenceFrames, sampleFrames, count, fixedOptions.SlackMode).Allows(fixedOptions.Slacks(frameRate)[0]);
        }

        internal static void Validate(double[][] reference, double[][] sample, double[] weights, double frameRate)
        {
            if (reference == null) throw new ArgumentNullException(nameof(reference));
            if (sample == null) throw new ArgumentNullException(nameof(sample));
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            if (!(frameRate > 0) || double.IsInfinity(frameRate))
                throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "Frame rate must be positive and finite.");
            if (reference.Length == 0 || reference.Length != sample.Length || weights.Length != reference.Length)
                throw new ArgumentException($"DOF counts differ or are 0: reference {reference.Length}, sample {sample.Length}, weights {weights.Length}.", nameof(sample));
            CheckLengths(reference, nameof(reference));
            CheckLengths(sample, nameof(sample));
            for (int d = 0; d < weights.Length; d++)
                if (!(weights[d] >= 0) || double.IsInfinity(weights[d]))
                    throw new ArgumentException($"Weight {d} is {weights[d]}; weights must be finite and non-negative.", nameof(weights));
        }

        static void CheckLengths(double[][] signals, string name)
        {
            int m = signals[0]?.Length ?? 0;
            if (m < 2) throw new ArgumentException($"The {name} needs at least 2 frames, has {m}.", name);
            for (int d = 1; d < signals.Length; d++)
                if (signals[d] == null || signals[d].Length != m)
                    throw new ArgumentException($"The {name}'s DOF {d} has {signals[d]?.Length ?? 0} frames, DOF 0 has {m}.", name);
            for (int d = 0; d < signals.Length; d++)
                foreach (double v in signals[d])
                    if (double.IsNaN(v) || double.IsInfinity(v))
                        throw new ArgumentException($"The {name}'s DOF {d} has a value that is not finite.", name);
        }
    }
}

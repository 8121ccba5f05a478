using System;
using MotionStyle.Authoring.Features;
using MotionStyle.Authoring.Signal;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// One reference / sample pair prepared for CoTW: the weighted DOFs, their normalised weights, and the sample in a
    /// frame-major, mean-removed copy padded to <see cref="CotwKernel.Lanes"/> DOFs, so the kernel reads one frame of
    /// every DOF contiguously. DOFs of weight 0 are left out here and so cannot influence the path.
    /// </summary>
    internal sealed class CotwProblem
    {
        readonly double[] _path, _fraction, _centredReference, _referenceScale;
        readonly int[] _index;

        public CotwProblem(double[][] reference, double[][] sample, double[] weights, bool scalarKernel = false)
        {
            ScalarKernel = scalarKernel;
            Reference = reference;
            Sample = sample;
            Weights = weights;
            ReferenceFrames = reference[0].Length;
            SampleFrames = sample[0].Length;

            int active = 0;
            double total = 0;
            foreach (double w in weights)
                if (w > 0) { active++; total += w; }
            Active = new int[active];
            for (int d = 0, k = 0; d < weights.Length; d++)
                if (weights[d] > 0) Active[k++] = d;
            int lanes = CotwKernel.Lanes;
            Padded = Math.Max(lanes, (active + lanes - 1) / lanes * lanes);
            NormalisedWeight = new double[Padded];
            for (int k = 0; k < active; k++) NormalisedWeight[k] = weights[Active[k]] / total;

            // Removing each DOF's mean keeps the single-pass variances free of cancellation for signals far from
            // zero (root height in cm, say).
            SampleFrameMajor = FrameMajorCentred(sample, Active, Padded, out _);
            _centredReference = FrameMajorCentred(reference, Active, Padded, out double[] syy);
            _referenceScale = new double[Padded];
            for (int k = 0; k < active; k++)
                _referenceScale[k] = syy[k] > Correlation.ConstantVariance * ReferenceFrames ? NormalisedWeight[k] / Math.Sqrt(syy[k]) : 0;
            _path = new double[ReferenceFrames];
            _index = new int[ReferenceFrames];
            _fraction = new double[ReferenceFrames];
        }

        /// <summary>Use the scalar kernel even where SIMD is accelerated.</summary>
        public bool ScalarKernel { get; }
        public double[][] Reference { get; }
        public double[][] Sample { get; }
        public double[] Weights { get; }
        public int ReferenceFrames { get; }
        public int SampleFrames { get; }
        /// <summary>Indices of the DOFs with positive weight.</summary>
        public int[] Active { get; }
        /// <summary>Active DOF count rounded up to a multiple of <see cref="CotwKernel.Lanes"/>: the frame-major stride.</summary>
        public int Padded { get; }
        /// <summary>Weights of the active DOFs divided by their sum (zeros in the padding).</summary>
        public double[] NormalisedWeight { get; }
        /// <summary><c>[frame * Padded + activeDof]</c>, each DOF's mean removed.</summary>
        public double[] SampleFrameMajor { get; }

        /// <summary>
        /// G over the whole length for a set of sample boundaries, by the kernel (equal to
        /// <see cref="Similarity.Weighted(double[][], double[][], double[])"/> of the warped sample up to rounding).
        /// </summary>
        public double Score(int[] referenceBoundaries, int[] sampleBoundaries)
        {
            FillPath(referenceBoundaries, sampleBoundaries, _path);
            int last = SampleFrames - 1;
            for (int r = 0; r < ReferenceFrames; r++)
            {
                double p = _path[r];
                int j = Math.Min((int)p, last - 1);
                _index[r] = j * Padded;
                _fraction[r] = p - j;
            }
            double g = CotwKernel.WeightedCorrelation(SampleFrameMajor, Padded, _index, _fraction, ReferenceFrames,
                _centredReference, 0, _referenceScale, 0, ScalarKernel);
            return Math.Max(-1, Math.Min(1, g));
        }

        /// <summary>The full result for chosen boundaries: path, every DOF warped, and G computed from them.</summary>
        public CotwResult Result(int[] referenceBoundaries, int[] sampleBoundaries, int segmentLength, int slack)
        {
            var path = new double[ReferenceFrames];
            FillPath(referenceBoundaries, sampleBoundaries, path);
            var warped = new double[Sample.Length][];
            for (int d = 0; d < warped.Length; d++)
            {
                warped[d] = new double[ReferenceFrames];
                LinearInterpolation.AtFrames(Sample[d], path, warped[d]);
            }
            double score = Similarity.Weighted(Reference, warped, Weights);
            return new CotwResult(warped, path, (int[])referenceBoundaries.Clone(), (int[])sampleBoundaries.Clone(), score, segmentLength, slack);
        }

        /// <summary>Linear within each segment; the products are exact integers, so segment ends land exactly on boundaries.</summary>
        static void FillPath(int[] reference, int[] sample, double[] path)
        {
            for (int i = 1; i < reference.Length; i++)
            {
                int r0 = reference[i - 1], r1 = reference[i], x0 = sample[i - 1], span = sample[i] - x0, len = r1 - r0;
                for (int r = r0; r <= r1; r++) path[r] = x0 + (double)(r - r0) * span / len;
            }
        }

        /// <summary>The active DOFs minus their means, frame-major with the given stride; also each DOF's sum of squares.</summary>
        static double[] FrameMajorCentred(double[][] signals, int[] active, int stride, out double[] sumSquares)
        {
            int frames = signals[0].Length;
            var mean = new double[active.Length];
            for (int k = 0; k < active.Length; k++)
            {
                double[] x = signals[active[k]];
                double m = 0;
                for (int f = 0; f < frames; f++) m += x[f];
                mean[k] = m / frames;
            }
            var target = new double[frames * stride];
            sumSquares = new double[active.Length];
            // Frame-outer so the writes are sequential; each source is still read in order.
            for (int f = 0; f < frames; f++)
            {
                int o = f * stride;
                for (int k = 0; k < active.Length; k++)
                {
                    double v = signals[active[k]][f] - mean[k];
                    target[o + k] = v;
                    sumSquares[k] += v * v;
                }
            }
            return target;
        }
    }
}

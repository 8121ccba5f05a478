using System;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// One reference / sample pair prepared for CoTW: the reference's side (<see cref="CotwReference"/>, shareable by
    /// several samples) and the sample in a frame-major, mean-removed copy padded to <see cref="CotwKernel.Lanes"/> DOFs,
    /// so the kernel reads one frame of every DOF contiguously.
    /// </summary>
    internal sealed class CotwProblem
    {
        readonly double[] _path, _fraction;
        readonly int[] _index;
        readonly CotwReference _reference;

        public CotwProblem(double[][] reference, double[][] sample, double[] weights, bool scalarKernel = false)
            : this(new CotwReference(reference, weights), sample, scalarKernel)
        {
        }

        public CotwProblem(CotwReference reference, double[][] sample, bool scalarKernel = false)
        {
            _reference = reference;
            ScalarKernel = scalarKernel;
            Sample = sample;
            SampleFrames = sample[0].Length;
            SampleFrameMajor = CotwReference.FrameMajorCentred(sample, reference.Active, reference.Padded, out _);
            _path = new double[ReferenceFrames];
            _index = new int[ReferenceFrames];
            _fraction = new double[ReferenceFrames];
        }

        /// <summary>Use the scalar kernel even where SIMD is accelerated.</summary>
        public bool ScalarKernel { get; }
        public double[][] Reference => _reference.Signals;
        public double[][] Sample { get; }
        public double[] Weights => _reference.Weights;
        public int ReferenceFrames => _reference.Frames;
        public int SampleFrames { get; }
        /// <summary>Indices of the DOFs with positive weight.</summary>
        public int[] Active => _reference.Active;
        /// <summary>Active DOF count rounded up to a multiple of <see cref="CotwKernel.Lanes"/>: the frame-major stride.</summary>
        public int Padded => _reference.Padded;
        /// <summary>Weights of the active DOFs divided by their sum (zeros in the padding).</summary>
        public double[] NormalisedWeight => _reference.NormalisedWeight;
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
                _reference.Centred, 0, _reference.Scale, 0, ScalarKernel);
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
    }
}

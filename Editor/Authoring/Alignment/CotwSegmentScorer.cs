#nullable enable
using System;
using MotionStyle.Authoring.Numerics;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// Scores one sample segment against one reference segment: the weighted correlation (Eq. 3 form, normalised
    /// weights) between the reference frames of the segment and the sample segment linearly interpolated onto them.
    /// With a frame step q &gt; 1 only every q-th reference frame is used (the coarse search). The reference side
    /// (centred values, weight / sqrt(S_yy)) is precomputed per segment by <see cref="Prepare"/>, which reuses the
    /// buffers, so scoring allocates nothing.
    /// </summary>
    internal sealed class CotwSegmentScorer
    {
        readonly CotwProblem _p;
        CotwSegmentation? _seg;
        int _step;
        int[] _count = Array.Empty<int>(), _offset = Array.Empty<int>();
        double[] _centred = Array.Empty<double>();   // per segment, frame-major: reference minus its segment mean
        double[] _scale = Array.Empty<double>();     // per segment and DOF: normalised weight / sqrt(S_yy), 0 if constant
        int[] _index = Array.Empty<int>();           // scratch: frame-major sample offset of each point's left neighbour
        double[] _fraction = Array.Empty<double>();  // scratch: interpolation fraction of each point

        public CotwSegmentScorer(CotwProblem problem) => _p = problem;

        public void Prepare(CotwSegmentation segmentation, int frameStep)
        {
            _seg = segmentation;
            _step = frameStep;
            int n = segmentation.SegmentCount, dp = _p.Padded;
            _count = Grow(_count, n);
            _offset = Grow(_offset, n);
            int total = 0, max = 0;
            for (int i = 0; i < n; i++)
            {
                int len = segmentation.Reference[i + 1] - segmentation.Reference[i];
                _count[i] = len / frameStep + 1;
                _offset[i] = total;
                total += _count[i] * dp;
                max = Math.Max(max, _count[i]);
            }
            _centred = Grow(_centred, total);
            _scale = Grow(_scale, n * dp);
            Array.Clear(_scale, 0, n * dp);
            _index = Grow(_index, max);
            _fraction = Grow(_fraction, max);

            for (int i = 0; i < n; i++)
            {
                int r0 = segmentation.Reference[i], count = _count[i], o = _offset[i];
                Array.Clear(_centred, o, count * dp);
                for (int k = 0; k < _p.Active.Length; k++)
                {
                    double[] y = _p.Reference[_p.Active[k]];
                    double mean = 0;
                    for (int t = 0; t < count; t++) mean += y[r0 + t * frameStep];
                    mean /= count;
                    double syy = 0;
                    for (int t = 0; t < count; t++)
                    {
                        double v = y[r0 + t * frameStep] - mean;
                        _centred[o + t * dp + k] = v;
                        syy += v * v;
                    }
                    // As Correlation.Pearson: a constant segment correlates 0.
                    _scale[i * dp + k] = syy > Correlation.ConstantVariance * count ? _p.NormalisedWeight[k] / Math.Sqrt(syy) : 0;
                }
            }
        }

        /// <summary>Weighted correlation of reference segment <paramref name="segment"/> with sample frames x0..x1 (x1 &gt; x0).</summary>
        public double Score(int segment, int x0, int x1)
        {
            CotwSegmentation seg = _seg!;
            int count = _count[segment], len = seg.Reference[segment + 1] - seg.Reference[segment];
            int span = x1 - x0, dp = _p.Padded;
            double ratio = (double)span / len;
            for (int t = 0; t < count; t++)
            {
                double rel = t * _step * ratio;
                int j = (int)rel;
                if (j >= span) j = span - 1;
                _index[t] = (x0 + j) * dp;
                _fraction[t] = rel - j;
            }
            return CotwKernel.WeightedCorrelation(_p.SampleFrameMajor, dp, _index, _fraction, count,
                _centred, _offset[segment], _scale, segment * dp, _p.ScalarKernel);
        }

        static T[] Grow<T>(T[] a, int n) => a.Length >= n ? a : new T[Math.Max(n, a.Length * 3 / 2)];
    }
}

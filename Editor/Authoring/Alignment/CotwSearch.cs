#nullable enable
using System;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// The CoTW programme for one segmentation at a time and every slack of a search. The coarse table (boundaries at
    /// multiples of q frames from nominal, correlations over every q-th reference frame) is built once per segmentation
    /// for the largest feasible slack, since smaller slacks only use its inner part; the full-rate refinement caches
    /// pair scores, since the slacks' coarse solutions share most of their pairs. Buffers are reused across
    /// segmentations.
    /// </summary>
    internal sealed class CotwSearch
    {
        readonly CotwProblem _problem;
        readonly int _q;
        readonly CotwSegmentScorer _coarseScorer, _fineScorer;
        CotwSegmentation? _seg;
        CotwTable? _coarse, _fine;
        // [segment][x0 - (nominal - maxWindow)][(x1 - x0) - (nominal length - maxSlack)]; NaN = not yet. Banded in the
        // length change, so cumulative slack's wide boundary windows cost memory linear in the window, not quadratic.
        double[] _fineCache = Array.Empty<double>();
        int _startSide, _lengthSide, _maxSlack, _maxWindow;
        int[] _coarseBoundaries = Array.Empty<int>();

        public CotwSearch(CotwProblem problem, int q)
        {
            _problem = problem;
            _q = q;
            _coarseScorer = new CotwSegmentScorer(problem);
            _fineScorer = new CotwSegmentScorer(problem);
        }

        /// <summary>Scores the coarse table of <paramref name="seg"/> for slacks up to <paramref name="maxSlack"/> (which it must allow).</summary>
        public void Prepare(CotwSegmentation seg, int maxSlack)
        {
            _seg = seg;
            _maxSlack = maxSlack;
            int n = seg.SegmentCount;
            if (_coarseBoundaries.Length != n + 1) _coarseBoundaries = new int[n + 1];
            if (n == 1) return;

            _maxWindow = seg.MaxWindow(maxSlack);
            int reach = _maxWindow / _q;
            _coarse = Table(_coarse, n, 2 * reach + 1);
            _coarse.ResetPositions(_problem.SampleFrames);
            for (int i = 1; i < n; i++)
            {
                int window = seg.Window(i, maxSlack);
                for (int t = -reach; t <= reach; t++)
                {
                    int x = seg.Nominal[i] + t * _q;
                    _coarse.Positions[i * _coarse.Slots + t + reach] = Math.Abs(t * _q) <= window && x > 0 && x < _problem.SampleFrames - 1 ? x : CotwTable.Invalid;
                }
            }
            _coarseScorer.Prepare(seg, _q);
            _coarse.FillScores(seg, maxSlack, _coarseScorer.Score);

            if (_q > 1)
            {
                _fineScorer.Prepare(seg, 1);
                _fine = Table(_fine, n, 2 * _q - 1);
                _startSide = 2 * _maxWindow + 1;
                _lengthSide = 2 * maxSlack + 1;
                int cells = n * _startSide * _lengthSide;
                if (_fineCache.Length < cells) _fineCache = new double[cells];
                Array.Fill(_fineCache, double.NaN, 0, cells);
            }
        }

        /// <summary>The sample boundaries for <paramref name="slack"/> (at most the prepared maximum).</summary>
        public int[] Solve(int slack)
        {
            CotwSegmentation seg = _seg!;
            int n = seg.SegmentCount;
            var boundaries = new int[n + 1];
            if (n == 1)
            {
                Array.Copy(seg.Nominal, boundaries, n + 1);
                return boundaries;
            }
            if (!_coarse!.Solve(seg, slack, _coarseBoundaries))
                Array.Copy(seg.Nominal, _coarseBoundaries, n + 1); // not reached: the nominal path is always feasible
            if (_q == 1)
            {
                Array.Copy(_coarseBoundaries, boundaries, n + 1);
                return boundaries;
            }

            // Refine at the full rate within q - 1 frames of the coarse solution, which itself stays feasible.
            CotwTable fine = _fine!;
            fine.ResetPositions(_problem.SampleFrames);
            int k = fine.Slots, reach = _q - 1;
            for (int i = 1; i < n; i++)
                for (int t = -reach; t <= reach; t++)
                {
                    int x = _coarseBoundaries[i] + t;
                    fine.Positions[i * k + t + reach] = Math.Abs(x - seg.Nominal[i]) <= seg.Window(i, slack) && x > 0 && x < _problem.SampleFrames - 1 ? x : CotwTable.Invalid;
                }
            fine.FillScores(seg, slack, FineScore);
            if (!fine.Solve(seg, slack, boundaries))
                Array.Copy(_coarseBoundaries, boundaries, n + 1);
            return boundaries;
        }

        double FineScore(int segment, int x0, int x1)
        {
            int lo0 = _seg!.Nominal[segment] - _maxWindow, loLength = _seg.NominalLength(segment) - _maxSlack;
            int cell = (segment * _startSide + (x0 - lo0)) * _lengthSide + (x1 - x0 - loLength);
            double v = _fineCache[cell];
            if (double.IsNaN(v))
            {
                v = _fineScorer.Score(segment, x0, x1);
                _fineCache[cell] = v;
            }
            return v;
        }

        static CotwTable Table(CotwTable? existing, int segments, int slots) =>
            existing != null && existing.SegmentCount == segments && existing.Slots == slots ? existing : new CotwTable(segments, slots);
    }
}

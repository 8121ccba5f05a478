using System;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// Candidate sample positions for every segment boundary (K slots each; the end boundaries use slot 0 only) and the
    /// score of every candidate pair of consecutive boundaries, plus the dynamic programme over them. The arrays are
    /// allocated once per table; solving allocates nothing, so one table serves every slack it was built for.
    /// </summary>
    internal sealed class CotwTable
    {
        public const int Invalid = int.MinValue;

        readonly double[] _best;
        readonly int[] _back;

        public CotwTable(int segmentCount, int slots)
        {
            SegmentCount = segmentCount;
            Slots = slots;
            Positions = new int[(segmentCount + 1) * slots];
            Scores = new double[segmentCount * slots * slots];
            _best = new double[(segmentCount + 1) * slots];
            _back = new int[(segmentCount + 1) * slots];
        }

        public int SegmentCount { get; }
        public int Slots { get; }
        /// <summary><c>[boundary * Slots + slot]</c>: a sample frame, or <see cref="Invalid"/>.</summary>
        public int[] Positions { get; }
        /// <summary><c>[(segment * Slots + slotOfStart) * Slots + slotOfEnd]</c>: the pair's score, or -infinity.</summary>
        public double[] Scores { get; }

        /// <summary>Marks the fixed ends (0 and m_sample - 1) and clears the interior slots.</summary>
        public void ResetPositions(int sampleFrames)
        {
            Array.Fill(Positions, Invalid);
            Positions[0] = 0;
            Positions[SegmentCount * Slots] = sampleFrames - 1;
        }

        /// <summary>Fills every pair's score from <paramref name="score"/> (segment, x0, x1), skipping pairs whose sample segment changes its nominal length by more than <paramref name="maxLengthChange"/>.</summary>
        public void FillScores(CotwSegmentation seg, int maxLengthChange, Func<int, int, int, double> score)
        {
            int k = Slots;
            for (int i = 0; i < SegmentCount; i++)
            {
                int nominal = seg.NominalLength(i);
                for (int a = 0; a < k; a++)
                {
                    int x0 = Positions[i * k + a];
                    for (int b = 0; b < k; b++)
                    {
                        int x1 = Positions[(i + 1) * k + b];
                        double v = double.NegativeInfinity;
                        if (x0 != Invalid && x1 != Invalid && x1 > x0 && Math.Abs(x1 - x0 - nominal) <= maxLengthChange)
                            v = score(i, x0, x1);
                        Scores[(i * k + a) * k + b] = v;
                    }
                }
            }
        }

        /// <summary>
        /// Maximises the sum of segment scores over paths whose interior boundaries lie within their window
        /// (<see cref="CotwSegmentation.Window"/> of <paramref name="slack"/>) of nominal and whose segments change length by at most <paramref name="slack"/>. Ties go to the predecessor
        /// nearer its nominal position, so flat objectives (constant signals) give the uniform warp. Writes the sample
        /// boundaries into <paramref name="boundaries"/>; false if no path is feasible.
        /// </summary>
        public bool Solve(CotwSegmentation seg, int slack, int[] boundaries)
        {
            int k = Slots, n = SegmentCount;
            Array.Fill(_best, double.NegativeInfinity);
            _best[0] = 0;
            for (int i = 0; i < n; i++)
            {
                int nominal = seg.NominalLength(i);
                for (int b = 0; b < k; b++)
                {
                    int x1 = Positions[(i + 1) * k + b];
                    if (x1 == Invalid || Math.Abs(x1 - seg.Nominal[i + 1]) > seg.Window(i + 1, slack)) continue;
                    double best = double.NegativeInfinity;
                    int arg = -1, argShift = int.MaxValue;
                    for (int a = 0; a < k; a++)
                    {
                        double prev = _best[i * k + a];
                        if (double.IsNegativeInfinity(prev)) continue;
                        int x0 = Positions[i * k + a];
                        if (Math.Abs(x1 - x0 - nominal) > slack) continue;
                        double v = prev + Scores[(i * k + a) * k + b];
                        if (double.IsNegativeInfinity(v)) continue;
                        int shift = Math.Abs(x0 - seg.Nominal[i]);
                        if (v > best || (v == best && shift < argShift)) { best = v; arg = a; argShift = shift; }
                    }
                    _best[(i + 1) * k + b] = best;
                    _back[(i + 1) * k + b] = arg;
                }
            }
            if (double.IsNegativeInfinity(_best[n * k])) return false;
            int slot = 0;
            for (int i = n; i >= 0; i--)
            {
                boundaries[i] = Positions[i * k + slot];
                if (i > 0) slot = _back[i * k + slot];
            }
            return true;
        }
    }
}

using System;
using System.Numerics;

namespace MotionStyle.Authoring.Numerics
{
    /// <summary>
    /// One side of <see cref="Correlation.PearsonLanes(ReadOnlySpan{Vector{double}}, CentredLanes, Span{double})"/>:
    /// each lane's deviations from its mean and their sum of squares, by the same operations in the same order as
    /// Pearson's own passes.
    /// </summary>
    internal sealed class CentredLanes
    {
        readonly Vector<double>[] _deviations;

        /// <summary>Centres a copy of <paramref name="y"/>.</summary>
        public CentredLanes(ReadOnlySpan<Vector<double>> y) : this(y.ToArray())
        {
        }

        /// <summary>Centres <paramref name="y"/> in place (it becomes <see cref="Deviations"/>), so no second copy is made.</summary>
        public CentredLanes(Vector<double>[] y)
        {
            int n = y.Length;
            _deviations = y;
            if (n < 2) return; // Pearson is 0 here whatever the deviations
            Vector<double> my = Vector<double>.Zero;
            for (int i = 0; i < n; i++) my += y[i];
            my /= new Vector<double>(n);
            Vector<double> syy = Vector<double>.Zero;
            for (int i = 0; i < n; i++)
            {
                Vector<double> dy = y[i] - my;
                y[i] = dy;
                syy += dy * dy;
            }
            SumSquares = syy;
        }

        /// <summary>Samples per lane.</summary>
        public int Length => _deviations.Length;

        /// <summary>Each sample minus its lane's mean.</summary>
        public ReadOnlySpan<Vector<double>> Deviations => _deviations;

        /// <summary>Sum of the squared deviations, per lane.</summary>
        public Vector<double> SumSquares { get; }
    }
}

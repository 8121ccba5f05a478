using System;
using MotionStyle.Authoring.Numerics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Numerics
{
    public class SimilarityTests
    {
        // Pearson on short exact inputs is a handful of roundings away from the exact value.
        const double Exact = 1e-12;

        static readonly double[] X = { 1, 2, 3, 4, 5 };

        [Test]
        public void PearsonOfAnAffineImageIsOne()
        {
            var y = Array.ConvertAll(X, v => 2 * v + 3);
            Assert.AreEqual(1, Correlation.Pearson(X, y), Exact);
        }

        [Test]
        public void PearsonOfTheNegationIsMinusOne()
        {
            Assert.AreEqual(-1, Correlation.Pearson(X, Array.ConvertAll(X, v => -v)), Exact);
        }

        [Test]
        public void PearsonOfAConstantIsZeroNotNaN()
        {
            double r = Correlation.Pearson(X, new double[] { 7, 7, 7, 7, 7 });
            Assert.That(double.IsNaN(r), Is.False);
            Assert.AreEqual(0, r, 0);
        }

        [Test]
        public void PearsonMatchesAHandComputedExample()
        {
            // dx = -2 -1 0 1 2, dy = -1 -2 1 0 2: S_xy = 8, S_xx = S_yy = 10, so rho = 0.8.
            Assert.AreEqual(0.8, Correlation.Pearson(X, new double[] { 2, 1, 4, 3, 5 }), Exact);
        }

        [Test]
        public void WeightedIsTheWeightedMeanOfCorrelations()
        {
            var a = new[] { X, X, X };
            var b = new[] { Array.ConvertAll(X, v => 2 * v), Array.ConvertAll(X, v => -v), new double[] { 2, 1, 4, 3, 5 } };
            // (2 * 1 + 1 * -1 + 0.5 * 0.8) / 3.5
            Assert.AreEqual(1.4 / 3.5, Similarity.Weighted(a, b, new[] { 2, 1, 0.5 }), Exact);
        }

        [Test]
        public void WeightZeroDofsAreIgnoredAndAZeroWeightSumGivesZero()
        {
            var a = new[] { X, X };
            var b = new[] { X, Array.ConvertAll(X, v => -v) };
            Assert.AreEqual(1, Similarity.Weighted(a, b, new[] { 1.0, 0 }), Exact);
            Assert.AreEqual(0, Similarity.Weighted(a, b, new[] { 0.0, 0 }), 0);
        }

        [Test]
        public void RangeOverloadEqualsTheSlicedSignals()
        {
            var a = new[] { new double[] { 9, 1, 2, 3, 4, 5, -9 } };
            var b = new[] { new double[] { -4, 2, 1, 4, 3, 5, 8 } };
            Assert.AreEqual(0.8, Similarity.Weighted(a, b, new[] { 1.0 }, 1, 5), Exact);
            Assert.Throws<ArgumentOutOfRangeException>(() => Similarity.Weighted(a, b, new[] { 1.0 }, 3, 5));
        }

        [Test]
        public void MismatchedShapesAndNegativeWeightsThrow()
        {
            var a = new[] { X, X };
            Assert.Throws<ArgumentException>(() => Similarity.Weighted(a, new[] { X }, new[] { 1.0, 1 }));
            Assert.Throws<ArgumentException>(() => Similarity.Weighted(a, new[] { X, new double[] { 1, 2 } }, new[] { 1.0, 1 }));
            Assert.Throws<ArgumentException>(() => Similarity.Weighted(a, a, new[] { 1.0, -1 }));
        }
    }
}

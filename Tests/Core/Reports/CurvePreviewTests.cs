using System;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Authoring.Reports;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Reports
{
    public class CurvePreviewTests
    {
        [Test]
        public void ShortSignals_AreKeptWhole()
        {
            PreviewSeries p = CurvePreview.Decimate(new[] { 1.0, 3.0, 2.0 }, 0, 0.5, 16);
            CollectionAssert.AreEqual(new[] { 0.0, 0.5, 1.0 }, p.X);
            CollectionAssert.AreEqual(new[] { 1.0, 3.0, 2.0 }, p.Y);
            Assert.AreEqual(1.0, p.MinY, 0.0);
            Assert.AreEqual(3.0, p.MaxY, 0.0);
        }

        [Test]
        public void LongSignals_KeepEndsAndPeaks_WithinTheBudget()
        {
            var v = new double[10000];
            for (int i = 0; i < v.Length; i++) v[i] = Math.Sin(i * 0.01);
            v[4321] = 7; // a spike
            v[777] = -9;
            PreviewSeries p = CurvePreview.Decimate(v, 0, 1, 100);
            Assert.That(p.Count, Is.LessThanOrEqualTo(100));
            Assert.AreEqual(0.0, p.X[0], 0.0);
            Assert.AreEqual(9999.0, p.X[p.Count - 1], 0.0);
            Assert.AreEqual(7.0, p.MaxY, 0.0);
            Assert.AreEqual(-9.0, p.MinY, 0.0);
            for (int i = 1; i < p.Count; i++) Assert.That(p.X[i], Is.GreaterThan(p.X[i - 1]));
        }

        [Test]
        public void NonFiniteValues_AreSkipped()
        {
            PreviewSeries p = CurvePreview.Decimate(new[] { 1.0, double.NaN, 2.0 }, 0, 1, 16);
            CollectionAssert.AreEqual(new[] { 0.0, 2.0 }, p.X);
        }

        [Test]
        public void Column_ReadsOneDofOfAFrameMajorMatrix()
        {
            double[][] m = { new[] { 1.0, 2.0 }, new[] { 3.0, 4.0 } };
            CollectionAssert.AreEqual(new[] { 2.0, 4.0 }, CurvePreview.Column(m, 1));
            Assert.Throws<ArgumentOutOfRangeException>(() => CurvePreview.Column(m, 2));
        }
    }
}

namespace MotionStyle.Core.Tests.Reports
{
    public class CurveKeysTests
    {
        [Test]
        public void Slopes_OfALine_AreItsSlopeInUnitsPerSecond()
        {
            double[] s = CurveKeys.Slopes(new[] { 0.0, 0.5, 1.0, 1.5 }, 30);
            foreach (double v in s) Assert.AreEqual(15.0, v, 1e-12);
        }

        [Test]
        public void Slopes_AreCentral_InsideAndOneSidedAtTheEnds()
        {
            double[] s = CurveKeys.Slopes(new[] { 0.0, 1.0, 4.0 }, 1);
            CollectionAssert.AreEqual(new[] { 1.0, 2.0, 3.0 }, s);
            CollectionAssert.AreEqual(new[] { 0.0 }, CurveKeys.Slopes(new[] { 7.0 }, 60));
        }
    }
}

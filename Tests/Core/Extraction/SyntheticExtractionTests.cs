using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Tests.Alignment;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>Signals with known answers: Y = UTW(N, 1.25) + offset + 8 Hz wiggle.</summary>
    public class SyntheticExtractionTests
    {
        const double Rate = 60;
        const double Stretch = 1.25;
        const double Offset = 7.0;      // degrees of posture
        const double WiggleHz = 8.0, WiggleAmplitude = 1.5;

        static double Neutral(double t, int dof) =>
            20 * Math.Sin(2 * Math.PI * 0.9 * t + dof) + 6 * Math.Sin(2 * Math.PI * 1.8 * t + 0.5 * dof) + 3 * Math.Cos(2 * Math.PI * 0.35 * t);

        static (DofMatrix style, DofMatrix neutral, double[] wiggle) Build(int dofs = 4, int frames = 480)
        {
            var n = new double[dofs][];
            for (int d = 0; d < dofs; d++)
            {
                n[d] = new double[frames];
                for (int f = 0; f < frames; f++) n[d][f] = Neutral(f / Rate, d);
            }
            var y = new double[dofs][];
            double[] wiggle = Array.Empty<double>();
            for (int d = 0; d < dofs; d++)
            {
                y[d] = SyntheticMotion.Stretched(n[d], Stretch);
                wiggle = new double[y[d].Length];
                for (int f = 0; f < y[d].Length; f++)
                {
                    wiggle[f] = WiggleAmplitude * Math.Sin(2 * Math.PI * WiggleHz * f / Rate);
                    y[d][f] += Offset + wiggle[f];
                }
            }
            string[] names = new string[dofs];
            double[] weights = new double[dofs];
            for (int d = 0; d < dofs; d++) { names[d] = "J" + d + ".rx"; weights[d] = 1; }
            return (new DofMatrix(names, weights, Rate, y), new DofMatrix(names, (double[])weights.Clone(), Rate, n), wiggle);
        }

        static ExtractionResult Extract(CueFit fit)
        {
            var (style, neutral, _) = Build();
            return FeatureExtractor.Extract(style, new[] { neutral }, new ExtractionOptions { CueFit = fit }, "style", new[] { "neutral" });
        }

        [Test]
        public void Temporal_IsTheLengthRatio_ForAUniformlyStretchedNeutral()
        {
            ExtractionResult r = Extract(CueFit.LeastSquares);
            Assert.AreEqual(Stretch, r.Set.Temporal.Ratio, 0.01 * Stretch);
            Assert.AreEqual(TemporalRatio.Length, r.Set.Temporal.RatioSource, "no feet, no cycles: Eq. 14");
        }

        [TestCase(CueFit.LeastSquares)]
        [TestCase(CueFit.Interpolating)]
        public void Posture_RecoversTheOffset(CueFit fit)
        {
            ExtractionResult r = Extract(fit);
            for (int d = 0; d < r.Set.DofCount; d++)
            {
                Assert.AreEqual(Offset, r.Set.Timeline.PostureAverage[d], 0.05 * Offset, $"Eq. 11, DOF {d}");
                double mean = 0;
                foreach (double[] frame in r.Set.Timeline.Posture) mean += frame[d];
                mean /= r.Set.Timeline.Posture.Length;
                Assert.AreEqual(Offset, mean, 0.05 * Offset, $"Eq. 13, DOF {d}");
            }
        }

        [Test]
        public void Movement_IsTheWiggle_WithLeastSquaresCues()
        {
            var (style, neutral, wiggle) = Build();
            ExtractionResult r = FeatureExtractor.Extract(style, new[] { neutral }, new ExtractionOptions { CueFit = CueFit.LeastSquares }, "style", new[] { "neutral" });
            for (int d = 0; d < r.Set.DofCount; d++)
            {
                var movement = new double[r.Set.Source.FrameCount];
                for (int f = 0; f < movement.Length; f++) movement[f] = r.Set.Timeline.Movement[f][d];
                double rho = Correlation.Pearson(movement, wiggle);
                TestContext.WriteLine($"DOF {d}: omega {r.Set.Dofs[d].Omega:F2} Hz, rho(movement, wiggle) = {rho:F3}");
                Assert.Greater(rho, 0.9);
            }
        }

        [Test]
        public void OmegaCurves_AreKeptForEveryDofAndTheSequence()
        {
            ExtractionResult r = Extract(CueFit.LeastSquares);
            Assert.IsNotNull(r.Set.Omega);
            Assert.Greater(r.Set.Omega!.OmegaHz.Length, 10);
            Assert.AreEqual(r.Set.DofCount, r.Set.Omega.J.Length);
            Assert.AreEqual(r.Set.Omega.OmegaHz.Length, r.Set.Omega.JSeq.Length);
            for (int d = 0; d < r.Set.DofCount; d++)
            {
                int k = Array.IndexOf(r.Set.Omega.OmegaHz, r.Set.Dofs[d].Omega);
                foreach (double j in r.Set.Omega.J[d]) Assert.LessOrEqual(j, r.Set.Omega.J[d][k] + 1e-12, "omega is the argmax of J");
            }
        }

        [Test]
        public void ConstantStyle_IsRejectedClearly()
        {
            var (_, neutral, _) = Build();
            var flat = new double[neutral.DofCount][];
            for (int d = 0; d < flat.Length; d++) flat[d] = new double[300];
            var style = new DofMatrix(neutral.Names, new double[neutral.DofCount], Rate, flat);
            var e = Assert.Throws<MotionDataException>(() => FeatureExtractor.Extract(style, new[] { neutral }, null, "flat", new[] { "neutral" }))!;
            Assert.AreEqual("flat", e.Clip);
            StringAssert.Contains("constant", e.Message);
        }

        [Test]
        public void AbsurdOptions_AreRejectedNamingTheSetting()
        {
            var (style, neutral, _) = Build();
            var e = Assert.Throws<ArgumentOutOfRangeException>(() => FeatureExtractor.Extract(style, new[] { neutral }, new ExtractionOptions { OmegaStepHz = -1 }, "s", new[] { "n" }))!;
            Assert.AreEqual("OmegaStepHz", e.ParamName);
            e = Assert.Throws<ArgumentOutOfRangeException>(() => FeatureExtractor.Extract(style, new[] { neutral }, new ExtractionOptions { PostureSmoothing = 2 }, "s", new[] { "n" }))!;
            Assert.AreEqual("PostureSmoothing", e.ParamName);
        }
    }
}

using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// Where omega stops on J(omega): the first strict maximum (tolerance 0, the default) or the paper's "stop increasing
    /// omega as soon as the modelled signal resembles the neutral" (the lowest omega within a tolerance of the maximum).
    /// Which one is the default was measured held out (Documentation~/evaluation.md, "Omega"); these tests pin the rule
    /// and the mechanism that measurement found.
    /// </summary>
    public class OmegaRuleTests
    {
        [Test]
        public void Pick_ZeroTolerance_IsTheFirstStrictMaximum()
        {
            double[] j = { 0.1, 0.5, 0.9, 0.95, 0.951, 0.952, 0.952, 0.9515 };
            Assert.AreEqual(5, OmegaSearch.Pick(j, 0), "the first of two equal maxima");
        }

        [TestCase(0.0015, 4)] // 0.951 is the first within 0.0015 of 0.952
        [TestCase(0.005, 3)]  // 0.95 >= 0.947
        [TestCase(0.1, 2)]    // 0.9 >= 0.852
        [TestCase(0.5, 1)]    // 0.5 >= 0.452
        public void Pick_Tolerance_StopsAtTheLowestOmegaWithinIt(double tolerance, int expected)
        {
            double[] j = { 0.1, 0.5, 0.9, 0.95, 0.951, 0.952, 0.952, 0.9515 };
            Assert.AreEqual(expected, OmegaSearch.Pick(j, tolerance));
        }

        [Test]
        public void Pick_NeverPassesThePeak()
        {
            // J that peaks and falls below the tolerance band again: the rule stops on the rising side, at or before the peak.
            double[] j = { 0.2, 0.8, 0.99, 1.0, 0.7, 0.999 };
            Assert.AreEqual(2, OmegaSearch.Pick(j, 0.02));
            Assert.AreEqual(3, OmegaSearch.Pick(j, 0));
        }

        // A known plateau: the style equals a 0.9 + 1.8 Hz neutral, so J is 1 up to rounding once the cues follow 1.8 Hz.
        // Nyquist: two cues a cycle of 1.8 Hz is 3.6 Hz; a natural cubic spline through least-squares cues follows the
        // sine within 0.1 % of its variance from about 5 cues a cycle (9 Hz) and keeps improving in the fourth decimal
        // all the way up the grid, so the first maximum lands high and the converged rule stops just above Nyquist.
        [Test]
        public void PlateauOfJ_TheConvergedRuleStopsOnTheRise_TheFirstMaximumOnTheNoise()
        {
            const double rate = 60;
            const int frames = 480;
            var y = new double[1][];
            y[0] = new double[frames];
            for (int f = 0; f < frames; f++)
            {
                double t = f / rate;
                y[0][f] = 20 * Math.Sin(2 * Math.PI * 0.9 * t) + 6 * Math.Sin(2 * Math.PI * 1.8 * t + 0.5);
            }
            var style = new DofMatrix(new[] { "J0.rx" }, new[] { 1.0 }, rate, y);
            OmegaSearch.Result first = OmegaSearch.Run(style, y, new ExtractionOptions());
            OmegaSearch.Result converged = OmegaSearch.Run(style, y, new ExtractionOptions { OmegaTolerance = 0.005 });
            double[] j = first.Curves.J[0];
            double max = 0;
            foreach (double v in j) max = Math.Max(max, v);
            TestContext.WriteLine($"first maximum {first.OmegaHz[0]:F2} Hz, converged {converged.OmegaHz[0]:F2} Hz, J max {max:F6}");
            Assert.That(max, Is.GreaterThan(0.9999), "the plateau is J = 1 up to rounding");
            Assert.That(converged.OmegaHz[0], Is.InRange(3.6, 6.0), "just above two cues a cycle of 1.8 Hz");
            Assert.That(first.OmegaHz[0], Is.GreaterThan(converged.OmegaHz[0] + 2), "the first maximum sits further up the plateau");
        }
    
        // The mechanism behind the held-out result: the movement is Y - Y_approx and the posture the smoothed means of
        // Y_approx - N~ over the segments between cues, so what a set carries of Y - N~ loses the detail of
        // Y_approx - N~ inside each segment. A lower omega means longer segments: more of the style is lost before the
        // translation starts. Measured on the shipped elderly take and its two neutrals (weighted RMS over DOFs and
        // frames, DOF units): this pins the in-sample figures of that mechanism.
        [Test]
        public void InSample_Elderly_LowerOmegaLosesMoreOfTheStyleInThePostureSegments()
        {
            MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
            var neutrals = new[] { Clip("normal_001"), Clip("normal_002") };
            MotionClip elderly = Clip("elderly_001");
            double Lost(double tolerance)
            {
                ExtractionResult r = FeatureExtractor.Extract(elderly, neutrals, new ExtractionOptions { OmegaTolerance = tolerance });
                double sum = 0, weights = 0;
                for (int d = 0; d < r.Style.DofCount; d++)
                {
                    double u = r.Style.Weights[d];
                    if (u == 0) continue;
                    for (int f = 0; f < r.Style.FrameCount; f++)
                    {
                        double e = r.Approximation.Signals[d][f] - r.WarpedNeutral.Signals[d][f] - r.Set.Timeline.Posture[f][d];
                        sum += u * e * e;
                    }
                    weights += u * r.Style.FrameCount;
                }
                return Math.Sqrt(sum / weights);
            }
            double atFirstMaximum = Lost(0), converged = Lost(0.005), looser = Lost(0.05);
            TestContext.WriteLine($"lost RMS: first maximum {atFirstMaximum:F4}, tolerance 0.005 {converged:F4}, 0.05 {looser:F4}");
            Assert.That(atFirstMaximum, Is.LessThan(converged));
            Assert.That(converged, Is.LessThan(looser));
        }
    
        [Test]
        public void TheSetRecordsANonZeroTolerance_AndLeavesTheFirstMaximumOut()
        {
            // A real set, so the field sits where the reader and validation look for it.
            MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
            var library = new[] { Clip("normal_001") };
            var extracted = FeatureExtractor.Extract(Clip("feminine_001"), library, new ExtractionOptions { OmegaTolerance = 0.005 }).Set;
            string text = SfSetWriter.Write(extracted);
            StringAssert.Contains("\"omegaTolerance\": 0.005", text);
            Assert.AreEqual(0.005, SfSetJson.Read(text, "t.sfset").Settings.OmegaTolerance, 0);
            extracted.Settings.OmegaTolerance = 0;
            StringAssert.DoesNotContain("omegaTolerance", SfSetWriter.Write(extracted));
            extracted.Settings.OmegaTolerance = 1.5;
            var e = Assert.Throws<MotionStyle.Core.Serialization.JsonException>(() => SfSetJson.Read(SfSetWriter.Write(extracted), "t.sfset"));
            StringAssert.Contains("omegaTolerance", e!.Message);
        }
    }
}

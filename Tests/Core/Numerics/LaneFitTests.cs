using System;
using System.Numerics;
using System.Runtime.InteropServices;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Numerics
{
    /// <summary>
    /// The omega search fits and correlates Vector&lt;double&gt;.Count DOFs at once where the runtime accelerates it. It must
    /// give the one-DOF-at-a-time code's bits, not merely close values: J decides each DOF's omega by an argmax, and the
    /// shipped sets were made by the one-at-a-time code. Real data: the shipped elderly walk against a shipped neutral.
    /// </summary>
    public class LaneFitTests
    {
        static ExtractionResult Elderly() => FeatureExtractor.Extract(
            BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_elderly_001.bvh")),
            new[] { BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_001.bvh")) });

        // The grid's ends and a point between them: 4 (the fewest lane fits take), ~40 and ~200 cues on the 13.8 s walk.
        [TestCase(0.5)]
        [TestCase(3.0)]
        [TestCase(15.0)]
        public void LaneFitAndCorrelation_GiveTheBitsOfOneDofAtATime(double omegaHz)
        {
            ExtractionResult r = Elderly();
            double[][] y = r.Style.Signals, n = r.WarpedNeutral.Signals;
            int m = r.Style.FrameCount, width = Vector<double>.Count;
            var fitter = new CueSplineFitter(m, CueSpline.CueFrames(omegaHz, m, r.Style.FrameRate), CueFit.LeastSquares);
            Assert.That(fitter.FitsLanes, Is.True);
            var expected = new double[m];
            var lanesIn = new double[m * width];
            var neutralIn = new double[m * width];
            var lanesOut = new Vector<double>[m];
            var j = new double[width];
            int compared = 0;
            for (int first = 0; first + width <= y.Length; first += width)
            {
                for (int l = 0; l < width; l++)
                    for (int f = 0; f < m; f++) { lanesIn[f * width + l] = y[first + l][f]; neutralIn[f * width + l] = n[first + l][f]; }
                fitter.FitLanes(MemoryMarshal.Cast<double, Vector<double>>(lanesIn), lanesOut);
                Correlation.PearsonLanes(lanesOut, MemoryMarshal.Cast<double, Vector<double>>(neutralIn), j);
                for (int l = 0; l < width; l++)
                {
                    fitter.Fit(y[first + l], expected);
                    for (int f = 0; f < m; f++)
                        Assert.AreEqual(BitConverter.DoubleToInt64Bits(expected[f]), BitConverter.DoubleToInt64Bits(lanesOut[f][l]), $"DOF {first + l}, frame {f}");
                    Assert.AreEqual(BitConverter.DoubleToInt64Bits(Correlation.Pearson(expected, n[first + l])), BitConverter.DoubleToInt64Bits(j[l]), $"J of DOF {first + l}");
                    compared++;
                }
            }
            Assert.That(compared, Is.GreaterThanOrEqualTo(60), "the walk's 64 DOFs, less a partial last block");
        }

        [Test]
        public void OmegaSearch_JOfEveryDofAndGridPoint_IsTheOneAtATimeJ()
        {
            // On .NET (Vector<double> accelerated) this runs the lane path against the reference loop below; under
            // DOTNET_EnableHWIntrinsic=0 (CI's scalar run) the search runs that very loop.
            ExtractionResult r = Elderly();
            var options = new ExtractionOptions();
            OmegaSearch.Result search = OmegaSearch.Run(r.Style, r.WarpedNeutral.Signals, options);
            int m = r.Style.FrameCount;
            var buffer = new double[m];
            double[] omegas = search.Curves.OmegaHz;
            Assert.That(omegas.Length, Is.GreaterThan(50), "the default 0.5:0.25:15 Hz grid");
            for (int k = 0; k < omegas.Length; k++)
            {
                var fitter = new CueSplineFitter(m, CueSpline.CueFrames(CueSpline.CueCount(omegas[k], m, r.Style.FrameRate), m), options.CueFit);
                for (int d = 0; d < r.Style.DofCount; d++)
                {
                    fitter.Fit(r.Style.Signals[d], buffer);
                    double expected = Correlation.Pearson(buffer, r.WarpedNeutral.Signals[d]);
                    Assert.AreEqual(BitConverter.DoubleToInt64Bits(expected), BitConverter.DoubleToInt64Bits(search.Curves.J[d][k]), $"J of DOF {d} at {omegas[k]} Hz");
                }
            }
        }
    }
}

using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// The per-DOF J of Eq. 9's search does not involve the weights u (the paper: J = rho(Y_approx, N~) per DOF): a DOF of
    /// weight 0 (toes, fingers) must get the omega of its own J maximum, not the grid's lowest.
    /// </summary>
    public class OmegaSearchTests
    {
        const double Rate = 60;
        const int Frames = 480;

        // A gait-like neutral (0.9 and 1.8 Hz) and the style: the neutral plus an 8 Hz wiggle, so J rises with omega until the
        // spline starts to follow the wiggle, and its maximum is well above the grid's 0.5 Hz floor.
        static double Neutral(double t) => 20 * Math.Sin(2 * Math.PI * 0.9 * t) + 6 * Math.Sin(2 * Math.PI * 1.8 * t + 0.5);
        static double Style(double t) => Neutral(t) + 3 * Math.Sin(2 * Math.PI * 8.0 * t);

        static (DofMatrix style, double[][] neutral) Build(double[] weights)
        {
            int dofs = weights.Length;
            var y = new double[dofs][];
            var n = new double[dofs][];
            var names = new string[dofs];
            for (int d = 0; d < dofs; d++)
            {
                y[d] = new double[Frames];
                n[d] = new double[Frames];
                names[d] = "J" + d + ".rx";
                for (int f = 0; f < Frames; f++) { y[d][f] = Style(f / Rate); n[d][f] = Neutral(f / Rate); }
            }
            return (new DofMatrix(names, weights, Rate, y), n);
        }

        [TestCase(OmegaMode.PerDof)]
        public void ZeroWeightDof_GetsTheOmegaOfItsOwnJMaximum(OmegaMode mode)
        {
            // DOF 0 weighs 1, DOF 1 is the same signal with weight 0: the same J curve, so the same omega.
            var (style, neutral) = Build(new[] { 1.0, 0.0 });
            OmegaSearch.Result r = OmegaSearch.Run(style, neutral, new ExtractionOptions { OmegaMode = mode });
            double[] jZero = r.Curves.J[1];
            int best = 0;
            for (int k = 1; k < jZero.Length; k++) if (jZero[k] > jZero[best]) best = k;
            Assert.That(jZero[best], Is.GreaterThan(0.99), "the weight-0 DOF's J is computed (an all-zero row would peak at 0)");
            Assert.AreEqual(r.Curves.OmegaHz[best], r.OmegaHz[1], 1e-12, "argmax of its own J");
            Assert.AreEqual(r.OmegaHz[0], r.OmegaHz[1], 1e-12, "the same signal with weight 1 gets the same omega");
            Assert.That(r.OmegaHz[1], Is.GreaterThan(2.0), "not the grid's 0.5 Hz floor: the cues must pass 1.8 Hz to follow the neutral");
            for (int f = 0; f < Frames; f++)
                Assert.AreEqual(r.Approximation[0][f], r.Approximation[1][f], 1e-12, $"Y_approx frame {f}");
        }

        [Test]
        public void ZeroWeightDof_DoesNotEnterJSeq()
        {
            // J_seq with a weight-0 DOF beside a weight-1 one equals J_seq of the weight-1 DOF alone (divided by sum u = 1).
            var (style, neutral) = Build(new[] { 1.0, 0.0 });
            var (alone, aloneNeutral) = Build(new[] { 1.0 });
            double[] withZero = OmegaSearch.Run(style, neutral, new ExtractionOptions()).Curves.JSeq;
            double[] single = OmegaSearch.Run(alone, aloneNeutral, new ExtractionOptions()).Curves.JSeq;
            Assert.AreEqual(single.Length, withZero.Length);
            for (int k = 0; k < single.Length; k++) Assert.AreEqual(single[k], withZero[k], 1e-12, $"grid point {k}");
        }
    }
}

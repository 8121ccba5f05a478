using System;
using MotionStyle.Authoring.Extraction;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>CycleFolding.Fold on waveforms whose fold is known in closed form.</summary>
    public class CycleFoldingTests
    {
        // The ridge (1e-3 x frames) shrinks each harmonic's coefficient by about 1 / (1 + 2e-3) and the mean by
        // 1 / (1 + 1e-3): 3 x 1e-3 + (5 + 2) x 2e-3 = 0.017 at most on this waveform.
        const double RidgeTolerance = 0.02;
        // Over a partial last cycle and uneven sampling a dropped harmonic is no longer exactly orthogonal to the kept
        // ones: measured 0.051 for a 9th harmonic of amplitude 1 over 4.3 cycles; 0.08 allows for that, while keeping
        // the 9th harmonic (amplitude 1) or losing the 3rd (amplitude 2) would be off by 1 or more.
        const double LeakTolerance = 0.08;

        static double Kept(double phase) => 3 + 5 * Math.Cos(2 * Math.PI * phase) + 2 * Math.Sin(2 * Math.PI * 3 * phase);

        [Test]
        public void Fold_RecoversTheKeptHarmonics_AndDropsHigherOnes()
        {
            // 4.3 cycles sampled unevenly (the cadence drifts by 10 %), a 9th harmonic of amplitude 1 on top.
            const int Frames = 400;
            var phase = new double[Frames];
            var signal = new double[Frames];
            double p = 0;
            for (int i = 0; i < Frames; i++)
            {
                phase[i] = p;
                signal[i] = Kept(p) + Math.Sin(2 * Math.PI * 9 * p);
                p += 4.3 / Frames * (0.9 + 0.2 * i / Frames);
            }
            var clean = new double[Frames];
            for (int i = 0; i < Frames; i++) clean[i] = Kept(phase[i]);
            double[][] folded = CycleFolding.Fold(new[] { signal, clean }, phase, harmonics: 6, samples: 64);
            Assert.AreEqual(64, folded.Length);
            for (int k = 0; k < 64; k++)
            {
                Assert.AreEqual(Kept(k / 64.0), folded[k][1], RidgeTolerance, $"phase sample {k}, kept harmonics only");
                Assert.AreEqual(Kept(k / 64.0), folded[k][0], LeakTolerance, $"phase sample {k}, with the 9th harmonic");
            }
        }

        [Test]
        public void Fold_AveragesCyclesThatDiffer()
        {
            // Two cycles offset by +1 and -1 fold to their mean: the fold is the style's average cycle.
            const int PerCycle = 100;
            var phase = new double[2 * PerCycle];
            var signal = new double[2 * PerCycle];
            for (int i = 0; i < phase.Length; i++)
            {
                phase[i] = i / (double)PerCycle;
                signal[i] = Kept(phase[i]) + (i < PerCycle ? 1 : -1);
            }
            double[][] folded = CycleFolding.Fold(new[] { signal }, phase, harmonics: 6, samples: 32);
            // The +-1 square wave over two cycles is a 0.5-cycles-per-phase component: orthogonal to every harmonic of
            // the cycle over whole cycles, so it leaves nothing but the ridge's shrinkage.
            for (int k = 0; k < 32; k++)
                Assert.AreEqual(Kept(k / 32.0), folded[k][0], RidgeTolerance, $"phase sample {k}");
        }
    }
}

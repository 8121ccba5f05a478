#nullable enable
using System;
using System.IO;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    public class GaitPhaseTests
    {
        [Test]
        public void SyntheticFeet_GiveTheKnownPeriodAndPhase()
        {
            const double rate = 60, period = 1.1; // s
            int n = 400;
            var left = new double[n];
            var right = new double[n];
            for (int i = 0; i < n; i++)
            {
                double t = i / rate;
                double a = 2 * Math.PI * t / period;
                left[i] = Math.Max(0, 12 * Math.Sin(a));
                right[i] = Math.Max(0, -12 * Math.Sin(a));
            }
            GaitPhase phase = GaitPhase.FromFootHeights(left, right, rate)!;
            Assert.AreEqual(period, phase.PeriodSeconds, 0.02);
            // Left peak at a quarter period: phase 0 there, so the phase at frame i is (t - period/4) / period (+ whole cycles).
            for (int i = 0; i < n; i += 37)
            {
                double expected = (i / rate - period / 4) / period;
                double got = phase.Phase[i];
                Assert.AreEqual(0.0, Math.Abs(Euler(expected - got)), 0.02, $"frame {i}");
            }
        }

        static double Euler(double cycles) => cycles - Math.Round(cycles);

        [Test]
        public void StandingStill_IsNotAGait()
        {
            Assert.IsNull(GaitPhase.FromFootHeights(new double[100], new double[100], 30));
        }

        [Test]
        public void RealWalks_HaveSaneCyclePeriods()
        {
            foreach (string name in new[] { "normal_001", "elderly_001", "active_001" })
            {
                MotionClip clip = BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
                GaitPhase phase = GaitAnalysis.TryPhase(clip)!;
                Assert.IsNotNull(phase, name);
                TestContext.WriteLine($"{name}: period {phase.PeriodSeconds:F3} s over {phase.Cycles:F1} cycles, {phase.LeftPeaks.Length} left / {phase.RightPeaks.Length} right peaks");
                Assert.That(phase.PeriodSeconds, Is.InRange(0.8, 2.2), name);
                for (int i = 1; i < phase.Phase.Length; i++) Assert.Greater(phase.Phase[i], phase.Phase[i - 1]);
            }
        }

        [Test]
        public void Dataset1_ShortNeutral_StillHasAPeriod()
        {
            string data = TestData.RequireSharedData();
            MotionClip clip = BvhReader.ReadFile(Path.Combine(data, "bandai-namco-1", "dataset-1_walk_normal_002.bvh"));
            GaitPhase? phase = GaitAnalysis.TryPhase(clip);
            Assert.IsNotNull(phase, "31 frames hold one left and one right swing");
            TestContext.WriteLine($"walk_normal_002: period {phase!.PeriodSeconds:F3} s");
            Assert.That(phase.PeriodSeconds, Is.InRange(0.8, 1.6));
        }
    }
}

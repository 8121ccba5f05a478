#nullable enable
using System.IO;
using System.Threading.Tasks;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Tests;
using NUnit.Framework;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// The runs of the shared dataset-1 corpus (30 fps, one take per style): each style is extracted from its run against
    /// <c>run_normal_001</c> and applied to that same neutral (in-sample, as there are no pairs), and scored by
    /// <see cref="BodyFrameError"/> (CoTW alignment on matched gait cycles, as <see cref="CorpusEvaluation"/> scores)
    /// against the styled run, beside the unchanged neutral (table in Documentation~/evaluation.md, "Runs").
    /// </summary>
    public class RunCorpusTests
    {
        static readonly string[] Styles =
        {
            "active", "angry", "childish", "chimpira", "feminine", "giant", "happy", "masculinity", "musical",
            "not-confident", "old", "proud", "sad", "tired",
        };

        // In-sample pin: each style is extracted against, and applied to, the same run_normal_001, so these figures detect
        // regressions and show nothing held out (another dataset's runs: 3 of 6 beat the neutral, issue 20).
        // Measured 2026-12-17 with the motion root's travel taken from the joint each clip carries it on (MotionRootTravel:
        // 11.94 cm, 13 of 14) and the walking speed smoothed without pulling the path's ends inward (WalkingSpeed: the
        // one-cycle neutral loop's speed was about halved, so the speed ratios were up to 1.7x too high): 11.42, 14 of 14.
        const int BeatsNeutralAtLeast = 14;
        // In-sample pins. The one foot plant (issue 21: apply steps the runtime's FootLock after the root skate removal): 11.36; the root
        // skate removal taken frame by frame as the player takes it (RootSkateCorrection, issue 21): 11.32.
        const double MeanMethodCm = 11.32, MeanNeutralCm = 14.10;
        // The same outputs scored on every frame (no whole-cycle matching): the outputs last 0.6-1.3 s, and matching
        // scored `old` on 18 of its 31 frames (4.51 cm; 9.37 on all of them). Measured 2026-12-24, in sample too.
        // After the one foot plant (issue 21): 11.71; with the per-frame root skate removal: 11.67.
        const double MeanMethodAllFramesCm = 11.67;
        // The means are printed to two decimals in the docs; half a unit of the last place.
        const double MeanTolerance = 0.005;
        // Skate after correction: every run holds its feet to under this (cm/frame); before MotionRootTravel angry slid 10.1.
        const double SkateAfterAtMostCmPerFrame = 0.5;

        [Test]
        public void StyledRuns_BeatTheUnchangedNeutral()
        {
            string dir = Path.Combine(TestData.RequireSharedData(), "bandai-namco-1");
            MotionClip Read(string n) => BvhReader.ReadFile(Path.Combine(dir, $"dataset-1_run_{n}_001.bvh"));
            MotionClip target = Read("normal");
            var neutralCm = new double[Styles.Length];
            var methodCm = new double[Styles.Length];
            var skate = new double[Styles.Length];
            var speed = new double?[Styles.Length];
            var temporal = new string[Styles.Length];
            var allFramesCm = new double[Styles.Length];
            Parallel.For(0, Styles.Length, new ParallelOptions { MaxDegreeOfParallelism = 2 }, i =>
            {
                MotionClip real = Read(Styles[i]);
                SecondaryFeatureSet set = FeatureExtractor.Extract(real, new[] { target }).Set;
                TranslationResult result = StyleTranslator.Apply(set, target);
                neutralCm[i] = BodyFrameError.Measure(target, real).MeanCm;
                methodCm[i] = BodyFrameError.Measure(result.Clip, real).MeanCm;
                allFramesCm[i] = BodyFrameError.Measure(result.Clip, real, new BodyFrameErrorOptions { MatchCycles = false }).MeanCm;
                skate[i] = result.SkateAfter?.Overall.MeanSlideCmPerFrame ?? double.NaN;
                speed[i] = set.Temporal.SpeedRatio;
                temporal[i] = $"{result.Alignment} {result.TimeScale:F3}";
            });

            int beats = 0;
            double meanMethod = 0, meanNeutral = 0, meanAllFrames = 0;
            TestContext.WriteLine("| style | method cm | neutral cm | skate after cm/frame | speed ratio | alignment, time scale |");
            TestContext.WriteLine("| --- | ---: | ---: | ---: | ---: | --- |");
            for (int i = 0; i < Styles.Length; i++)
            {
                if (methodCm[i] < neutralCm[i]) beats++;
                meanMethod += methodCm[i] / Styles.Length;
                meanNeutral += neutralCm[i] / Styles.Length;
                meanAllFrames += allFramesCm[i] / Styles.Length;
                string ratio = speed[i].HasValue ? speed[i]!.Value.ToString("F3") : "none";
                TestContext.WriteLine($"| {Styles[i]} | {methodCm[i]:F2} | {neutralCm[i]:F2} | {skate[i]:F3} | {ratio} | {temporal[i]} |");
            }
            TestContext.WriteLine($"| overall | {meanMethod:F4} | {meanNeutral:F4} | beats {beats}/{Styles.Length} | | |");
            Assert.GreaterOrEqual(beats, BeatsNeutralAtLeast, "styles closer to the real styled run than the unchanged neutral");
            Assert.AreEqual(MeanNeutralCm, meanNeutral, MeanTolerance, "the unchanged neutral's mean error");
            Assert.AreEqual(MeanMethodCm, meanMethod, MeanTolerance, "the translation's mean error");
            TestContext.WriteLine($"scored on every frame: {meanAllFrames:F4} cm");
            Assert.AreEqual(MeanMethodAllFramesCm, meanAllFrames, MeanTolerance, "the translation's mean error on every frame");
            for (int i = 0; i < Styles.Length; i++)
            {
                Assert.LessOrEqual(skate[i], SkateAfterAtMostCmPerFrame, $"{Styles[i]}: skate after correction");
                Assert.IsNotNull(speed[i], $"{Styles[i]}: the run set has a speed ratio");
            }
        }
    }
}

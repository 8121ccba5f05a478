using System;
using System.IO;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using MotionStyle.Core.Tests;
using MotionStyle.Evaluation;
using NUnit.Framework;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// The runtime path (the model stepped frame by frame, as the Unity player does) against the offline translation,
    /// on the shipped NPC walk sample: the shipped elderly and feminine sets on the shipped neutral normal_003.
    /// </summary>
    public class RuntimeApplicationTests
    {
        // Mean body-frame position error allowed between runtime and offline, cm: the issue's aim. What separates them is
        // only where the frames fall in time (30 fps steps and jittered steps against the offline 60 Hz loop resampled),
        // which a cubic-vs-linear resampling of a walk at these rates keeps to millimetres.
        const double MaxMeanErrorCm = 0.3;
        // Duration agreement allowed: 1 % (the runtime stops when the path is covered, the offline loop rounds to a frame).
        const double MaxDurationError = 0.01;
        // Both results start at 0 s on the same frame grid, so frames are compared as they are (TimeAlignment.None): a
        // uniform stretch between clips one frame apart in length would shift the middle by half a frame (~1 cm).

        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
        static SecondaryFeatureSet SampleSet(string style) =>
            SfSetJson.ReadFile(Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", $"walk_{style}.sfset"));

        static readonly Lazy<MotionClip> Target = new Lazy<MotionClip>(() => Clip("normal_003"));
        static readonly Lazy<SecondaryFeatureSet> Elderly = new Lazy<SecondaryFeatureSet>(() => SampleSet("elderly"));
        static readonly Lazy<SecondaryFeatureSet> Feminine = new Lazy<SecondaryFeatureSet>(() => SampleSet("feminine"));

        static WeightedFeatureSet[] Blend(string which) => which == "mixed"
            ? new[] { new WeightedFeatureSet(Elderly.Value, 0.5), new WeightedFeatureSet(Feminine.Value, 0.5) }
            : new[] { new WeightedFeatureSet(which == "elderly" ? Elderly.Value : Feminine.Value, 1) };

        [TestCase("elderly", 30, 0.0)]
        [TestCase("elderly", 60, 0.0)]
        [TestCase("elderly", 30, 0.3)]
        [TestCase("feminine", 60, 0.3)]
        [TestCase("mixed", 30, 0.0)]
        [TestCase("mixed", 60, 0.3)]
        public void Runtime_MatchesOffline_InPoseAndDuration(string sets, double fps, double jitter)
        {
            var options = new TranslationOptions { FootCorrection = false, OutputFrameRate = fps };
            TranslationResult offline = StyleTranslator.Apply(Blend(sets), Target.Value, options);
            TranslationResult runtime = StyleTranslator.ApplyRuntime(Blend(sets), Target.Value, options, fps, jitter, seed: 7);
            double offlineSeconds = (offline.Clip.FrameCount - 1) / offline.Clip.FrameRate;
            double runtimeSeconds = (runtime.Clip.FrameCount - 1) / runtime.Clip.FrameRate;
            double error = BodyFrameError.Measure(runtime.Clip, offline.Clip, new BodyFrameErrorOptions { Alignment = TimeAlignment.None, MatchCycles = false }).MeanCm;
            TestContext.WriteLine($"{sets} at {fps} fps, jitter {jitter}: duration offline {offlineSeconds:F3} s, runtime {runtimeSeconds:F3} s; mean body-frame error {error:F4} cm");
            Assert.AreEqual(offlineSeconds, runtimeSeconds, MaxDurationError * offlineSeconds, "duration");
            Assert.Less(error, MaxMeanErrorCm, "mean body-frame error, cm");
        }

        // The shared corpus: sets extracted here from dataset-2 takes the samples do not ship (exhausted, youthful) against
        // two neutrals, applied to a third neutral, alone and mixed, at 30 fps with jittered steps.
        [TestCase("exhausted_001", null)]
        [TestCase("exhausted_001", "youthful_001")]
        public void Runtime_MatchesOffline_OnTheSharedCorpus(string style, string? other)
        {
            string dir = System.IO.Path.Combine(TestData.RequireSharedData(), "bandai-namco-2");
            MotionClip Shared(string name) => BvhReader.ReadFile(System.IO.Path.Combine(dir, $"dataset-2_walk_{name}.bvh"));
            MotionClip[] neutrals = { Shared("normal_001"), Shared("normal_002") };
            var sets = new System.Collections.Generic.List<WeightedFeatureSet> { new WeightedFeatureSet(FeatureExtractor.Extract(Shared(style), neutrals).Set, other == null ? 1 : 0.5) };
            if (other != null) sets.Add(new WeightedFeatureSet(FeatureExtractor.Extract(Shared(other), neutrals).Set, 0.5));
            MotionClip target = Shared("normal_004");
            var options = new TranslationOptions { FootCorrection = false, OutputFrameRate = 30 };
            TranslationResult offline = StyleTranslator.Apply(sets, target, options);
            TranslationResult runtime = StyleTranslator.ApplyRuntime(sets, target, options, 30, 0.3, seed: 5);
            double offlineSeconds = (offline.Clip.FrameCount - 1) / offline.Clip.FrameRate, runtimeSeconds = (runtime.Clip.FrameCount - 1) / runtime.Clip.FrameRate;
            double error = BodyFrameError.Measure(runtime.Clip, offline.Clip, new BodyFrameErrorOptions { Alignment = TimeAlignment.None, MatchCycles = false }).MeanCm;
            TestContext.WriteLine($"{style}{(other != null ? " + " + other : "")} on normal_004: duration offline {offlineSeconds:F3} s, runtime {runtimeSeconds:F3} s; mean body-frame error {error:F4} cm");
            Assert.AreEqual(offlineSeconds, runtimeSeconds, MaxDurationError * offlineSeconds, "duration");
            Assert.Less(error, MaxMeanErrorCm, "mean body-frame error, cm");
        }

        // The timeline (CoTW) path, the one the Unity player now plays for a non-gait set: the elderly take extracted by
        // CoTW against the two shipped neutrals (`extract --alignment cotw`), applied to normal_003 by `apply` and by
        // `apply --runtime` at 60 fps with 30 % jitter. The same bound as the gait path: only where the frames fall in time
        // separates them.
        [Test]
        public void Runtime_MatchesOffline_OnTheTimelinePath()
        {
            MotionClip[] neutrals = { Clip("normal_001"), Clip("normal_002") };
            SecondaryFeatureSet set = FeatureExtractor.Extract(Clip("elderly_001"), neutrals, new ExtractionOptions { Alignment = AlignmentMode.Cotw }).Set;
            var sets = new[] { new WeightedFeatureSet(set, 1) };
            var options = new TranslationOptions { FootCorrection = false, OutputFrameRate = 60, Alignment = AlignmentMode.Cotw };
            TranslationResult offline = StyleTranslator.Apply(sets, Target.Value, options);
            TranslationResult runtime = StyleTranslator.ApplyRuntime(sets, Target.Value, options, 60, 0.3, seed: 7);
            Assert.AreEqual(AlignmentMode.Cotw, runtime.Alignment, "the timeline path");
            double offlineSeconds = (offline.Clip.FrameCount - 1) / offline.Clip.FrameRate, runtimeSeconds = (runtime.Clip.FrameCount - 1) / runtime.Clip.FrameRate;
            double error = BodyFrameError.Measure(runtime.Clip, offline.Clip, new BodyFrameErrorOptions { Alignment = TimeAlignment.None, MatchCycles = false }).MeanCm;
            TestContext.WriteLine($"CoTW elderly on normal_003 at 60 fps, jitter 0.3: duration offline {offlineSeconds:F3} s, runtime {runtimeSeconds:F3} s; mean body-frame error {error:F4} cm");
            Assert.AreEqual(offlineSeconds, runtimeSeconds, MaxDurationError * offlineSeconds, "duration");
            Assert.Less(error, MaxMeanErrorCm, "mean body-frame error, cm");
        }

        // The runtime plants the feet as the job does (FootLock + two-bone IK, frame by frame, the offline stance rule
        // stepped causally); the offline correction also removes the root's skate. Measured on this clip at 30 fps with
        // 30 % jitter: skate 0.69 -> 0.095 cm/frame at run time (offline -> 0.018; the real neutral's own 0.13), and 0.40 cm
        // mean body-frame distance between the two corrected results. Before the runtime held the toe (ankle-only lock):
        // 0.19 cm/frame (0.28 of the skate before) and 0.46 cm. The skate bound (0.2 of before) leaves ~1.4x room.
        [Test]
        public void RuntimeFootPlant_CutsTheSkate_AndStaysNearTheOfflineCorrection()
        {
            var options = new TranslationOptions { OutputFrameRate = 30 };
            TranslationResult offline = StyleTranslator.Apply(Blend("elderly"), Target.Value, options);
            TranslationResult runtime = StyleTranslator.ApplyRuntime(Blend("elderly"), Target.Value, options, 30, 0.3, seed: 3);
            double error = BodyFrameError.Measure(runtime.Clip, offline.Clip, new BodyFrameErrorOptions { Alignment = TimeAlignment.None, MatchCycles = false }).MeanCm;
            double before = runtime.SkateBefore!.Overall.MeanSlideCmPerFrame, after = runtime.SkateAfter!.Overall.MeanSlideCmPerFrame;
            TestContext.WriteLine($"runtime foot plant: skate {before:F3} -> {after:F3} cm/frame (offline -> {offline.SkateAfter!.Overall.MeanSlideCmPerFrame:F3}); mean body-frame distance to offline {error:F3} cm");
            Assert.Less(after, 0.2 * before, "the per-frame plant removes most of the skate");
            Assert.Less(error, 1.0, "cm: the two corrections stay within a centimetre of each other on average");
        }

        [Test]
        public void Elderly_CoversGroundAtItsSpeedRatio_WithTheCadenceOfItsCycleRatio()
        {
            SecondaryFeatureSet elderly = Elderly.Value;
            MotionClip target = Target.Value;
            TranslationResult r = StyleTranslator.ApplyRuntime(Blend("elderly"), target, new TranslationOptions { FootCorrection = false }, 30, 0.3, seed: 11);
            double neutralSpeed = GroundSpeed(target), styledSpeed = GroundSpeed(r.Clip);
            double expected = neutralSpeed * elderly.Temporal.SpeedRatio!.Value;
            TestContext.WriteLine($"ground speed: neutral {neutralSpeed:F1} cm/s, styled {styledSpeed:F1} cm/s, expected {expected:F1} (speed ratio {elderly.Temporal.SpeedRatio:F4})");
            Assert.AreEqual(expected, styledSpeed, 0.05 * expected, "root displacement per second within 5 % of neutral speed x speed ratio");

            double neutralPeriod = GaitAnalysis.TryPhase(target)!.PeriodSeconds, styledPeriod = GaitAnalysis.TryPhase(r.Clip)!.PeriodSeconds;
            TestContext.WriteLine($"gait period: neutral {neutralPeriod:F3} s, styled {styledPeriod:F3} s, ratio {styledPeriod / neutralPeriod:F4} (cycle ratio {elderly.Temporal.Ratio:F4})");
            Assert.AreEqual(elderly.Temporal.Ratio, styledPeriod / neutralPeriod, 0.05 * elderly.Temporal.Ratio, "cadence of the cycle ratio, within 5 %");
        }

        [Test]
        public void IntensityZero_ReproducesTheNeutralExactly()
        {
            MotionClip target = Target.Value;
            TranslationResult r = StyleTranslator.ApplyRuntime(Blend("mixed"), target, new TranslationOptions { Weight = 0 }, target.FrameRate);
            Assert.AreEqual(target.FrameCount, r.Clip.FrameCount);
            Assert.Less(PoseDistance.Largest(target, r.Clip), 1e-6, "cm: intensity 0 plays the neutral's own frames");
        }

        [Test]
        public void CrossFade_HasNoPoseJumpLargerThanOneNeutralFrame()
        {
            // Elderly for 2 s, then SetStyle(feminine, 0.5 s) as gameplay would; at 30 fps, no foot correction.
            MotionClip target = Target.Value;
            bool started = false;
            TranslationResult r = StyleTranslator.ApplyRuntime(new[] { new WeightedFeatureSet(Elderly.Value, 1), new WeightedFeatureSet(Feminine.Value, 0) },
                target, new TranslationOptions { FootCorrection = false }, 30, 0, 1, (seconds, fader) =>
                {
                    if (started || seconds < 2) return;
                    started = true;
                    fader.SetTarget(0, 0);
                    fader.SetTarget(1, 1);
                    fader.Begin(0.5);
                });
            Assert.IsTrue(started);
            double styled = LargestFrameMove(r.Clip, 2.0 - 0.2, 2.5 + 0.2), neutral = LargestFrameMove(target, 0, double.MaxValue);
            var plain = new TranslationOptions { FootCorrection = false };
            double elderly = LargestFrameMove(StyleTranslator.ApplyRuntime(Blend("elderly"), target, plain, 30).Clip, 0, double.MaxValue);
            double feminine = LargestFrameMove(StyleTranslator.ApplyRuntime(Blend("feminine"), target, plain, 30).Clip, 0, double.MaxValue);
            TestContext.WriteLine($"largest frame-to-frame joint move relative to the hips: during the fade {styled:F2} cm, the neutral's own {neutral:F2} cm, elderly alone {elderly:F2}, feminine alone {feminine:F2}");
            // Feminine alone moves its hands further per frame than the neutral (11.4 vs 10.4 cm at 30 fps, measured here),
            // so the bound is the largest of the three: the fade adds no jump of its own. A phase or pose jump (the
            // clock restarting, a set switched without a fade) moves joints by tens of cm and fails this.
            Assert.LessOrEqual(styled, Math.Max(neutral, Math.Max(elderly, feminine)), "the fade moves no joint further in a frame than the neutral or either style alone");
        }

        // Mean horizontal root speed over the clip, cm/s.
        static double GroundSpeed(MotionClip clip)
        {
            Vec3[] p = ForwardKinematics.WorldPositions(clip);
            int joints = clip.Skeleton.JointCount, hips = clip.Skeleton.IndexOf("Hips");
            Vec3 a = p[hips], b = p[(clip.FrameCount - 1) * joints + hips];
            double dx = b.X - a.X, dz = b.Z - a.Z;
            return Math.Sqrt(dx * dx + dz * dz) / ((clip.FrameCount - 1) / clip.FrameRate);
        }

        // Largest frame-to-frame move of any joint relative to the hips between two times, cm.
        static double LargestFrameMove(MotionClip clip, double fromSeconds, double toSeconds)
        {
            Vec3[] p = ForwardKinematics.WorldPositions(clip);
            int joints = clip.Skeleton.JointCount, hips = clip.Skeleton.IndexOf("Hips");
            double worst = 0;
            for (int f = 1; f < clip.FrameCount; f++)
            {
                double t = f / clip.FrameRate;
                if (t < fromSeconds || t > toSeconds) continue;
                for (int j = 0; j < joints; j++)
                    worst = Math.Max(worst, Vec3.Distance(p[f * joints + j] - p[f * joints + hips], p[(f - 1) * joints + j] - p[(f - 1) * joints + hips]));
            }
            return worst;
        }
    }
}

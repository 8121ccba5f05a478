using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Feet;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Tests;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// The foot plant measured as a viewer meets it (issue 21): per pair and frame rate, the offline (<c>apply</c>) and
    /// runtime (<c>apply --runtime</c>) results' planted-foot slide, mean and largest step, against the output's own
    /// contacts (<c>evaluate --skate</c>) and the neutral's mapped onto it (what <c>apply</c> reports), the deepest
    /// of those contact frames below the neutral's floor, and the mean body-frame distance between the two results.
    /// </summary>
    static class FootPlantStudy
    {
        internal sealed class Row
        {
            public string Pair = "";
            public double Fps;
            public Figures Offline = null!, Runtime = null!;
            public double RuntimeToOfflineCm, RuntimeToOfflineMaxCm, PlantOnlyToRuntimeCm;
        }

        internal sealed class Figures
        {
            public double OwnMean, OwnMax, NeutralMean, NeutralMax, DeepestCm;

            public static Figures Of(TranslationResult r)
            {
                LegRig legs = LegDetection.Detect(r.Clip.Skeleton);
                SkateReport own = SkateMetric.Measure(r.Clip, legs, FootContactDetector.Detect(r.Clip, legs));
                SkateReport mapped = r.SkateAfter!;
                return new Figures
                {
                    OwnMean = own.Overall.MeanSlideCmPerFrame, OwnMax = own.Overall.MaxSlideCmPerFrame,
                    NeutralMean = mapped.Overall.MeanSlideCmPerFrame, NeutralMax = mapped.Overall.MaxSlideCmPerFrame,
                    DeepestCm = mapped.Overall.MaxPenetrationCm,
                };
            }
        }

        /// <summary>One pair at one rate: offline and runtime (30 % jittered steps, as a game's frame times vary).</summary>
        internal static Row Measure(string pair, IReadOnlyList<WeightedFeatureSet> sets, MotionClip target, double fps)
        {
            var options = new TranslationOptions { OutputFrameRate = fps };
            TranslationResult offline = StyleTranslator.Apply(sets, target, options);
            TranslationResult runtime = StyleTranslator.ApplyRuntime(sets, target, options, fps, 0.3, seed: 5);
            var frames = new BodyFrameErrorOptions { Alignment = TimeAlignment.None, MatchCycles = false };
            BodyFrameErrorResult e = BodyFrameError.Measure(runtime.Clip, offline.Clip, frames);
            // The plant alone: both without the root skate removal.
            var plantOptions = new TranslationOptions { OutputFrameRate = fps, RemoveRootSkate = false };
            TranslationResult plantOnly = StyleTranslator.Apply(sets, target, plantOptions);
            TranslationResult plantOnlyRuntime = StyleTranslator.ApplyRuntime(sets, target, plantOptions, fps, 0.3, seed: 5);
            return new Row
            {
                Pair = pair, Fps = fps, Offline = Figures.Of(offline), Runtime = Figures.Of(runtime),
                RuntimeToOfflineCm = e.MeanCm, RuntimeToOfflineMaxCm = Max(e.PerFrameCm),
                PlantOnlyToRuntimeCm = BodyFrameError.Measure(plantOnlyRuntime.Clip, plantOnly.Clip, frames).MeanCm,
            };
        }

        static double Max(double[] values)
        {
            double m = 0;
            foreach (double v in values) m = Math.Max(m, v);
            return m;
        }

        static string Dir => Path.Combine(TestData.RequireSharedData(), "bandai-namco-2");
        internal static MotionClip Shared(string name) => BvhReader.ReadFile(Path.Combine(Dir, $"dataset-2_walk_{name}.bvh"));

        /// <summary>
        /// The held-out pairs: dataset-2's active and feminine second takes extracted against neutrals 1 and 2, applied to
        /// neutrals 4 and 5 (no threshold of the plant was chosen on them: they were tuned on the shipped sample, elderly
        /// and feminine take 1 on neutral 3).
        /// </summary>
        internal static IEnumerable<(string Pair, WeightedFeatureSet[] Sets, MotionClip Target)> HeldOutPairs()
        {
            MotionClip[] library = { Shared("normal_001"), Shared("normal_002") };
            foreach (string style in new[] { "active_002", "feminine_002" })
            {
                SecondaryFeatureSet set = FeatureExtractor.Extract(Shared(style), library).Set;
                foreach (string neutral in new[] { "normal_004", "normal_005" })
                    yield return ($"{style} -> {neutral}", new[] { new WeightedFeatureSet(set, 1) }, Shared(neutral));
            }
        }

        static readonly string[] RealTakeNames = { "normal_004", "normal_005", "active_002", "feminine_002" };

        /// <summary>The largest planted-foot step of the real takes (their own contacts) at <paramref name="fps"/> (30: as recorded; else resampled).</summary>
        internal static double RealTakesMaxSlide(double fps)
        {
            double max = 0;
            foreach (string name in RealTakeNames)
            {
                MotionClip clip = Shared(name);
                if (Math.Abs(fps - clip.FrameRate) > 1e-9) clip = MotionStyle.Core.Dofs.ClipResampling.Resample(clip, fps);
                LegRig legs = LegDetection.Detect(clip.Skeleton);
                max = Math.Max(max, SkateMetric.Measure(clip, legs, FootContactDetector.Detect(clip, legs)).Overall.MaxSlideCmPerFrame);
            }
            return max;
        }

        /// <summary>The real takes' own planted-foot slide (<c>evaluate --skate</c>), at their 30 fps and resampled to 60.</summary>
        internal static string RealTakes()
        {
            var s = new StringBuilder();
            s.AppendLine("| real take | 30 fps mean/max | 60 fps mean/max |");
            s.AppendLine("| --- | ---: | ---: |");
            foreach (string name in RealTakeNames)
            {
                MotionClip clip = Shared(name);
                LegRig legs = LegDetection.Detect(clip.Skeleton);
                FootSkate at30 = SkateMetric.Measure(clip, legs, FootContactDetector.Detect(clip, legs)).Overall;
                MotionClip sixty = MotionStyle.Core.Dofs.ClipResampling.Resample(clip, 60);
                FootSkate at60 = SkateMetric.Measure(sixty, legs, FootContactDetector.Detect(sixty, legs)).Overall;
                s.AppendLine(string.Format(CultureInfo.InvariantCulture, "| {0} | {1:F3} / {2:F2} | {3:F3} / {4:F2} |", name,
                    at30.MeanSlideCmPerFrame, at30.MaxSlideCmPerFrame, at60.MeanSlideCmPerFrame, at60.MaxSlideCmPerFrame));
            }
            return s.ToString();
        }

        internal static string Table(IEnumerable<Row> rows)
        {
            var s = new StringBuilder();
            s.AppendLine("| pair | fps | apply own mean/max | apply neutral's mean/max | apply deepest | runtime own mean/max | runtime neutral's mean/max | runtime deepest | runtime-offline mean/max cm | runtime-offline, both without root skate removal, cm |");
            s.AppendLine("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
            foreach (Row r in rows)
                s.AppendLine(string.Format(CultureInfo.InvariantCulture,
                    "| {0} | {1} | {2:F3} / {3:F2} | {4:F3} / {5:F2} | {6:F2} | {7:F3} / {8:F2} | {9:F3} / {10:F2} | {11:F2} | {12:F3} / {13:F2} | {14:F3} |",
                    r.Pair, r.Fps, r.Offline.OwnMean, r.Offline.OwnMax, r.Offline.NeutralMean, r.Offline.NeutralMax, r.Offline.DeepestCm,
                    r.Runtime.OwnMean, r.Runtime.OwnMax, r.Runtime.NeutralMean, r.Runtime.NeutralMax, r.Runtime.DeepestCm,
                    r.RuntimeToOfflineCm, r.RuntimeToOfflineMaxCm, r.PlantOnlyToRuntimeCm));
            return s.ToString();
        }
    }
}

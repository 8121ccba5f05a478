using System;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Feet;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Translation
{
    public class StyleTranslatorTests
    {
        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
        static readonly Lazy<MotionClip[]> Neutrals = new Lazy<MotionClip[]>(() => new[] { Clip("normal_001"), Clip("normal_002") });
        static readonly Lazy<SecondaryFeatureSet> Elderly = new Lazy<SecondaryFeatureSet>(() => FeatureExtractor.Extract(Clip("elderly_001"), Neutrals.Value).Set);

        [Test]
        public void WeightZero_GivesTheNeutralBack()
        {
            MotionClip target = Clip("normal_003");
            TranslationResult r = StyleTranslator.Apply(Elderly.Value, target, new TranslationOptions { Weight = 0 });
            Assert.AreEqual(target.FrameCount, r.Clip.FrameCount);
            Assert.Less(PoseDistance.Largest(target, r.Clip), 1e-6, "cm");
        }

        [Test]
        public void Translation_KeepsTheFeetPlanting_AndReExtractionRecoversTheTemporalRatio()
        {
            MotionClip target = Clip("normal_003");
            SecondaryFeatureSet set = FeatureExtractor.Extract(Clip("active_001"), Neutrals.Value).Set;
            TranslationResult r = StyleTranslator.Apply(set, target);
            LegRig legs = LegDetection.Detect(target.Skeleton);
            double neutralShare = Share(FootContactDetector.Detect(target, legs));
            double styledShare = Share(FootContactDetector.Detect(r.Clip, legs));
            TestContext.WriteLine($"contact share: neutral {neutralShare:P0}, styled {styledShare:P0}; skate {r.SkateBefore!.Overall.MeanSlideCmPerFrame:F3} -> {r.SkateAfter!.Overall.MeanSlideCmPerFrame:F3} cm/frame");
            Assert.AreEqual(neutralShare, styledShare, 0.15, "feet plant in about the neutral's share of frames");

            SecondaryFeatureSet again = FeatureExtractor.Extract(r.Clip, new[] { target }).Set;
            TestContext.WriteLine($"cadence: applied {r.PeriodRatio:F4}, re-extracted {again.Temporal.CycleRatio:F4}; duration: applied {r.TimeScale:F4}, re-extracted {again.Temporal.LengthRatio:F4}, speed ratio {again.Temporal.SpeedRatio:F4}");
            Assert.AreEqual(r.PeriodRatio, again.Temporal.Ratio, 0.03 * r.PeriodRatio, "the temporal feature (cycle ratio) is recovered within 3 %");
            Assert.AreEqual(r.TimeScale, again.Temporal.LengthRatio, 0.03 * r.TimeScale, "so is the duration");
        }

        [Test]
        public void SlowStyle_LoopsTheTargetsSteps_WithoutPoseJumps()
        {
            // Elderly: 1.5 times longer over the same path at nearly the neutral's cadence, so the result needs more steps
            // than the target holds and its cycles are looped.
            MotionClip target = Clip("normal_003");
            TranslationResult r = StyleTranslator.Apply(Elderly.Value, target, new TranslationOptions { FootCorrection = false });
            Assert.Greater(r.TimeScale, 1.3);
            Assert.Less(r.PeriodRatio, 1.1);
            Vec3[] p = ForwardKinematics.WorldPositions(r.Clip), q = ForwardKinematics.WorldPositions(target);
            int joints = target.Skeleton.JointCount, hips = target.Skeleton.IndexOf("Hips");
            double worstStyled = 0, worstTarget = 0;
            for (int f = 1; f < r.Clip.FrameCount; f++)
                for (int j = 0; j < joints; j++)
                    worstStyled = Math.Max(worstStyled, Vec3.Distance(p[f * joints + j] - p[f * joints + hips], p[(f - 1) * joints + j] - p[(f - 1) * joints + hips]));
            for (int f = 1; f < target.FrameCount; f++)
                for (int j = 0; j < joints; j++)
                    worstTarget = Math.Max(worstTarget, Vec3.Distance(q[f * joints + j] - q[f * joints + hips], q[(f - 1) * joints + j] - q[(f - 1) * joints + hips]));
            TestContext.WriteLine($"largest frame-to-frame joint move relative to the hips: styled {worstStyled:F2} cm, target {worstTarget:F2} cm");
            Assert.Less(worstStyled, 1.5 * worstTarget, "no pop at the loop seams");
        }

        [Test]
        public void FootCorrection_HalvesSkate_AndBeatsTheRealMocap()
        {
            MotionClip target = Clip("normal_003");
            TranslationResult r = StyleTranslator.Apply(Elderly.Value, target);
            LegRig legs = LegDetection.Detect(target.Skeleton);
            double mocap = SkateMetric.Measure(target, legs, FootContactDetector.Detect(target, legs)).Overall.MeanSlideCmPerFrame;
            TestContext.WriteLine($"stance skate: {r.SkateBefore!.Overall.MeanSlideCmPerFrame:F3} -> {r.SkateAfter!.Overall.MeanSlideCmPerFrame:F3} cm/frame; the real neutral's own {mocap:F3}");
            Assert.LessOrEqual(r.SkateAfter.Overall.MeanSlideCmPerFrame, 0.5 * r.SkateBefore.Overall.MeanSlideCmPerFrame);
            Assert.LessOrEqual(r.SkateAfter.Overall.MeanSlideCmPerFrame, mocap);
        }

        [Test]
        public void Blend_OfASetWithItself_IsTheSet_AndTimingCombinesGeometrically()
        {
            MotionClip target = Clip("normal_003");
            SecondaryFeatureSet active = FeatureExtractor.Extract(Clip("active_001"), Neutrals.Value).Set;
            var noIk = new TranslationOptions { FootCorrection = false };
            TranslationResult single = StyleTranslator.Apply(Elderly.Value, target, noIk);
            TranslationResult halves = StyleTranslator.Apply(new[] { new WeightedFeatureSet(Elderly.Value, 0.5), new WeightedFeatureSet(Elderly.Value, 0.5) }, target, noIk);
            Assert.AreEqual(single.Clip.FrameCount, halves.Clip.FrameCount);
            // Float tables: the movement residual is added after the phase offsets, so two halves round once more than the
            // whole (float epsilon 6e-8 of channels up to ~100 degrees).
            for (int i = 0; i < single.Clip.Values.Length; i++) Assert.AreEqual(single.Clip.Values[i], halves.Clip.Values[i], 1e-5);

            TranslationResult mix = StyleTranslator.Apply(new[] { new WeightedFeatureSet(Elderly.Value, 0.5), new WeightedFeatureSet(active, 0.5) }, target, noIk);
            double expected = Math.Sqrt(Elderly.Value.Temporal.Ratio * active.Temporal.Ratio);
            Assert.AreEqual(expected, mix.PeriodRatio, 1e-12);
            Assert.AreEqual(Math.Sqrt(1 / (Elderly.Value.Temporal.SpeedRatio!.Value * active.Temporal.SpeedRatio!.Value)), mix.TimeScale, 1e-12);
        }

        [Test]
        public void MismatchedSkeleton_IsRejected()
        {
            MotionClip tiny = BvhReader.Parse(Tests.Motion.TinyBvh.Text, "tiny.bvh");
            var e = Assert.Throws<ArgumentException>(() => StyleTranslator.Apply(Elderly.Value, tiny))!;
            StringAssert.Contains("joints", e.Message);
        }

        [Test]
        public void AbsurdWeight_IsRejected()
        {
            var e = Assert.Throws<ArgumentOutOfRangeException>(() => StyleTranslator.Apply(Elderly.Value, Clip("normal_003"), new TranslationOptions { Weight = double.NaN }))!;
            Assert.AreEqual("Weight", e.ParamName);
        }

        static double Share(FootContacts c) => 0.5 * (c.Left.ContactFrameCount + c.Right.ContactFrameCount) / c.FrameCount;

        [Test]
        public void BlendingASetExtractedByCotw_IsRefusedUnderAuto_AndBlendsByPhaseWhenAsked()
        {
            MotionClip target = Clip("normal_003");
            SecondaryFeatureSet cotw = FeatureExtractor.Extract(Clip("active_001"), Neutrals.Value, new ExtractionOptions { Alignment = AlignmentMode.Cotw }).Set;
            Assert.AreEqual(AlignmentMode.Cotw, StyleTranslator.Apply(cotw, target).Alignment, "alone, Auto keeps the set's CoTW");
            var blend = new[] { new WeightedFeatureSet(Elderly.Value, 0.5), new WeightedFeatureSet(cotw, 0.5) };
            var e = Assert.Throws<ArgumentException>(() => StyleTranslator.Apply(blend, target))!;
            StringAssert.Contains("'dataset-2_walk_active_001' was extracted with CoTW alignment", e.Message);
            Assert.AreEqual("sets", e.ParamName);
            Assert.Throws<ArgumentException>(() => StyleTranslator.Apply(blend, target, new TranslationOptions { Alignment = AlignmentMode.Cotw }));
            Assert.AreEqual(AlignmentMode.Phase, StyleTranslator.Apply(blend, target, new TranslationOptions { Alignment = AlignmentMode.Phase }).Alignment);
        }
    }
}

using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Translation
{
    public class DofTranslatorTests
    {
        static DofMatrix Target(int frames)
        {
            var s = new[] { new double[frames], new double[frames] };
            for (int f = 0; f < frames; f++)
            {
                s[0][f] = Math.Sin(2 * Math.PI * f / 60.0);
                s[1][f] = 0.5 * Math.Cos(2 * Math.PI * f / 60.0);
            }
            return new DofMatrix(new[] { "dof0", "dof1" }, new[] { 1.0, 1.0 }, 60, s);
        }

        static GaitPhase Phase(int frames) => HumanoidGait.PhaseFromGoalHeights(Foot(frames, 0), Foot(frames, 0.5), 60)!;

        // Foot heights of a 1 Hz walk in humanoid units: each foot lifts 0.1 once per cycle.
        static double[] Foot(int frames, double offsetCycles)
        {
            var h = new double[frames];
            for (int f = 0; f < frames; f++) h[f] = 0.05 + 0.1 * Math.Max(0, Math.Sin(2 * Math.PI * (f / 60.0 - offsetCycles)));
            return h;
        }

        static SecondaryFeatureSet GaitSet(double temporal, double posture)
        {
            SecondaryFeatureSet set = Reports.SfSetReportTests.ValidSet(10, 2);
            set.Temporal.Ratio = temporal;
            var cyclePosture = new double[64][];
            var cycleMovement = new double[64][];
            for (int k = 0; k < 64; k++) { cyclePosture[k] = new[] { posture, 0.0 }; cycleMovement[k] = new double[2]; }
            set.Cycle = new CycleForm { Posture = cyclePosture, Movement = cycleMovement, StylePeriodSeconds = 1, NeutralPeriodSeconds = 1, Cycles = 3 };
            return set;
        }

        [Test]
        public void WeightZero_GivesTheTargetBack()
        {
            DofMatrix target = Target(241);
            DofTranslationResult r = DofTranslator.Apply(GaitSet(1.3, 0.4), target, Phase(241), new DofTranslationOptions { Weight = 0 });
            Assert.AreEqual(AlignmentMode.Phase, r.Alignment);
            Assert.AreEqual(241, r.Output.FrameCount);
            for (int f = 0; f < 241; f++) Assert.AreEqual(target.Signals[0][f], r.Output.Signals[0][f], 1e-9, $"frame {f}");
        }

        [Test]
        public void PhasePath_AddsThePosture_AndStretchesByTheTemporalRatio()
        {
            DofMatrix target = Target(241);
            DofTranslationResult r = DofTranslator.Apply(GaitSet(1.5, 0.4), target, Phase(241));
            Assert.AreEqual(361, r.Output.FrameCount, "(241 - 1) * 1.5 + 1");
            Assert.AreEqual(1.5, r.TimeScale, 1e-12);
            // Output frame 90 plays target frame 60 plus the constant posture offset 0.4 on dof0 only.
            Assert.AreEqual(60.0, r.TargetFrames[90], 1e-9);
            Assert.AreEqual(target.Signals[0][60] + 0.4, r.Output.Signals[0][90], 1e-6);
            Assert.AreEqual(target.Signals[1][60], r.Output.Signals[1][90], 1e-6);
        }

        // A backward target under a forward set: the same path and timing, only the posture at the direction rule's weight
        // (a constant cycle posture is its own phase mean), and the result says so.
        [Test]
        public void BackwardTarget_GetsThePostureAtTheRulesWeight_AndAWarning()
        {
            DofMatrix target = Target(241);
            DofTranslationResult r = DofTranslator.Apply(GaitSet(1.5, 0.4), target, Phase(241), new DofTranslationOptions { TargetTravel = TravelDirection.Backward });
            Assert.AreEqual(361, r.Output.FrameCount, "timing transfers");
            Assert.AreEqual(target.Signals[0][60] + 0.4 * MotionStyle.Core.Playback.DirectionRule.PostureOnlyWeight, r.Output.Signals[0][90], 1e-6);
            CollectionAssert.AreEqual(new[] { $"target walks backward; style from a forward walk: posture only ({MotionStyle.Core.Playback.DirectionRule.PostureOnlyWeight * 100:0} %)" }, r.Warnings);
            Assert.IsEmpty(DofTranslator.Apply(GaitSet(1.5, 0.4), target, Phase(241)).Warnings, "forward on forward");
        }

        [Test]
        public void CotwPath_AlignsToTheSetsNeutral_AndAddsPosture()
        {
            DofMatrix target = Target(121);
            SecondaryFeatureSet set = Reports.SfSetReportTests.ValidSet(121, 2);
            set.Temporal.Ratio = 1;
            for (int f = 0; f < 121; f++)
            {
                set.Neutral.Signals[f] = new[] { target.Signals[0][f], target.Signals[1][f] };
                set.Timeline.Posture[f] = new[] { 0.0, 0.25 };
            }
            DofTranslationResult r = DofTranslator.Apply(set, target);
            Assert.AreEqual(AlignmentMode.Cotw, r.Alignment);
            Assert.AreEqual(121, r.Output.FrameCount);
            for (int f = 0; f < 121; f += 10)
            {
                Assert.AreEqual(f, r.TargetFrames[f], 0.5, "the target is its own neutral: the warp is about the identity");
                Assert.AreEqual(target.Signals[1][f] + 0.25, r.Output.Signals[1][f], 0.02, $"frame {f}");
            }
        }

        [Test]
        public void TargetDofsTheSetLacks_AreCarriedOver()
        {
            var t = Target(121);
            var renamed = new DofMatrix(new[] { "dof0", "extra" }, t.Weights, t.FrameRate, t.Signals);
            DofTranslationResult r = DofTranslator.Apply(GaitSet(1, 0.4), renamed, Phase(121));
            CollectionAssert.AreEqual(new[] { "extra" }, r.UnstyledDofs);
            Assert.AreEqual(t.Signals[1][30], r.Output.Signals[1][30], 1e-9);
        }

        [Test]
        public void UnrelatedTarget_IsRejected()
        {
            var t = Target(121);
            var other = new DofMatrix(new[] { "x", "y" }, t.Weights, t.FrameRate, t.Signals);
            var e = Assert.Throws<ArgumentException>(() => DofTranslator.Apply(GaitSet(1, 0), other));
            StringAssert.Contains("shares no DOF", e!.Message);
        }

        [Test]
        public void PhaseAlignment_WithoutTargetPhase_IsRejected()
        {
            Assert.Throws<ArgumentException>(() => DofTranslator.Apply(GaitSet(1, 0), Target(121), null, new DofTranslationOptions { Alignment = AlignmentMode.Phase }));
        }

        // The DOF translation and the CLI's apply are one model: on the shipped elderly set and neutral normal_003 (encoded as the
        // translator encodes it), the DOF translation has the BVH translator's duration (1 / speed ratio), cadence and frames.
        [Test]
        public void DofTranslation_OfTheElderlySample_HasTheBvhTranslatorsTimingAndFrames()
        {
            string stem = System.IO.Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly");
            SecondaryFeatureSet set = SfSetJson.ReadFile(System.IO.File.Exists(stem + ".sfset") ? stem + ".sfset" : stem + ".sfset.json");
            MotionClip target = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_003.bvh"));
            EncodedMotion encoded = DofEncoder.Encode(target, SkeletonDescriptions.LayoutFor(set, target.Skeleton));
            DofTranslationResult styled = DofTranslator.Apply(set, encoded.Dofs, GaitAnalysis.TryPhase(target));
            TranslationResult applied = StyleTranslator.Apply(set, target, new TranslationOptions { FootCorrection = false, OutputFrameRate = set.Source.FrameRate });
            Assert.AreEqual(1 / set.Temporal.SpeedRatio!.Value, styled.TimeScale, 1e-12);
            Assert.AreEqual(applied.TimeScale, styled.TimeScale, 1e-12);
            Assert.AreEqual(set.Temporal.Ratio, styled.PeriodRatio, 1e-12);
            Assert.AreEqual(applied.Clip.FrameCount, styled.Output.FrameCount, "same frames at the analysis rate");
            // The BVH translator's DOFs are the DOF translation's, decoded into a clip: encoding that clip again gives them back.
            DofMatrix again = DofEncoder.Encode(applied.Clip, SkeletonDescriptions.LayoutFor(set, target.Skeleton)).Dofs;
            double worst = 0;
            for (int d = 0; d < again.DofCount; d++)
                for (int f = 0; f < again.FrameCount; f++) worst = Math.Max(worst, Math.Abs(again.Signals[d][f] - styled.Output.Signals[d][f]));
            TestContext.WriteLine($"largest DOF difference, DOF translation vs apply: {worst:E2} (degrees or cm)");
            // Measured 0.008: what decoding to Euler channels and encoding again costs (a different frame would differ by degrees).
            Assert.Less(worst, 0.05, "degrees/cm: the same frames up to the BVH decode/encode round trip");
        }

        // The DOF translation steps the model through StylePlayback.Step (the player's and the CLI's step); on the shipped elderly
        // set it gives, bit for bit, what the model advanced and sampled by hand at even steps gives (the loop the DOF translation
        // had before): the same weights, rates, clock and poses.
        [Test]
        public void DofTranslation_SteppedByStylePlayback_IsTheModelAdvancedByHand_BitForBit()
        {
            string stem = System.IO.Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly");
            SecondaryFeatureSet set = SfSetJson.ReadFile(System.IO.File.Exists(stem + ".sfset") ? stem + ".sfset" : stem + ".sfset.json");
            MotionClip target = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_003.bvh"));
            EncodedMotion encoded = DofEncoder.Encode(target, SkeletonDescriptions.LayoutFor(set, target.Skeleton));
            var phase = GaitAnalysis.TryPhase(target);
            const double weight = 0.8;
            DofTranslationResult styled = DofTranslator.Apply(set, encoded.Dofs, phase, new DofTranslationOptions { Weight = weight });

            BoundStyle style = BoundStyle.Bind(new[] { new WeightedFeatureSet(set, 1) }, encoded.Dofs, phase?.Phase, AlignmentMode.Auto, GaitDuration.Speed, 1, TravelDirection.Forward);
            StyleRates rates = style.Model.Rates(new ArrayBuffer<float>(style.Shares), (float)weight);
            double rate = style.Target.FrameRate;
            int m = Math.Max(2, (int)Math.Round(style.Model.DurationSeconds(rates) * rate) + 1);
            Assert.AreEqual(m, styled.Output.FrameCount);
            var slots = new float[DirectionFollower.SlotCount(style.Shares.Length)];
            style.NewFollower().Split(new ArrayBuffer<float>(style.Shares), new ArrayBuffer<float>(slots));
            var pose = new double[style.Target.DofCount];
            var clock = new StyleClock();
            for (int i = 0; i < m; i++)
            {
                if (i > 0) style.Model.Advance(ref clock, 1.0 / rate, rates);
                style.Model.Sample(clock, rates, out StyleFrame frame);
                style.Pose(frame, slots, (float)weight, pose);
                for (int d = 0; d < pose.Length; d++)
                    if (pose[d] != styled.Output.Signals[d][i]) Assert.Fail($"frame {i}, DOF {d}: {styled.Output.Signals[d][i]:R} instead of {pose[d]:R}");
                Assert.AreEqual(frame.PathFrame, styled.PathFrames[i], 0, $"path frame {i}");
            }
        }
    }
}

using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Tests;
using NUnit.Framework;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// The movement the cycle fold cannot hold (issue 12): a shipped walk (normal_001) made 1.25 times slower, its left
    /// shoulder raised 8 degrees and an 8 Hz, 4 degree wiggle planted on its left forearm, extracted against the shipped
    /// normal_001 and normal_002 and applied to normal_003. Before the residual the wiggle came back at 0.03 degrees.
    /// </summary>
    public class MovementResidualTests
    {
        const double Stretch = 1.25, ShoulderDegrees = 8, WiggleHz = 8, WiggleDegrees = 4;
        // The bar: at least half the planted amplitude (the seam blends and float tables cost a few per cent).
        const double MinRecoveredShare = 0.5;
        // Posture: within 1 degree of the planted 8 (1/8 of it; Euler channels of the output against log-map features).
        const double PostureToleranceDegrees = 1;
        // Temporal: the cycle ratio and the output's duration within 3 % of 1.25 (gait detection rounds to frames).
        const double TemporalTolerance = 0.03;

        static readonly Lazy<MotionClip> Target = new Lazy<MotionClip>(() => EvaluationTestClips.Load("normal_003"));
        static readonly Lazy<SecondaryFeatureSet> Wiggly = new Lazy<SecondaryFeatureSet>(() => Extract(wiggle: true));
        static readonly Lazy<SecondaryFeatureSet> Calm = new Lazy<SecondaryFeatureSet>(() => Extract(wiggle: false));

        static int Channel(Skeleton s, string joint) => s.RotationChannels(s.IndexOf(joint))[0];

        /// <summary>normal_001 slowed by <see cref="Stretch"/> (declared at a lower rate, resampled back), shoulder raised, forearm wiggling.</summary>
        static MotionClip Styled(bool wiggle)
        {
            MotionClip n = EvaluationTestClips.Normal1;
            var slow = new MotionClip("slow", n.Skeleton, n.FrameRate / Stretch, n.FrameCount, (double[])n.Values.Clone());
            MotionClip styled = ClipResampling.Resample(slow, n.FrameRate);
            int shoulder = Channel(n.Skeleton, "UpperArm_L"), forearm = Channel(n.Skeleton, "LowerArm_L");
            return EvaluationTestClips.Edited(styled, wiggle ? "wiggly" : "calm", (f, v) =>
            {
                v[shoulder] += ShoulderDegrees;
                if (wiggle) v[forearm] += WiggleDegrees * Math.Sin(2 * Math.PI * WiggleHz * f / n.FrameRate);
            });
        }

        static SecondaryFeatureSet Extract(bool wiggle, bool residual = true) =>
            FeatureExtractor.Extract(Styled(wiggle), new[] { EvaluationTestClips.Normal1, EvaluationTestClips.Normal2 },
                new ExtractionOptions { MovementResidual = residual }).Set;

        static double[] ChannelTrack(MotionClip clip, int channel)
        {
            var x = new double[clip.FrameCount];
            for (int f = 0; f < x.Length; f++) x[f] = clip[f, channel];
            return x;
        }

        /// <summary>Amplitude of the <paramref name="hz"/> component of <paramref name="x"/> (a lock-in: projection on sine and cosine).</summary>
        static double Amplitude(double[] x, double rate, double hz)
        {
            double s = 0, c = 0;
            for (int f = 0; f < x.Length; f++)
            {
                double a = 2 * Math.PI * hz * f / rate;
                s += x[f] * Math.Sin(a);
                c += x[f] * Math.Cos(a);
            }
            return 2 * Math.Sqrt(s * s + c * c) / x.Length;
        }

        // The wiggle the translation put on the forearm: the wiggly set's output minus the calm set's (the same timing and posture).
        static double RecoveredAmplitude(TranslationResult wiggly, TranslationResult calm)
        {
            int forearm = Channel(Target.Value.Skeleton, "LowerArm_L");
            double[] a = ChannelTrack(wiggly.Clip, forearm), b = ChannelTrack(calm.Clip, forearm);
            Assert.AreEqual(a.Length, b.Length, "both sets share timing");
            var d = new double[a.Length];
            for (int f = 0; f < d.Length; f++) d[f] = a[f] - b[f];
            return Amplitude(d, wiggly.Clip.FrameRate, WiggleHz);
        }

        [Test]
        public void PlantedWiggle_ComesBack_WithPostureAndTemporalKept()
        {
            SecondaryFeatureSet set = Wiggly.Value;
            Assert.IsNotNull(set.Residual, "the wiggle is kept beside the cycle form");
            var options = new TranslationOptions { FootCorrection = false };
            TranslationResult wiggly = StyleTranslator.Apply(set, Target.Value, options);
            TranslationResult calm = StyleTranslator.Apply(Calm.Value, Target.Value, options);
            double recovered = RecoveredAmplitude(wiggly, calm);

            MotionClip target = Target.Value;
            int shoulder = Channel(target.Skeleton, "UpperArm_L");
            double raised = Mean(ChannelTrack(wiggly.Clip, shoulder)) - Mean(ChannelTrack(target, shoulder));
            double seconds = (wiggly.Clip.FrameCount - 1) / wiggly.Clip.FrameRate, targetSeconds = (target.FrameCount - 1) / target.FrameRate;
            TestContext.WriteLine($"kept DOFs {set.Residual!.Dofs.Length} of {set.DofCount}; wiggle {recovered:F2} of {WiggleDegrees} deg; shoulder +{raised:F2} deg; "
                + $"temporal {set.Temporal.Ratio:F3}, duration x{seconds / targetSeconds:F3}");
            Assert.GreaterOrEqual(recovered, MinRecoveredShare * WiggleDegrees, "8 Hz wiggle amplitude, degrees");
            Assert.AreEqual(ShoulderDegrees, raised, PostureToleranceDegrees, "shoulder posture, degrees");
            Assert.AreEqual(Stretch, set.Temporal.Ratio, TemporalTolerance * Stretch, "cycle ratio");
            Assert.AreEqual(Stretch, seconds / targetSeconds, TemporalTolerance * Stretch, "output duration over the target's");
        }

        // What the test above guards against: with the cycle form alone the wiggle is folded away (the issue measured 0.03 deg).
        [Test]
        public void WithoutTheResidual_TheWiggleIsFoldedAway()
        {
            var options = new TranslationOptions { FootCorrection = false };
            SecondaryFeatureSet set = Extract(wiggle: true, residual: false);
            Assert.IsNull(set.Residual);
            double recovered = RecoveredAmplitude(StyleTranslator.Apply(set, Target.Value, options), StyleTranslator.Apply(Calm.Value, Target.Value, options));
            TestContext.WriteLine($"cycle form alone: wiggle {recovered:F3} of {WiggleDegrees} deg");
            // A tenth of the bar above: the fold keeps only what repeats every step.
            Assert.Less(recovered, 0.1 * MinRecoveredShare * WiggleDegrees, "8 Hz wiggle amplitude without the residual, degrees");
        }

        [TestCase(60, 0.3)]
        [TestCase(30, 0.0)]
        public void Runtime_MatchesOffline_WithTheResidual(double fps, double jitter)
        {
            var options = new TranslationOptions { FootCorrection = false, OutputFrameRate = fps };
            var sets = new[] { new WeightedFeatureSet(Wiggly.Value, 1) };
            TranslationResult offline = StyleTranslator.Apply(sets, Target.Value, options);
            TranslationResult runtime = StyleTranslator.ApplyRuntime(sets, Target.Value, options, fps, jitter, seed: 3);
            TranslationResult calm = StyleTranslator.ApplyRuntime(new[] { new WeightedFeatureSet(Calm.Value, 1) }, Target.Value, options, fps, jitter, seed: 3);
            double error = BodyFrameError.Measure(runtime.Clip, offline.Clip, new BodyFrameErrorOptions { Alignment = TimeAlignment.None, MatchCycles = false }).MeanCm;
            double recovered = RecoveredAmplitude(runtime, calm);
            TestContext.WriteLine($"{fps} fps, jitter {jitter}: runtime vs offline {error:F4} cm; runtime wiggle {recovered:F2} deg");
            // As RuntimeApplicationTests: only where the frames fall in time separates the two.
            Assert.Less(error, 0.3, "mean body-frame error, cm");
            Assert.GreaterOrEqual(recovered, MinRecoveredShare * WiggleDegrees, "8 Hz wiggle amplitude at run time, degrees");
        }

        [Test]
        public void IntensityZero_GivesTheNeutralBackExactly()
        {
            MotionClip target = Target.Value;
            foreach (bool runtime in new[] { false, true })
            {
                var options = new TranslationOptions { Weight = 0, FootCorrection = false };
                var sets = new[] { new WeightedFeatureSet(Wiggly.Value, 1) };
                TranslationResult r = runtime ? StyleTranslator.ApplyRuntime(sets, target, options) : StyleTranslator.Apply(sets, target, options);
                Assert.AreEqual(target.FrameCount, r.Clip.FrameCount);
                // Round-off of the DOF encoding and decoding only.
                Assert.Less(PoseDistance.Largest(target, r.Clip), 1e-6, runtime ? "runtime, cm" : "offline, cm");
            }
        }

        static double Mean(double[] x)
        {
            double s = 0;
            foreach (double v in x) s += v;
            return s / x.Length;
        }
    }
}

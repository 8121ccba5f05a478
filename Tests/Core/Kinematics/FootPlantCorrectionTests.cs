using System;
using System.Linq;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    public class FootPlantCorrectionTests
    {
        const double LengthToleranceCm = 1e-6;  // only rotations of leg joints change; lengths move by rounding alone
        const double Rounding = 1e-9;

        public enum Skate { HipsDrift, LegSwayRotation }

        // The real neutral made to skate. HipsDrift: the Hips slide sideways 0.4 cm per frame while a foot is
        // planted (12 cm/s, under the contact speed threshold), so both stance feet skate with the body. Only steps
        // within a contact drift: a touch-down frame's step is the landing, not skate, in the metric too.
        // LegSwayRotation: each thigh's channels get a 4 degree, 1.3 Hz sway, out of phase between the legs, so
        // each stance foot skates differently and the root alone cannot fix it.
        const double DriftPerFrameCm = 0.4;

        static MotionClip Skating(MotionClip neutral, FootContacts contacts, Skate kind)
        {
            MotionClip clip = neutral.WithName(neutral.Name + "_skating_" + kind);
            Skeleton s = clip.Skeleton;
            if (kind == Skate.HipsDrift)
            {
                int x = s.PositionChannel(s.IndexOf("Hips"), 0);
                double drift = 0;
                for (int f = 0; f < clip.FrameCount; f++)
                {
                    if (f > 0 && (Held(contacts.Left, f) || Held(contacts.Right, f))) drift += DriftPerFrameCm;
                    clip.Values[f * clip.ChannelCount + x] += drift;
                }
            }
            else
            {
                foreach (var (joint, phase) in new[] { ("UpperLeg_L", 0.0), ("UpperLeg_R", Math.PI) })
                {
                    ReadOnlySpan<int> rotations = s.RotationChannels(s.IndexOf(joint));
                    for (int f = 0; f < clip.FrameCount; f++)
                    {
                        double sway = 4 * Math.Sin(2 * Math.PI * 1.3 * f / clip.FrameRate + phase);
                        clip.Values[f * clip.ChannelCount + rotations[0]] += sway;
                        clip.Values[f * clip.ChannelCount + rotations[2]] += 0.5 * sway;
                    }
                }
            }
            return clip;
        }

        [TestCase(Skate.HipsDrift)]
        [TestCase(Skate.LegSwayRotation)]
        public void Apply_SkatingClip_RemovesSkate_KeepsBonesAndRootPathSmooth(Skate kind)
        {
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(neutral, legs);
            MotionClip skating = Skating(neutral, contacts, kind);

            MotionClip corrected = FootPlantCorrection.Apply(skating, legs, contacts);

            SkateReport own = SkateMetric.Measure(neutral, legs, contacts);
            SkateReport before = SkateMetric.Measure(skating, legs, contacts);
            SkateReport after = SkateMetric.Measure(corrected, legs, contacts);
            TestContext.WriteLine($"real neutral: {own.Overall}\nskating ({kind}): {before.Overall}\ncorrected: {after.Overall}");
            Assert.That(after.Overall.MeanSlideCmPerFrame, Is.LessThanOrEqualTo(0.5 * before.Overall.MeanSlideCmPerFrame));
            Assert.That(after.Overall.MeanSlideCmPerFrame, Is.LessThanOrEqualTo(own.Overall.MeanSlideCmPerFrame));
            Assert.That(after.Overall.MaxSlideCmPerFrame, Is.LessThanOrEqualTo(own.Overall.MaxSlideCmPerFrame));

            AssertBoneLengthsKept(corrected, legs);
            // The root takes the stance feet's skate as it comes, one frame late and unlimited (RootSkateCorrection): a
            // corrected root step exceeds the input's largest by at most the largest skate step it takes
            // (LegSwayRotation: 5.86 -> 6.30 cm, its stance feet skating up to 2.24 cm a frame).
            double stepBefore = MaxRootStep(skating), stepAfter = MaxRootStep(corrected);
            TestContext.WriteLine($"largest root step: {stepBefore:F3} cm before, {stepAfter:F3} cm after; largest skate step {before.Overall.MaxSlideCmPerFrame:F3} cm");
            Assert.That(stepAfter, Is.LessThanOrEqualTo(stepBefore + before.Overall.MaxSlideCmPerFrame + Rounding));
        }

        [Test]
        public void Apply_RootCorrection_TakesTheCommonDriftOutOfTheRoot()
        {
            // The drift moves the body with both feet; the legs cannot absorb a metre of it, the root must. So the
            // corrected skating root follows the corrected neutral's root, whatever the drift added: within one frame's
            // drift (the root takes the skate a frame after the feet measured it, as the player's root motion does).
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(neutral, legs);
            MotionClip skating = Skating(neutral, contacts, Skate.HipsDrift);
            double drift = MaxRootShift(neutral, skating);
            double residual = MaxRootShift(FootPlantCorrection.Apply(neutral, legs, contacts), FootPlantCorrection.Apply(skating, legs, contacts));
            TestContext.WriteLine($"drift added to the root: up to {drift:F1} cm; corrected roots differ by up to {residual:F3} cm");
            Assert.That(drift, Is.GreaterThan(50));
            Assert.That(residual, Is.LessThan(DriftPerFrameCm + 0.05), "one frame's drift, the root's lag");
        }

        [Test]
        public void Apply_KeepsAnkleWorldOrientation_AndTouchesOnlyRootAndLegChannels()
        {
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(neutral, legs);
            MotionClip skating = Skating(neutral, contacts, Skate.LegSwayRotation);
            MotionClip corrected = FootPlantCorrection.Apply(skating, legs, contacts);

            Skeleton s = neutral.Skeleton;
            int hips = s.IndexOf("Hips");
            var changed = new[] { legs.Left.Hip, legs.Left.Knee, legs.Left.Ankle, legs.Right.Hip, legs.Right.Knee, legs.Right.Ankle };
            for (int j = 0; j < s.JointCount; j++)
            {
                if (changed.Contains(j)) continue;
                for (int c = 0; c < s.Joints[j].Channels.Length; c++)
                {
                    bool rootPosition = j == hips && !s.Joints[j].Channels[c].IsRotation();
                    if (rootPosition) continue;
                    int channel = s.Joints[j].FirstChannel + c;
                    for (int f = 0; f < neutral.FrameCount; f++)
                        Assert.That(corrected[f, channel], Is.EqualTo(skating[f, channel]), $"{s.ChannelName(channel)} frame {f}");
                }
            }

            var p0 = new Vec3[s.JointCount]; var q0 = new Quat[s.JointCount];
            var p1 = new Vec3[s.JointCount]; var q1 = new Quat[s.JointCount];
            // The foot keeps its animated world orientation except for a turn about the world vertical: while the toe
            // carries a flat foot, the foot is turned about it so the heel holds too (PlantSchedule.FootYaw).
            double worstTilt = 0, worstTurn = 0;
            for (int f = 0; f < neutral.FrameCount; f++)
            {
                ForwardKinematics.World(s, skating.Frame(f), p0, q0);
                ForwardKinematics.World(s, corrected.Frame(f), p1, q1);
                for (int leg = 0; leg < 2; leg++)
                {
                    Quat change = q1[legs[leg].Ankle] * q0[legs[leg].Ankle].Conjugate();
                    worstTilt = Math.Max(worstTilt, Math.Max(Math.Abs(change.X), Math.Abs(change.Z)));
                    worstTurn = Math.Max(worstTurn, Quat.AngleBetween(q0[legs[leg].Ankle], q1[legs[leg].Ankle]));
                }
            }
            TestContext.WriteLine($"largest foot turn about the vertical: {worstTurn:F3} rad");
            Assert.That(worstTilt, Is.LessThan(1e-9), "the foot's pitch and roll are the animation's (the change is about Y only)");
            // Measured 0.19 rad (11 degrees) on this skating clip (2026-12-17): the turn undoes the foot's own yaw while both
            // its points are down, plus the injected sway. A bound, so a runaway turn (a degenerate foot vector) fails.
            Assert.That(worstTurn, Is.LessThan(0.25), "foot turn, radians");
        }

        [Test]
        public void Apply_WritesContinuousEulerChannels()
        {
            // The input thighs wrap at +-180 degrees; the output is decoded frame to frame and must not.
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(neutral, legs);
            MotionClip corrected = FootPlantCorrection.Apply(Skating(neutral, contacts, Skate.HipsDrift), legs, contacts);
            double inputJump = 0, outputJump = 0;
            for (int leg = 0; leg < 2; leg++)
                foreach (int joint in new[] { legs[leg].Hip, legs[leg].Knee, legs[leg].Ankle })
                    foreach (int channel in neutral.Skeleton.RotationChannels(joint).ToArray())
                        for (int f = 1; f < neutral.FrameCount; f++)
                        {
                            inputJump = Math.Max(inputJump, Math.Abs(neutral[f, channel] - neutral[f - 1, channel]));
                            outputJump = Math.Max(outputJump, Math.Abs(corrected[f, channel] - corrected[f - 1, channel]));
                        }
            TestContext.WriteLine($"largest frame-to-frame leg angle change: input {inputJump:F1} deg, output {outputJump:F1} deg");
            Assert.That(inputJump, Is.GreaterThan(180), "the input does wrap");
            Assert.That(outputJump, Is.LessThan(45));
        }

        [Test]
        public void Apply_SurvivesBvhRoundTrip()
        {
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(neutral, legs);
            MotionClip corrected = FootPlantCorrection.Apply(Skating(neutral, contacts, Skate.LegSwayRotation), legs, contacts);
            MotionClip reread = BvhReader.Parse(BvhWriter.Write(corrected), "corrected.bvh");
            Assert.AreEqual(SkateMetric.Measure(corrected, legs, contacts).Overall.MeanSlideCmPerFrame,
                SkateMetric.Measure(reread, legs, contacts).Overall.MeanSlideCmPerFrame, Rounding);
        }

        [Test]
        public void Apply_RealNeutral_RemovesItsOwnSkate()
        {
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(neutral, legs);
            MotionClip corrected = FootPlantCorrection.Apply(neutral, legs, contacts);
            SkateReport before = SkateMetric.Measure(neutral, legs, contacts), after = SkateMetric.Measure(corrected, legs, contacts);
            TestContext.WriteLine($"{neutral.Name}\nbefore: {before.Overall}\nafter:  {after.Overall}\nroot moved up to {MaxRootShift(neutral, corrected):F2} cm");
            Assert.That(after.Overall.MeanSlideCmPerFrame, Is.LessThan(0.1 * before.Overall.MeanSlideCmPerFrame));
            AssertBoneLengthsKept(corrected, legs);
        }

        [Test]
        public void Apply_RootOffsetDecay_BoundsRootDrift()
        {
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(neutral, legs);
            MotionClip held = FootPlantCorrection.Apply(neutral, legs, contacts);
            MotionClip decayed = FootPlantCorrection.Apply(neutral, legs, contacts, new CorrectionOptions { RootOffsetDecaySeconds = 0.5 });
            double heldShift = MaxRootShift(neutral, held), decayedShift = MaxRootShift(neutral, decayed);
            SkateReport after = SkateMetric.Measure(decayed, legs, contacts);
            TestContext.WriteLine($"root shift: held {heldShift:F2} cm, decaying (0.5 s) {decayedShift:F2} cm; skate with decay: {after.Overall}");
            Assert.That(decayedShift, Is.LessThan(0.5 * heldShift));
            Assert.That(after.Overall.MeanSlideCmPerFrame, Is.LessThan(SkateMetric.Measure(neutral, legs, contacts).Overall.MeanSlideCmPerFrame));
        }

        [Test]
        public void Apply_WithoutContacts_KeepsThePose()
        {
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            var none = new FootContactTrack(new bool[neutral.FrameCount]);
            var contacts = new FootContacts(none, none, neutral.FrameRate, 0, 0);
            MotionClip corrected = FootPlantCorrection.Apply(neutral, legs, contacts);
            Assert.That(PoseDistance.Largest(neutral, corrected), Is.LessThan(1e-9));
        }

        [Test]
        public void Apply_ContactsOfAnotherLength_Throws()
        {
            MotionClip neutral = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(neutral.Skeleton);
            var track = new FootContactTrack(new bool[10]);
            var e = Assert.Throws<ArgumentException>(() => FootPlantCorrection.Apply(neutral, legs, new FootContacts(track, track, 30, 0, 0)));
            Assert.That(e!.ParamName, Is.EqualTo("contacts"));
        }

        static bool Held(FootContactTrack foot, int f) => foot.InContact[f] && foot.InContact[f - 1];

        static void AssertBoneLengthsKept(MotionClip clip, LegRig legs)
        {
            Vec3[] p = ForwardKinematics.WorldPositions(clip);
            int n = clip.Skeleton.JointCount;
            double worst = 0;
            for (int f = 0; f < clip.FrameCount; f++)
                for (int leg = 0; leg < 2; leg++)
                {
                    LegJoints l = legs[leg];
                    worst = Math.Max(worst, Math.Abs(Vec3.Distance(p[f * n + l.Hip], p[f * n + l.Knee]) - l.UpperLengthCm));
                    worst = Math.Max(worst, Math.Abs(Vec3.Distance(p[f * n + l.Knee], p[f * n + l.Ankle]) - l.LowerLengthCm));
                }
            TestContext.WriteLine($"largest leg bone length change: {worst:E2} cm");
            Assert.That(worst, Is.LessThan(LengthToleranceCm));
        }

        static double MaxRootStep(MotionClip clip)
        {
            Vec3[] p = ForwardKinematics.WorldPositions(clip);
            int n = clip.Skeleton.JointCount, hips = clip.Skeleton.IndexOf("Hips");
            double worst = 0;
            for (int f = 1; f < clip.FrameCount; f++) worst = Math.Max(worst, Vec3.Distance(p[f * n + hips], p[(f - 1) * n + hips]));
            return worst;
        }

        static double MaxRootShift(MotionClip a, MotionClip b)
        {
            int hips = a.Skeleton.IndexOf("Hips"), n = a.Skeleton.JointCount;
            Vec3[] pa = ForwardKinematics.WorldPositions(a), pb = ForwardKinematics.WorldPositions(b);
            double worst = 0;
            for (int f = 0; f < a.FrameCount; f++) worst = Math.Max(worst, Vec3.Distance(pa[f * n + hips], pb[f * n + hips]));
            return worst;
        }
    }
}

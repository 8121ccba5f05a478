#nullable enable
using System;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Tests;
using MotionStyle.Authoring.Translation;
using NUnit.Framework;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// The runtime path (<see cref="StyleTranslator.ApplyRuntime"/>, what <c>apply --runtime</c> and the Unity player step)
    /// follows the direction the body travels frame by frame, on a constructed clip that walks forward, then backward
    /// (<see cref="TurnAroundClip"/>): a forward-walk style plays whole while the body walks forward and only its posture
    /// (<see cref="DirectionRule"/>) once it walks backward, cross-faded without a jump.
    /// </summary>
    public class DirectionFollowingTests
    {
        const double Fps = 30;
        // The follower's output is the same computation as a reference's where the split is all on one table (the other
        // slot's weight is exactly 0 and skipped); what could differ is float summation, far below a micrometre.
        const double SameComputationCm = 1e-4;
        // After the body reverses, the smoothed velocity (0.5 s time constant) must turn past 145 degrees at 25 cm/s:
        // within 1.5 s at this clip's 120 cm/s backward speed.
        const double MaxSwitchLagSeconds = 1.5;
        // What the cross-fade may add to a frame's move beyond the larger of the two applications' own: the tables'
        // difference times the fade's steepest step (1.5 dt / 0.4 s, an eighth at 30 fps). Measured: 0.10 cm; allowed half a
        // centimetre, under a twentieth of the walk's own largest frame-to-frame move here (13 cm, a hand at 30 fps).
        const double MaxFadeExcessCm = 0.5;

        [Test]
        public void ForwardThenBackward_FullThenPostureOnly_WithoutAJump()
        {
            string dir = Path.Combine(TestData.RequireSharedData(), "bandai-namco-1");
            MotionClip target = TurnAroundClip.Build(dir, out int backwardStart);
            Assert.IsTrue(TravelDirections.TryHeadingVelocities(target, out double[] forward, out _));
            Assert.Greater(forward.Take(backwardStart).Average(), 100, "the first part walks forward, cm/s");
            Assert.AreEqual(-TurnAroundClip.BackwardCmPerSecond(dir), forward.Skip(backwardStart + TurnAroundClip.VelocityBlendFrames).Average(), 10, "the second walks backward, cm/s");
            Assert.AreEqual(TravelDirection.Forward, TravelDirections.Classify(target), "as a whole the clip travels forward");

            MotionClip[] neutrals = { BvhReader.ReadFile(Path.Combine(dir, "dataset-1_walk_normal_001.bvh")), BvhReader.ReadFile(Path.Combine(dir, "dataset-1_walk_normal_002.bvh")) };
            SecondaryFeatureSet set = FeatureExtractor.Extract(BvhReader.ReadFile(Path.Combine(dir, "dataset-1_walk_angry_001.bvh")), neutrals).Set;
            // References on the same clip and clock: the whole set throughout (a set of no direction is never cut down),
            // and the posture-only table throughout (what the rule tabulates, as DirectionTransferStudyTests shows).
            SecondaryFeatureSet full = DirectionTransferStudy.Copy(set, TravelDirection.InPlace);
            var w = DirectionRule.PostureOnlyWeight;
            SecondaryFeatureSet postureOnly = DirectionTransferStudy.MeanPoseSet(set, new DirectionTransferStudy.Candidate(w, w), TravelDirection.InPlace);
            // Retimed by the cadence: since the neutrals' travel is read from the joint that carries it (walk_normal_002 on
            // joint_Root), the set has a speed ratio, and the speed-based duration (the target's path at the style's speed)
            // would end this there-and-back clip before its backward part; the test is about the direction.
            var options = new TranslationOptions { FootCorrection = false, GaitDuration = GaitDuration.Cadence };
            TranslationResult Run(SecondaryFeatureSet s) => StyleTranslator.ApplyRuntime(new[] { new WeightedFeatureSet(s, 1) }, target, options, Fps, 0.3, seed: 3);
            TranslationResult followed = Run(set), fullRun = Run(full), postureRun = Run(postureOnly);

            TestContext.WriteLine("direction changes: " + string.Join(", ", followed.DirectionChanges.Select((d, i) => $"{followed.DirectionChangeSeconds[i]:F2} s {d}")));
            CollectionAssert.AreEqual(new[] { TravelDirection.Backward }, followed.DirectionChanges, "one change, to backward");
            CollectionAssert.AreEqual(new[] { DirectionRule.Note(TravelDirection.Forward, TravelDirection.Backward) }, followed.Warnings, "the result says what was left out");
            double switchAt = followed.DirectionChangeSeconds[0];
            Assert.AreEqual(followed.Clip.FrameCount, fullRun.Clip.FrameCount, "one clock");
            Assert.AreEqual(followed.Clip.FrameCount, postureRun.Clip.FrameCount, "one clock");

            var body = BodyFrame.For(target.Skeleton);
            int joints = body.Joints.Length, frames = followed.Clip.FrameCount;
            Vec3[] a = body.Positions(followed.Clip), f = body.Positions(fullRun.Clip), p = body.Positions(postureRun.Clip);
            double reversal = ReversalSeconds(followed.Clip);
            TestContext.WriteLine($"body reverses at {reversal:F2} s of output; direction switches at {switchAt:F2} s; {frames} frames");
            Assert.That(switchAt, Is.InRange(reversal, reversal + MaxSwitchLagSeconds), "the switch follows the body's reversal");

            // Uniform output frames resample the played (jittered) ones: a frame is pure once both played frames around it are.
            double margin = 1.3 / Fps, fadeEnd = switchAt + DirectionFollower.DefaultFadeSeconds;
            double forwardDiff = 0, backwardDiff = 0, maxJump = 0, maxOwn = 0, maxExcess = double.NegativeInfinity;
            for (int k = 0; k < frames; k++)
            {
                double t = k / Fps;
                if (t < switchAt - margin) forwardDiff = Math.Max(forwardDiff, MaxDistance(a, f, k, k, joints));
                if (t > fadeEnd + margin) backwardDiff = Math.Max(backwardDiff, MaxDistance(a, p, k, k, joints));
                if (k > 0 && t > switchAt - 2 * margin && t < fadeEnd + 2 * margin)
                {
                    double jump = MaxDistance(a, a, k, k - 1, joints), own = Math.Max(MaxDistance(f, f, k, k - 1, joints), MaxDistance(p, p, k, k - 1, joints));
                    maxJump = Math.Max(maxJump, jump);
                    maxOwn = Math.Max(maxOwn, own);
                    maxExcess = Math.Max(maxExcess, jump - own);
                }
            }
            TestContext.WriteLine($"forward part vs full: {forwardDiff:E2} cm; backward part vs posture only: {backwardDiff:E2} cm; " +
                                  $"largest frame-to-frame move through the switch {maxJump:F2} cm, the references' own {maxOwn:F2} cm; " +
                                  $"frame by frame at most {maxExcess:F3} cm more than the larger of the two");
            Assert.Less(forwardDiff, SameComputationCm, "before the switch: the full application");
            Assert.Less(backwardDiff, SameComputationCm, "after the fade: the posture-only application");
            Assert.LessOrEqual(maxJump, maxOwn, "no frame moves more than either application's own motion through the switch");
            Assert.Less(maxExcess, MaxFadeExcessCm, "frame by frame, the fade adds at most this to the larger own move, cm");
        }

        // When the output's hips are farthest along the walk's axis (world Z): where the body turns from forward to backward.
        static double ReversalSeconds(MotionClip clip)
        {
            int hips = clip.Skeleton.IndexOf("Hips"), joints = clip.Skeleton.JointCount, farthest = 0;
            Vec3[] world = ForwardKinematics.WorldPositions(clip);
            for (int k = 1; k < clip.FrameCount; k++)
                if (world[k * joints + hips].Z > world[farthest * joints + hips].Z) farthest = k;
            return farthest / clip.FrameRate;
        }

        // Largest distance between joint positions of frame i in x and frame j in y, cm.
        static double MaxDistance(Vec3[] x, Vec3[] y, int i, int j, int joints)
        {
            double max = 0;
            for (int n = 0; n < joints; n++) max = Math.Max(max, (x[i * joints + n] - y[j * joints + n]).Length);
            return max;
        }
    }
}

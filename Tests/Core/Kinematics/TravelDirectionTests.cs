#nullable enable
using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// The direction-of-travel classifier on a shipped forward walk and on that walk changed exactly: played backward
    /// (frames reversed), its facing turned a quarter about the vertical with the path kept (a strafe), the whole take
    /// turned (path and facing, so still forward) and its root held still (in place).
    /// </summary>
    public class TravelDirectionTests
    {
        // How far the measured angle of a straight take may sit from its exact value, degrees: the Bandai walks sway
        // sideways about 3 cm per step over 100+ cm of travel per second, and their path is not exactly straight
        // (dataset-1 forward neutrals measure -3.0 and +2.2 degrees); 10 degrees is well inside the 45-degree sectors.
        const double AngleToleranceDegrees = 10;

        static MotionClip Walk => KinematicsTestData.Clip(KinematicsTestData.Neutral);

        [Test]
        public void ShippedWalk_IsForward()
        {
            TravelDirection d = TravelDirections.Classify(Walk, out double angle, out double speed);
            TestContext.WriteLine($"{Walk.Name}: {d}, {angle:F2} deg, {speed:F1} cm/s");
            Assert.AreEqual(TravelDirection.Forward, d);
            Assert.AreEqual(0, angle, AngleToleranceDegrees);
            Assert.Greater(speed, 50, "a walk covers well over 50 cm/s");
        }

        [Test]
        public void PlayedBackward_IsBackward_AtTheSameSpeed()
        {
            TravelDirections.Classify(Walk, out _, out double forwardSpeed);
            MotionClip reversed = Reverse(Walk);
            TravelDirection d = TravelDirections.Classify(reversed, out double angle, out double speed);
            TestContext.WriteLine($"reversed: {d}, {angle:F2} deg, {speed:F1} cm/s");
            Assert.AreEqual(TravelDirection.Backward, d);
            Assert.AreEqual(180, Math.Abs(angle), AngleToleranceDegrees);
            // The same frames in reverse order: the same displacements, negated, summed in the same heading frames.
            Assert.AreEqual(forwardSpeed, speed, 1e-9 * forwardSpeed);
        }

        // Facing turned by +90 degrees about Y (counter-clockwise seen from above: +Z facing becomes +X) while the path stays:
        // the body's left is then the old -Z, so travelling +Z goes to its right; -90 degrees to its left.
        [TestCase(90, TravelDirection.Right, -90)]
        [TestCase(-90, TravelDirection.Left, 90)]
        public void FacingTurnedAQuarter_PathKept_IsSideways(double degrees, TravelDirection expected, double expectedAngle)
        {
            MotionClip turned = Turn(Walk, degrees, keepPath: true);
            TravelDirection d = TravelDirections.Classify(turned, out double angle, out _);
            TestContext.WriteLine($"facing {degrees:+0;-0} deg: {d}, {angle:F2} deg");
            Assert.AreEqual(expected, d);
            Assert.AreEqual(expectedAngle, angle, AngleToleranceDegrees);
        }

        // Frame by frame on the same constructed strafe: the tracker, started forward (a blend tree coming out of a forward
        // walk), turns to the sideways direction within a second and holds it for the rest of the take; and a forward set
        // keeps its full transfer there (DirectionRule: quarter turns transfer whole).
        [TestCase(90, TravelDirection.Right)]
        [TestCase(-90, TravelDirection.Left)]
        public void FacingTurnedAQuarter_FollowedPerFrame_IsSideways_AndGetsTheFullTransfer(double degrees, TravelDirection expected)
        {
            MotionClip turned = Turn(Walk, degrees, keepPath: true);
            Assert.IsTrue(TravelDirections.TryHeadingVelocities(turned, out double[] forward, out double[] left));
            var tracker = new TravelTracker(TravelDirection.Forward);
            int settled = (int)Math.Ceiling(turned.FrameRate); // a second
            for (int f = 0; f < turned.FrameCount; f++)
            {
                tracker.Step(1 / turned.FrameRate, forward[f], left[f]);
                if (f >= settled) Assert.AreEqual(expected, tracker.Direction, $"frame {f}");
            }
            Assert.AreEqual(DirectionTransfer.Full, DirectionRule.For(TravelDirection.Forward, tracker.Direction));
        }

        // The standing threshold scales with the rig: a backward walk at 0.4 m/s (40 cm/s, above the 25 cm/s of a 90 cm leg)
        // turns a metre rig's tracker round; without the scale 0.4 units/s read as standing and nothing changed.
        [Test]
        public void Tracker_InMetres_FollowsTheWalkItFollowsInCentimetres()
        {
            var cm = new TravelTracker(TravelDirection.Forward);
            var m = new TravelTracker(TravelDirection.Forward, 0.01);
            for (int f = 0; f < 60; f++)
            {
                cm.Step(1 / 30.0, -40, 0);
                m.Step(1 / 30.0, -0.4, 0);
            }
            Assert.AreEqual(TravelDirection.Backward, cm.Direction, "cm");
            Assert.AreEqual(TravelDirection.Backward, m.Direction, "m");
            Assert.Throws<ArgumentException>(() => new TravelTracker(TravelDirection.Forward, 0));
        }

        // The whole clip's measure is the mean of the per-frame velocities: the same steps.
        [Test]
        public void PerFrameVelocities_AverageToTheWholeClipsSpeed()
        {
            TravelDirections.Classify(Walk, out double angle, out double speed);
            Assert.IsTrue(TravelDirections.TryHeadingVelocities(Walk, out double[] forward, out double[] left));
            double f = 0, l = 0;
            for (int k = 0; k + 1 < forward.Length; k++) { f += forward[k]; l += left[k]; } // the last frame repeats the last step
            f /= forward.Length - 1;
            l /= forward.Length - 1;
            Assert.AreEqual(speed, Math.Sqrt(f * f + l * l), 1e-9 * speed, "cm/s");
            Assert.AreEqual(angle, Math.Atan2(l, f) * 180 / Math.PI, 1e-9);
        }

        // The tracker decides without the angle while the velocity is certainly inside its direction's sector; frame by
        // frame it must give what the documented steps give (smooth, then classify the angle with hysteresis): a velocity
        // turning slowly round and lingering on every sector edge (within 1e-13 to 1 degree of it), at speeds on both sides
        // of the 25 cm/s minimum, with steps of two lengths.
        [Test]
        public void Tracker_DecidesAsTheSmoothedAngleDoes_FrameByFrame()
        {
            var random = new Random(20261224);
            var tracker = new TravelTracker(TravelDirection.Forward, 1.5);
            TravelDirection expected = TravelDirection.Forward;
            double forward = 0, left = 0;
            int changes = 0, edgeFrames = 0;
            for (int f = 0; f < 20000; f++)
            {
                double dt = f % 7 == 0 ? 1 / 30.0 : 1 / 60.0;
                // Turning at 0.06 degrees a frame; every other 1000 frames held on the nearest sector edge, off by up to 1e-13..1 degree.
                double turning = 0.06 * f, nearestEdge = 45 + 90 * Math.Round((turning - 45) / 90);
                double angle = (f / 1000) % 2 == 0 ? turning : nearestEdge + Math.Pow(10, -random.Next(14)) * (random.NextDouble() - 0.5);
                double speed = 1.5 * ((f / 300) % 3 == 2 ? 15 + 20 * random.NextDouble() : 100); // also below and near the minimum
                double vf = speed * Math.Cos(angle * Math.PI / 180), vl = speed * Math.Sin(angle * Math.PI / 180);
                double a = f == 0 ? 1 : 1 - Math.Exp(-dt / TravelTracker.SmoothingSeconds);
                forward = f == 0 ? vf : forward + a * (vf - forward);
                left = f == 0 ? vl : left + a * (vl - left);
                double smoothedAngle = Math.Atan2(left, forward) * 180 / Math.PI;
                if (Math.Abs(Math.Abs(smoothedAngle) - 45) < 1 || Math.Abs(Math.Abs(smoothedAngle) - 135) < 1) edgeFrames++;
                TravelDirection before = expected;
                expected = TravelDirections.FromAngle(smoothedAngle, Math.Sqrt(forward * forward + left * left) / 1.5, expected,
                    TravelTracker.HysteresisDegrees, TravelTracker.MinimumCmPerSecond);
                if (expected != before) changes++;
                Assert.AreEqual(expected, tracker.Step(dt, vf, vl), $"frame {f}");
            }
            TestContext.WriteLine($"{changes} changes, {edgeFrames} frames within a degree of an edge");
            Assert.Greater(changes, 10, "the walk changes direction");
            Assert.Greater(edgeFrames, 1000, "the walk lingers on the edges");
        }

        // Hysteresis: 50 degrees is past the 45-degree edge but not by the 10-degree margin, so a forward body stays
        // forward; 56 degrees turns it left; under 25 cm/s nothing changes; from in place any sector is taken at once.
        [TestCase(50, 100, TravelDirection.Forward, TravelDirection.Forward)]
        [TestCase(56, 100, TravelDirection.Forward, TravelDirection.Left)]
        [TestCase(-130, 100, TravelDirection.Right, TravelDirection.Right)]
        [TestCase(-146, 100, TravelDirection.Right, TravelDirection.Backward)]
        [TestCase(180, 20, TravelDirection.Forward, TravelDirection.Forward)]
        [TestCase(50, 100, TravelDirection.InPlace, TravelDirection.Left)]
        public void Hysteresis_AndMinimumSpeed(double angle, double speed, TravelDirection previous, TravelDirection expected) =>
            Assert.AreEqual(expected, TravelDirections.FromAngle(angle, speed, previous, TravelTracker.HysteresisDegrees, TravelTracker.MinimumCmPerSecond));

        [Test]
        public void WholeTakeTurned_StaysForward()
        {
            TravelDirections.Classify(Walk, out double original, out _);
            TravelDirection d = TravelDirections.Classify(Turn(Walk, 90, keepPath: false), out double angle, out _);
            Assert.AreEqual(TravelDirection.Forward, d);
            // Relative to the facing nothing changed: the angle is the original's up to rounding of the rotation.
            Assert.AreEqual(original, angle, 1e-6);
        }

        [Test]
        public void RootHeldStill_IsInPlace()
        {
            MotionClip clip = Walk.WithName("in_place");
            int hips = MotionRoot.Find(Walk);
            int cx = clip.Skeleton.PositionChannel(hips, 0), cz = clip.Skeleton.PositionChannel(hips, 2);
            double x0 = clip[0, cx], z0 = clip[0, cz];
            for (int f = 0; f < clip.FrameCount; f++) { clip.Frame(f)[cx] = x0; clip.Frame(f)[cz] = z0; }
            Assert.AreEqual(TravelDirection.InPlace, TravelDirections.Classify(clip));
        }

        [Test]
        public void Names_RoundTrip()
        {
            for (var d = TravelDirection.Forward; d <= TravelDirection.InPlace; d++)
            {
                Assert.IsTrue(TravelDirections.TryParse(TravelDirections.Name(d), out TravelDirection back));
                Assert.AreEqual(d, back);
            }
            Assert.IsFalse(TravelDirections.TryParse("sideways", out _));
        }

        static MotionClip Reverse(MotionClip clip)
        {
            int n = clip.FrameCount, c = clip.ChannelCount;
            var values = new double[clip.Values.Length];
            for (int f = 0; f < n; f++) Array.Copy(clip.Values, (n - 1 - f) * c, values, f * c, c);
            return new MotionClip(clip.Name + "_reversed", clip.Skeleton, clip.FrameRate, n, values);
        }

        // Turns the top joint (joint_Root, whose channels are all zero in the Bandai takes) about Y; with keepPath the
        // motion root's positions are turned back, so the world path is unchanged and only the facing turns.
        static MotionClip Turn(MotionClip source, double degrees, bool keepPath)
        {
            MotionClip clip = source.WithName(source.Name + "_turned");
            Skeleton s = clip.Skeleton;
            int yChannel = -1;
            ReadOnlySpan<int> axes = s.RotationAxes(0), channels = s.RotationChannels(0);
            for (int i = 0; i < axes.Length; i++) if (axes[i] == 1) yChannel = channels[i];
            Assert.GreaterOrEqual(yChannel, 0, "the top joint has a Y rotation channel");
            int hips = MotionRoot.Find(source);
            Quat back = Quat.FromAxisAngle(Vec3.Up, -degrees * Math.PI / 180);
            int cx = s.PositionChannel(hips, 0), cy = s.PositionChannel(hips, 1), cz = s.PositionChannel(hips, 2);
            for (int f = 0; f < clip.FrameCount; f++)
            {
                Span<double> frame = clip.Frame(f);
                Assert.AreEqual(0, frame[yChannel], 1e-9, "the top joint starts unrotated");
                frame[yChannel] = degrees;
                if (!keepPath) continue;
                Vec3 p = back.Rotate(new Vec3(frame[cx], frame[cy], frame[cz]));
                frame[cx] = p.X; frame[cy] = p.Y; frame[cz] = p.Z;
            }
            return clip;
        }
    }
}

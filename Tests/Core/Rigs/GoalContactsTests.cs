using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Authoring.Sampling;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Rigs
{
    public class GoalContactsTests
    {
        const double Rate = 60;
        const int CycleFrames = 72;   // 1.2 s gait cycle
        const int StanceFrames = 43;  // about 60 % stance
        const int Frames = 4 * CycleFrames;
        const double Stride = 1.44;   // units (about metres) a foot advances per cycle
        const double AnkleHeight = 0.08, SwingHeight = 0.12;

        // A walk in the clip's space with known stances: foot "offset" frames into the cycle starts its stance at
        // cycle frame 0, holds still for StanceFrames, then swings forward (smooth start and stop) and up.
        static Vec3[] Foot(int offset, double x, List<(int start, int end)> stances)
        {
            var path = new Vec3[Frames];
            for (int f = 0; f < Frames; f++)
            {
                int g = f + offset;
                int cycle = g / CycleFrames, c = g % CycleFrames;
                double z, y;
                if (c < StanceFrames) { z = cycle * Stride; y = AnkleHeight; }
                else
                {
                    double s = (c - StanceFrames + 1) / (double)(CycleFrames - StanceFrames + 1);
                    z = (cycle + 0.5 * (1 - Math.Cos(Math.PI * s))) * Stride;
                    y = AnkleHeight + SwingHeight * Math.Sin(Math.PI * s);
                }
                path[f] = new Vec3(x, y, z);
            }
            for (int start = -offset; start < Frames; start += CycleFrames)
            {
                int a = Math.Max(0, start), b = Math.Min(Frames - 1, start + StanceFrames - 1);
                if (b >= a) stances.Add((a, b));
            }
            return path;
        }

        [Test]
        public void Walk_GivesItsKnownStanceIntervals()
        {
            var leftTruth = new List<(int, int)>();
            var rightTruth = new List<(int, int)>();
            Vec3[] left = Foot(0, -0.1, leftTruth);
            Vec3[] right = Foot(CycleFrames / 2, 0.1, rightTruth);
            FootContacts contacts = GoalContacts.Detect(left, right, Rate);
            Assert.AreEqual(Frames, contacts.FrameCount);
            Assert.AreEqual(Rate, contacts.FrameRate);
            AssertIntervals(leftTruth, contacts.Left, "left");
            AssertIntervals(rightTruth, contacts.Right, "right");
        }

        static void AssertIntervals(List<(int start, int end)> truth, FootContactTrack track, string foot)
        {
            const int tolerance = 3; // hysteresis lets a contact run on a frame or two into the swing's slow start
            Assert.AreEqual(truth.Count, track.Intervals.Count, $"{foot}: stance count");
            for (int i = 0; i < truth.Count; i++)
            {
                Assert.AreEqual(truth[i].start, track.Intervals[i].StartFrame, tolerance, $"{foot} stance {i} start");
                Assert.AreEqual(truth[i].end, track.Intervals[i].EndFrame, tolerance, $"{foot} stance {i} end");
            }
        }

        [Test]
        public void ADropoutInsideAStance_IsFilled_AndABlipInASwing_IsDropped()
        {
            var truth = new List<(int, int)>();
            Vec3[] left = Foot(0, -0.1, truth);
            Vec3[] right = Foot(CycleFrames / 2, 0.1, new List<(int, int)>());
            left[20] = new Vec3(left[20].X, AnkleHeight + 0.1, left[20].Z);           // one frame 10 cm up mid-stance
            Vec3 swing = left[CycleFrames - 17];
            left[CycleFrames - 17] = new Vec3(swing.X, AnkleHeight, swing.Z);              // one low frame mid-swing
            FootContacts contacts = GoalContacts.Detect(left, right, Rate, new ContactOptions(), useSpeed: false);
            Assert.That(contacts.Left.InContact[20], Is.True, "the gap is shorter than MinGapSeconds");
            Assert.That(contacts.Left.InContact[CycleFrames - 17], Is.False, "a one-frame contact is shorter than MinContactSeconds");
            // By height alone the last swing's landing (cycle frames 68-71, under 5 cm) starts a contact in the clip's
            // last 4 frames: longer than MinContactSeconds (0.05 s, 3 frames at 60 Hz), so it is kept beside the known stances.
            Assert.AreEqual(truth.Count + 1, contacts.Left.Intervals.Count);
            Assert.AreEqual(new ContactInterval(Frames - 4, Frames - 1), contacts.Left.Intervals[truth.Count]);
        }

        [Test]
        public void GoalsRelativeToAMovingBody_AreMadeStillByToWorld()
        {
            // In-place goals slide back under a body that walks forward at 1 unit/s: in the clip's space the foot stands.
            var goal = new Vec3[120];
            var body = new Vec3[120];
            var rotation = new Quat[120];
            for (int f = 0; f < goal.Length; f++)
            {
                double z = f / Rate;
                body[f] = new Vec3(0, 0.9, z);
                rotation[f] = Quat.Identity;
                goal[f] = new Vec3(-0.1, AnkleHeight - 0.9, 0.3 - z);
            }
            Vec3[] world = GoalContacts.ToWorld(goal, body, rotation);
            FootContacts relative = GoalContacts.Detect(goal, goal, Rate);
            FootContacts still = GoalContacts.Detect(world, world, Rate);
            Assert.AreEqual(0, relative.Left.ContactFrameCount, "100 cm/s is far above the speed thresholds");
            Assert.AreEqual(goal.Length, still.Left.ContactFrameCount);
            Assert.AreEqual(0.3, world[60].Z, 1e-12);
            Assert.AreEqual(AnkleHeight, world[60].Y, 1e-12);
        }

        [Test]
        public void ToWorld_RotatesByTheBodyRotation()
        {
            Quat quarter = Quat.FromAxisAngle(Vec3.Up, Math.PI / 2);
            Vec3[] world = GoalContacts.ToWorld(new[] { new Vec3(0, 0, 1) }, new[] { new Vec3(1, 0, 0) }, new[] { quarter });
            Assert.AreEqual(2, world[0].X, 1e-12);
            Assert.AreEqual(0, world[0].Z, 1e-12);
        }

        [Test]
        public void Path_And_Detect_RejectMismatchedLengths()
        {
            Assert.Throws<ArgumentException>(() => GoalContacts.Path(new double[3], new double[3], new double[2]));
            Assert.Throws<ArgumentException>(() => GoalContacts.Detect(new Vec3[3], new Vec3[4], Rate));
            Assert.Throws<ArgumentException>(() => GoalContacts.Detect(new Vec3[3], new Vec3[3], 0));
            Assert.Throws<ArgumentException>(() => GoalContacts.ToWorld(new Vec3[3], new Vec3[2], null));
        }

        [Test]
        public void EmptyPaths_GiveEmptyTracks()
        {
            FootContacts contacts = GoalContacts.Detect(Array.Empty<Vec3>(), Array.Empty<Vec3>(), Rate);
            Assert.AreEqual(0, contacts.FrameCount);
        }
    }

    public class BindingSamplesTests
    {
        [TestCase(1.06)] // 12 samples at 10 Hz, the last clamped to 1.06 s
        [TestCase(1.01)] // 11 samples, the last at 1.0 s: the clip's end is extrapolated
        [TestCase(1.0)]
        public void PhaseAtEvenTimes_FollowsTheSamplingGrid(double length)
        {
            // Phase 2 cycles per second of clip time, sampled on the grid the editor samples clips on.
            double[] times = SamplingGrid.Times(length, 10);
            var phase = new double[times.Length];
            for (int i = 0; i < phase.Length; i++) phase[i] = 2 * times[i];
            double[] even = BindingSamples.PhaseAtEvenTimes(phase, length, 10);
            Assert.AreEqual(phase.Length, even.Length);
            for (int k = 0; k < even.Length; k++)
                Assert.AreEqual(2 * length * k / (even.Length - 1), even[k], 1e-9, $"sample {k}");
        }

        [Test]
        public void PhaseAtEvenTimes_KeepsShortInputs_AndRejectsBadLengths()
        {
            Assert.AreEqual(new[] { 0.25 }, BindingSamples.PhaseAtEvenTimes(new[] { 0.25 }, 1, 60));
            Assert.Throws<ArgumentException>(() => BindingSamples.PhaseAtEvenTimes(new double[4], 0, 60));
        }
    }
}

using System;
using System.Collections.Generic;
using System.Linq;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    public class FootContactDetectorTests
    {
        // Exact thresholds for the hand-built clips: enter 5 cm / 20 cm/s, exit 7 cm / 30 cm/s.
        static readonly ContactOptions Unscaled = new ContactOptions { ScaleWithLegLength = false };

        static string Flags(bool[] flags) => new string(flags.Select(b => b ? '#' : '.').ToArray());

        [Test]
        public void Detect_HandBuiltSteps_AppliesHeightHysteresisAndMinimumDuration()
        {
            // Pelvis lift per frame: planted, raised, a 1-frame dip (too short), raised, hovering at 6 cm (between
            // the thresholds, so no contact starts), planted, hovering at 6 cm again (the contact holds).
            var lifts = new List<double>();
            void Add(int n, double lift) { for (int i = 0; i < n; i++) lifts.Add(lift); }
            Add(10, 0); Add(10, 20); Add(1, 0); Add(9, 20); Add(10, 6); Add(10, 0); Add(10, 6);
            var standing = new StandingClip(lifts.Count);
            for (int f = 0; f < lifts.Count; f++) standing.MovePelvis(f, 0, lifts[f], 0);

            FootContacts contacts = FootContactDetector.Detect(standing.Clip, LegDetection.Detect(standing.Skeleton), Unscaled);
            string expected = new string('#', 10) + new string('.', 30) + new string('#', 20);
            Assert.That(Flags(contacts.Left.InContact), Is.EqualTo(expected));
            Assert.That(Flags(contacts.Right.InContact), Is.EqualTo(expected));
            Assert.That(contacts.Left.Intervals, Is.EqualTo(new[] { new ContactInterval(0, 9), new ContactInterval(40, 59) }));
            Assert.AreEqual(5.0, contacts.AnkleFloorCm, 1e-9, "the ankle stands 5 cm up");
            Assert.AreEqual(0.0, contacts.ToeFloorCm, 1e-9, "the toe on the ground");
        }

        [TestCase(0.5, true, TestName = "Detect_SlowSlide_15CmPerSecond_IsContact")]
        [TestCase(1.0, false, TestName = "Detect_FastSlide_30CmPerSecond_IsNoContact")]
        public void Detect_UsesHorizontalSpeed(double cmPerFrame, bool expectContact)
        {
            var standing = new StandingClip(20);
            for (int f = 0; f < 20; f++) standing.MovePelvis(f, cmPerFrame * f, 0, 0);
            FootContacts contacts = FootContactDetector.Detect(standing.Clip, LegDetection.Detect(standing.Skeleton), Unscaled);
            Assert.That(contacts.Left.ContactFrameCount, Is.EqualTo(expectContact ? 20 : 0));
        }

        // MinContactSeconds 0.05: 2 frames at 30 fps (a run's toe holds still 2-3 frames), 3 at 60, 6 at 120.
        [TestCase(30, 1, 0, TestName = "Detect_MinimumDuration_1FrameAt30Fps_Dropped")]
        [TestCase(30, 2, 2, TestName = "Detect_MinimumDuration_2FramesAt30Fps_Kept")]
        [TestCase(60, 2, 0, TestName = "Detect_MinimumDuration_2FramesAt60Fps_Dropped")]
        [TestCase(60, 3, 3, TestName = "Detect_MinimumDuration_3FramesAt60Fps_Kept")]
        [TestCase(120, 5, 0, TestName = "Detect_MinimumDuration_5FramesAt120Fps_Dropped")]
        [TestCase(120, 6, 6, TestName = "Detect_MinimumDuration_6FramesAt120Fps_Kept")]
        public void Detect_MinimumDuration_ScalesWithFrameRate(double rate, int touchFrames, int expectedContactFrames)
        {
            // Raised, touching down for touchFrames, raised again; a long planted stretch at the end fixes the floor.
            int frames = 60;
            var standing = new StandingClip(frames, rate);
            for (int f = 0; f < 20; f++) standing.MovePelvis(f, 0, 30, 0);
            for (int f = 20 + touchFrames; f < 40; f++) standing.MovePelvis(f, 0, 30, 0);
            FootContacts contacts = FootContactDetector.Detect(standing.Clip, LegDetection.Detect(standing.Skeleton), Unscaled);
            int inWindow = contacts.Left.InContact.Take(40).Count(b => b);
            Assert.That(inWindow, Is.EqualTo(expectedContactFrames));
        }

        [Test]
        public void Detect_ScalesThresholdsWithLegLength()
        {
            // Leg 82 cm: enter height 5 * 82 / 90 = 4.56 cm, so a foot held 4.8 cm up does not touch down once
            // scaled. It hovers first and lands after, so hysteresis cannot carry a contact into the hover.
            var standing = new StandingClip(30);
            for (int f = 0; f < 20; f++) standing.MovePelvis(f, 0, 4.8, 0);
            LegRig legs = LegDetection.Detect(standing.Skeleton);
            Assert.That(FootContactDetector.Detect(standing.Clip, legs, Unscaled).Left.ContactFrameCount, Is.EqualTo(30));
            Assert.That(FootContactDetector.Detect(standing.Clip, legs, ContactOptions.Default).Left.ContactFrameCount, Is.EqualTo(10));
        }

        [Test]
        public void Detect_InvalidOptions_ThrowsNamingTheOption()
        {
            var standing = new StandingClip(5);
            var bad = new ContactOptions { EnterHeightCm = 8, ExitHeightCm = 7 };
            var e = Assert.Throws<ArgumentException>(() => FootContactDetector.Detect(standing.Clip, LegDetection.Detect(standing.Skeleton), bad));
            Assert.That(e!.ParamName, Is.EqualTo(nameof(ContactOptions.ExitHeightCm)));
        }

        [Test]
        public void Detect_NeutralWalk_AlternatesFeetWithStanceOfWalkingLength()
        {
            MotionClip clip = KinematicsTestData.Clip(KinematicsTestData.Neutral);
            LegRig legs = LegDetection.Detect(clip.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(clip, legs);

            int hips = clip.Skeleton.IndexOf("Hips");
            double travelCm = Math.Abs(clip[clip.FrameCount - 1, clip.Skeleton.PositionChannel(hips, 2)] - clip[0, clip.Skeleton.PositionChannel(hips, 2)]);
            TestContext.WriteLine($"{clip.Name}: {clip.FrameCount} frames at {clip.FrameRate} fps, walking {travelCm / clip.DurationSeconds / 100:F2} m/s");
            var stances = new List<(int Foot, ContactInterval Interval)>();
            for (int foot = 0; foot < 2; foot++)
            {
                TestContext.WriteLine($"{(foot == 0 ? "left " : "right")}: {string.Join(", ", contacts[foot].Intervals.Select(i => $"{i} ({i.DurationSeconds(clip.FrameRate):F2} s)"))}");
                stances.AddRange(contacts[foot].Intervals.Select(i => (foot, i)));
            }
            // Stances cut by the clip's ends are partial; judge the whole ones.
            var whole = stances.Where(s => s.Interval.StartFrame > 0 && s.Interval.EndFrame < clip.FrameCount - 1)
                .OrderBy(s => s.Interval.StartFrame).ToList();
            Assert.That(whole.Count, Is.GreaterThanOrEqualTo(12), "9 s of walking hold about 15 whole steps");
            for (int i = 1; i < whole.Count; i++)
                Assert.That(whole[i].Foot, Is.Not.EqualTo(whole[i - 1].Foot), $"stances {whole[i - 1].Interval} and {whole[i].Interval} are on the same foot");
            foreach (var s in whole)
                Assert.That(s.Interval.DurationSeconds(clip.FrameRate), Is.InRange(0.3, 1.2), $"stance {s.Interval}");
            // Consecutive stances of opposite feet overlap (double support) or nearly touch: a walk has no flight.
            for (int i = 1; i < whole.Count; i++)
                Assert.That(whole[i].Interval.StartFrame - whole[i - 1].Interval.EndFrame, Is.LessThanOrEqualTo(2));
        }

        static IEnumerable<string> Clips() => KinematicsTestData.ShippedClips;

        [TestCaseSource(nameof(Clips))]
        public void Detect_ShippedWalks_ContactShareIsThatOfWalking(string file)
        {
            MotionClip clip = KinematicsTestData.Clip(file);
            LegRig legs = LegDetection.Detect(clip.Skeleton);
            FootContacts contacts = FootContactDetector.Detect(clip, legs);
            for (int foot = 0; foot < 2; foot++)
            {
                double share = (double)contacts[foot].ContactFrameCount / clip.FrameCount;
                var whole = contacts[foot].Intervals.Where(i => i.StartFrame > 0 && i.EndFrame < clip.FrameCount - 1).ToList();
                TestContext.WriteLine($"{file} {(foot == 0 ? "left" : "right")}: share {share:P0}, {whole.Count} whole stances, " +
                    $"{whole.Min(i => i.DurationSeconds(clip.FrameRate)):F2}..{whole.Max(i => i.DurationSeconds(clip.FrameRate)):F2} s");
                Assert.That(share, Is.InRange(0.40, 0.70));
            }
        }
    }
}

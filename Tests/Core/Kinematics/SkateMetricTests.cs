using System;
using System.Collections.Generic;
using System.Linq;
using MotionStyle.Authoring.Feet;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    public class SkateMetricTests
    {
        const double Exact = 1e-9; // hand-built clips: slides and depths are whole multiples of the moves made

        static FootContacts AllPlanted(int frames, double rate = 30) =>
            new FootContacts(new FootContactTrack(Enumerable.Repeat(true, frames).ToArray()),
                new FootContactTrack(Enumerable.Repeat(true, frames).ToArray()), rate, ankleFloorCm: 5, toeFloorCm: 0);

        [Test]
        public void Measure_SlidingStance_ReportsSlidePerFrameAndPerSecond()
        {
            // The pelvis drifts 0.3 cm/frame sideways and 0.4 forward: every planted point slides 0.5 cm/frame.
            var standing = new StandingClip(30);
            for (int f = 0; f < 30; f++) standing.MovePelvis(f, 0.3 * f, 0, 0.4 * f);
            SkateReport report = SkateMetric.Measure(standing.Clip, LegDetection.Detect(standing.Skeleton), AllPlanted(30));
            foreach (FootSkate foot in new[] { report.Left, report.Right, report.Overall })
            {
                Assert.AreEqual(0.5, foot.MeanSlideCmPerFrame, Exact);
                Assert.AreEqual(0.5, foot.MaxSlideCmPerFrame, Exact);
                Assert.AreEqual(15.0, foot.MeanSlideCmPerSecond, Exact);
                Assert.AreEqual(1.0, foot.ContactShare, Exact);
            }
            Assert.That(report.Left.SlideSamples, Is.EqualTo(29), "the first frame of a contact has no step yet");
            Assert.That(report.Overall.SlideSamples, Is.EqualTo(58));
        }

        [Test]
        public void Measure_IgnoresVerticalMotionAndStepsAcrossContacts()
        {
            // Frames 0-9 and 20-29 planted; the foot moves 50 cm in between, and bobs 1 cm up and down inside.
            var standing = new StandingClip(30);
            for (int f = 0; f < 30; f++) standing.MovePelvis(f, f >= 20 ? 50 : 0, f % 2 == 0 ? 1 : 0, 0);
            var flags = Enumerable.Range(0, 30).Select(f => f < 10 || f >= 20).ToArray();
            var contacts = new FootContacts(new FootContactTrack(flags), new FootContactTrack(flags), 30, 5, 0);
            SkateReport report = SkateMetric.Measure(standing.Clip, LegDetection.Detect(standing.Skeleton), contacts);
            Assert.AreEqual(0.0, report.Overall.MaxSlideCmPerFrame, Exact);
            Assert.That(report.Left.ContactFrames, Is.EqualTo(20));
            Assert.AreEqual(20.0 / 30, report.Left.ContactShare, Exact);
            Assert.That(report.Left.SlideSamples, Is.EqualTo(18));
        }

        [Test]
        public void Measure_HeelPivot_IsNotSkate()
        {
            // The ankle stays on its floor while the foot turns up about it: the toe sweeps, the heel holds.
            var standing = new StandingClip(20);
            for (int f = 0; f < 20; f++) { standing.Rotate(f, "Foot_L", 'X', -1.0 * f); standing.Rotate(f, "Foot_R", 'X', -1.0 * f); }
            SkateReport report = SkateMetric.Measure(standing.Clip, LegDetection.Detect(standing.Skeleton), AllPlanted(20));
            Assert.AreEqual(0.0, report.Overall.MaxSlideCmPerFrame, Exact);
        }

        [Test]
        public void Measure_Penetration_IsDepthBelowFloorOverContactFrames()
        {
            var standing = new StandingClip(30);
            for (int f = 10; f < 15; f++) standing.MovePelvis(f, 0, -1, 0);
            SkateReport report = SkateMetric.Measure(standing.Clip, LegDetection.Detect(standing.Skeleton), AllPlanted(30));
            Assert.AreEqual(1.0, report.Left.MaxPenetrationCm, Exact);
            Assert.AreEqual(5.0 / 30, report.Left.MeanPenetrationCm, Exact);
        }

        [Test]
        public void Measure_ContactsOfAnotherLength_Throws()
        {
            var standing = new StandingClip(10);
            Assert.Throws<ArgumentException>(() => SkateMetric.Measure(standing.Clip, LegDetection.Detect(standing.Skeleton), AllPlanted(9)));
        }

        static IEnumerable<string> Clips() => KinematicsTestData.ShippedClips;

        [TestCaseSource(nameof(Clips))]
        public void Measure_ShippedMocap_SkatesLittle(string file)
        {
            MotionClip clip = KinematicsTestData.Clip(file);
            LegRig legs = LegDetection.Detect(clip.Skeleton);
            SkateReport report = SkateMetric.Measure(clip, legs, FootContactDetector.Detect(clip, legs));
            TestContext.WriteLine($"{file}\n{report}");
            // Cleaned studio mocap: planted feet drift a few cm/s on average. A bound well above what is measured,
            // so that a broken contact point or floor (which reads swing speeds of 100+ cm/s) fails.
            Assert.That(report.Overall.MeanSlideCmPerSecond, Is.LessThan(10));
            Assert.That(report.Overall.MaxPenetrationCm, Is.LessThan(0.5));
        }
    }
}

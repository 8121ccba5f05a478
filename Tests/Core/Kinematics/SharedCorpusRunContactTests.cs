#nullable enable
using System;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// Contacts and gait phase on the 15 dataset-1 runs of the shared corpus (30 fps; skipped where it is absent). A
    /// running toe holds still for only 2-3 frames of each footfall.
    /// </summary>
    public class SharedCorpusRunContactTests
    {
        // A footfall, independently of the detector: a run of at least 2 frames in which the foot's ankle or toe is
        // within 3 cm (for a 90 cm leg, scaled) of its floor level. In flight and swing a running foot is far higher.
        const double FootfallHeightCm = 3;
        const int FootfallMinFrames = 2;

        [Test]
        public void Corpus_EveryRunFootfall_HoldsADetectedStance_AndThePhaseCountsTheCycles()
        {
            string root = TestData.RequireSharedData();
            var files = Directory.GetFiles(Path.Combine(root, "bandai-namco-1"), "dataset-1_run_*.bvh").OrderBy(f => f).ToArray();
            Assert.AreEqual(15, files.Length, "the 15 styles' runs");
            int footfalls = 0, found = 0;
            foreach (string file in files)
            {
                MotionClip clip = BvhReader.ReadFile(file);
                LegRig legs = LegDetection.Detect(clip.Skeleton);
                FootContacts contacts = FootContactDetector.Detect(clip, legs);
                Vec3[] world = ForwardKinematics.WorldPositions(clip);
                int joints = clip.Skeleton.JointCount;
                double limit = FootfallHeightCm * legs.MeanLengthCm / 90;
                string line = $"{Path.GetFileNameWithoutExtension(file),-34} {clip.FrameCount,4} frames";
                for (int leg = 0; leg < 2; leg++)
                {
                    FootContactTrack track = leg == 0 ? contacts.Left : contacts.Right;
                    int clipFootfalls = 0, clipFound = 0, start = -1;
                    for (int f = 0; f <= clip.FrameCount; f++)
                    {
                        bool low = f < clip.FrameCount && Math.Min(world[f * joints + legs[leg].Ankle].Y - contacts.AnkleFloorCm,
                            world[f * joints + legs[leg].Toe].Y - contacts.ToeFloorCm) < limit;
                        if (low && start < 0) start = f;
                        if (!low && start >= 0)
                        {
                            if (f - start >= FootfallMinFrames)
                            {
                                clipFootfalls++;
                                bool hit = false;
                                for (int g = start; g < f; g++) hit |= track.InContact[g];
                                if (hit) clipFound++;
                            }
                            start = -1;
                        }
                    }
                    footfalls += clipFootfalls; found += clipFound;
                    line += $"  {(leg == 0 ? 'L' : 'R')} {clipFound}/{clipFootfalls} ({track.Intervals.Count} stances)";
                }
                GaitPhase? phase = GaitAnalysis.TryPhase(clip);
                Assert.That(phase, Is.Not.Null, $"{file}: a run is a gait");
                // Each foot's stances (every footfall, edges included) number about the cycles the phase spans.
                double cycles = phase!.Cycles;
                line += $"  phase {cycles:F2} cycles, period {phase.PeriodSeconds:F3} s";
                TestContext.WriteLine(line);
                Assert.That(contacts.Left.Intervals.Count, Is.InRange(Math.Floor(cycles), Math.Ceiling(cycles) + 1), $"{file}: left stances vs cycles");
                Assert.That(contacts.Right.Intervals.Count, Is.InRange(Math.Floor(cycles), Math.Ceiling(cycles) + 1), $"{file}: right stances vs cycles");
            }
            TestContext.WriteLine($"footfalls with a detected stance: {found} of {footfalls}");
            // Measured 2026-12-17: 144 of 145 (the miss: a 2-frame touch at the first frames of active_001, whose
            // speed is one-sided); with the former 0.1 s minimum, 133.
            Assert.That(found, Is.GreaterThanOrEqualTo(footfalls - 1));
        }
    }
}

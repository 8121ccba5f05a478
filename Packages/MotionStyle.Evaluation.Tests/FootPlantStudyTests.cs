using System.Collections.Generic;
using NUnit.Framework;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>The foot plant on held-out walks (<see cref="FootPlantStudy"/>): one plant offline and at run time, out of the floor.</summary>
    public class FootPlantStudyTests
    {
        // The bound for runtime against offline, mean body-frame distance (scored on these held-out pairs; nothing was
        // tuned on them). Before (offline: the paper's whole-clip root skate removal, then the plant; run time: the plant
        // alone) 0.62-0.69 cm; now both take the root correction frame by frame (RootSkateCorrection): 0.05-0.23 cm, what
        // is left being where the 30 % jittered frames fall. The plant alone (both without the root correction) stays within it too.
        const double MaxRuntimeToOfflineCm = 0.3;
        // Deepest contact frame below the neutral's floor (the neutral's contacts mapped onto the output). Before: run time
        // 0.04-0.32 cm (the lowest either foot ever stood), offline 0.00 (the detector's floor); now one plant whose floors
        // are the neutral's last stance, one ground for both feet: run time 0.05-0.16, offline 0.01-0.08.
        const double MaxDeepestCm = 0.2;

        // The bound for the largest planted step (the output's own contacts, evaluate --skate): no larger than the
        // real takes' largest at the same rate (normal 4-5, active 2, feminine 2: 1.30 cm/frame at 30 fps, 1.13 at 60).
        // Before (main at 58cf12f: locks held the foot where it was on the frame the contact weight reached 0.9, and the
        // whole-clip root pass): 1.34-2.19 offline and 1.37-1.69 at run time at 30 fps; since a lock begins where the weight
        // crossed 0.9 between the frames: 0.45-1.14 and 0.49-0.90 (60 fps: 0.51-0.99 and 0.69-0.92).

        [Test]
        public void HeldOutWalks_OnePlant_OfflineAndAtRunTime()
        {
            var rows = new List<FootPlantStudy.Row>();
            foreach (var (pair, sets, target) in FootPlantStudy.HeldOutPairs())
                foreach (double fps in new[] { 30.0, 60.0 })
                    rows.Add(FootPlantStudy.Measure(pair, sets, target, fps));
            TestContext.WriteLine(FootPlantStudy.Table(rows));
            TestContext.WriteLine(FootPlantStudy.RealTakes());
            var realMax = new Dictionary<double, double> { [30.0] = FootPlantStudy.RealTakesMaxSlide(30), [60.0] = FootPlantStudy.RealTakesMaxSlide(60) };
            foreach (FootPlantStudy.Row r in rows)
            {
                Assert.LessOrEqual(r.Offline.OwnMax, realMax[r.Fps], $"{r.Pair} at {r.Fps} fps: offline largest planted step against real takes', cm/frame");
                Assert.LessOrEqual(r.Runtime.OwnMax, realMax[r.Fps], $"{r.Pair} at {r.Fps} fps: runtime largest planted step against real takes', cm/frame");
                Assert.Less(r.RuntimeToOfflineCm, MaxRuntimeToOfflineCm, $"{r.Pair} at {r.Fps} fps: runtime against offline, cm");
                Assert.Less(r.PlantOnlyToRuntimeCm, MaxRuntimeToOfflineCm, $"{r.Pair} at {r.Fps} fps: runtime against offline without the root correction, cm");
                Assert.LessOrEqual(r.Offline.DeepestCm, MaxDeepestCm, $"{r.Pair} at {r.Fps} fps: offline depth, cm");
                Assert.LessOrEqual(r.Runtime.DeepestCm, MaxDeepestCm, $"{r.Pair} at {r.Fps} fps: runtime depth, cm");
            }
        }
    }
}

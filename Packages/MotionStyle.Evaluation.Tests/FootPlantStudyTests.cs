using System.Collections.Generic;
using NUnit.Framework;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>The foot plant on held-out walks (<see cref="FootPlantStudy"/>): one plant offline and at run time, out of the floor.</summary>
    public class FootPlantStudyTests
    {
        // The bound for runtime against offline, mean body-frame distance (scored on these held-out pairs; nothing was
        // tuned on them). Before (offline: the paper's whole-clip root skate removal, then the plant; run time: the plant
        // alone) 0.62-0.69 cm; now both take the root correction frame by frame (RootSkateCorrection): 0.05-0.22 cm, what
        // is left being where the 30 % jittered frames fall. The plant alone (both without the root correction) stays within it too.
        const double MaxRuntimeToOfflineCm = 0.3;
        // Deepest contact frame below the neutral's floor (the neutral's contacts mapped onto the output). Before: run time
        // 0.04-0.32 cm (the lowest either foot ever stood), offline 0.00 (the detector's floor); now one plant whose floors
        // are the neutral's last stance, one ground for both feet: run time 0.05-0.16, offline 0.01-0.08.
        const double MaxDeepestCm = 0.2;

        [Test]
        public void HeldOutWalks_OnePlant_OfflineAndAtRunTime()
        {
            var rows = new List<FootPlantStudy.Row>();
            foreach (var (pair, sets, target) in FootPlantStudy.HeldOutPairs())
                foreach (double fps in new[] { 30.0, 60.0 })
                    rows.Add(FootPlantStudy.Measure(pair, sets, target, fps));
            TestContext.WriteLine(FootPlantStudy.Table(rows));
            TestContext.WriteLine(FootPlantStudy.RealTakes());
            foreach (FootPlantStudy.Row r in rows)
            {
                Assert.Less(r.RuntimeToOfflineCm, MaxRuntimeToOfflineCm, $"{r.Pair} at {r.Fps} fps: runtime against offline, cm");
                Assert.Less(r.PlantOnlyToRuntimeCm, MaxRuntimeToOfflineCm, $"{r.Pair} at {r.Fps} fps: runtime against offline without the root correction, cm");
                Assert.LessOrEqual(r.Offline.DeepestCm, MaxDeepestCm, $"{r.Pair} at {r.Fps} fps: offline depth, cm");
                Assert.LessOrEqual(r.Runtime.DeepestCm, MaxDeepestCm, $"{r.Pair} at {r.Fps} fps: runtime depth, cm");
            }
        }
    }
}

using System.IO;
using System.Linq;
using MotionStyle.Authoring.Features;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// The runtime foot plant (<c>apply --runtime</c>: FootLock and two-bone IK frame by frame, as the Unity job) on the
    /// pairs of <see cref="SharedCorpusShufflingGaitTests"/>, at the game's 30 and 60 fps (shared corpus; skipped where it
    /// is absent). Measured against the floors detected on the played result, as offline.
    /// </summary>
    public class SharedCorpusRuntimeShufflingGaitTests
    {
        static MotionClip Walk(string root, string name) =>
            BvhReader.ReadFile(Directory.GetFiles(root, $"dataset-2_walk_{name}.bvh", SearchOption.AllDirectories).Single());

        [TestCase(1, 30)]
        [TestCase(2, 30)]
        [TestCase(3, 30)]
        [TestCase(1, 60)]
        [TestCase(2, 60)]
        [TestCase(3, 60)]
        public void ElderlyOnAnotherNeutral_AtRunTime_FeetHoldAndStayOutOfTheFloor(int a, int fps)
        {
            string root = TestData.RequireSharedData();
            int b = a % 3 + 1;
            MotionClip[] library = Enumerable.Range(1, 5).Where(n => n != b).Select(n => Walk(root, $"normal_{n:000}")).ToArray();
            SecondaryFeatureSet set = FeatureExtractor.Extract(Walk(root, $"elderly_{a:000}"), library).Set;
            TranslationResult result = StyleTranslator.ApplyRuntime(new[] { new WeightedFeatureSet(set, 1) }, Walk(root, $"normal_{b:000}"), null, fps);
            StanceFootMeasure m = StanceFootMeasure.Of(result.Clip, result.Contacts!.AnkleFloorCm, result.Contacts.ToeFloorCm);
            TestContext.WriteLine($"elderly {a} -> {b} at {fps} fps: {m}; skate after correction {result.SkateAfter!.Overall.MeanSlideCmPerFrame:F3} cm/frame");
            Assert.That(m.ToeSlideCmPerSecond, Is.LessThanOrEqualTo(RealToeSlideCmPerSecond));
            Assert.That(m.HeelSlideCmPerSecond, Is.LessThanOrEqualTo(RealElderlyHeelSlideCmPerSecond));
            Assert.That(m.DeepestCm, Is.LessThanOrEqualTo(MaxPenetrationCm));
        }

        // The real elderly takes' own medians (SharedCorpusShufflingGaitTests): toe 1.41-1.61 cm/s, heel 4.55-4.76 cm/s.
        // Before (FootLock holding the ankle only, main of 2026-12-17): toe 6.5-7.6 cm/s, deepest 1.1-1.5 cm.
        const double RealToeSlideCmPerSecond = 1.6;
        const double RealElderlyHeelSlideCmPerSecond = 4.8;
        const double MaxPenetrationCm = 0.3;
    }
}

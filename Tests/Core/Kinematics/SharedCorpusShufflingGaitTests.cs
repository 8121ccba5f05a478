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
    /// Foot plant on the slow, shuffling elderly walks of dataset 2 (shared corpus; skipped where it is absent): take A
    /// extracted against the four neutrals other than B and applied to neutral B (A = 1, 2, 3; B = A mod 3 + 1), the
    /// evaluation's pairs of <c>Documentation~/evaluation.md</c>.
    /// </summary>
    public class SharedCorpusShufflingGaitTests
    {
        static MotionClip Walk(string root, string name) =>
            BvhReader.ReadFile(Directory.GetFiles(root, $"dataset-2_walk_{name}.bvh", SearchOption.AllDirectories).Single());

        [TestCase(1)]
        [TestCase(2)]
        [TestCase(3)]
        public void ElderlyOnAnotherNeutral_FeetHoldAndStayOutOfTheFloor(int a)
        {
            string root = TestData.RequireSharedData();
            int b = a % 3 + 1;
            MotionClip[] library = Enumerable.Range(1, 5).Where(n => n != b).Select(n => Walk(root, $"normal_{n:000}")).ToArray();
            SecondaryFeatureSet set = FeatureExtractor.Extract(Walk(root, $"elderly_{a:000}"), library).Set;
            TranslationResult result = StyleTranslator.Apply(set, Walk(root, $"normal_{b:000}"));
            StanceFootMeasure m = StanceFootMeasure.Of(result.Clip, result.Contacts!.AnkleFloorCm, result.Contacts.ToeFloorCm);
            TestContext.WriteLine($"elderly {a} -> {b}: {m}; skate after correction {result.SkateAfter!.Overall.MeanSlideCmPerFrame:F3} cm/frame");
            Assert.That(m.ToeSlideCmPerSecond, Is.LessThanOrEqualTo(RealToeSlideCmPerSecond));
            Assert.That(m.HeelSlideCmPerSecond, Is.LessThanOrEqualTo(RealElderlyHeelSlideCmPerSecond));
            Assert.That(m.DeepestCm, Is.LessThanOrEqualTo(MaxPenetrationCm));
        }

        // The real elderly takes' own medians (StanceFootMeasure on their own floors, measured 2026-12-17): toe 1.41-1.61
        // cm/s, heel 4.55-4.76 cm/s, deepest 0.00 cm. Before (main of 2026-12-17): toe 0.00, heel 6.26 / 4.66 / 5.28,
        // deepest 0.28 / 0.22 / 0.82; after: heel 3.90 / 3.12 / 3.52, deepest 0.00.
        const double RealToeSlideCmPerSecond = 1.6;
        const double RealElderlyHeelSlideCmPerSecond = 4.8;
        const double MaxPenetrationCm = 0.1;
    }
}

using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// The slow, shuffling elderly walk applied to a neutral (shipped clips): the corrected stance toe must slide no more
    /// than real mocap's, and the feet must not sink into the floor.
    /// </summary>
    public class ShufflingGaitFootPlantTests
    {
        // Real takes' medians on dataset 2 (StanceFootMeasure; measured 2026-12-17): stance toe, neutral 1.1-1.2 cm/s,
        // elderly 1.4-1.6; heel, neutral 2.7-3.8, elderly 4.55-4.76. The corrected output may not exceed the neutral's toe
        // slide nor the elderly takes' heel slide.
        const double RealNeutralToeSlideCmPerSecond = 1.2;
        const double RealElderlyHeelSlideCmPerSecond = 4.8;
        // Real takes never go below their floor by more than 0.1 cm (0.00-0.07). Before fading frames were solved at full
        // weight this pair sank 0.39 cm; then 0.00 offline (the detector's floor), 0.12-0.16 at run time (the lowest the
        // neutral foot stood). One plant now for both, its floors the neutral's stance level shared by both feet: 0.11
        // here (on the analysis' 60 fps frames), 0.03-0.10 on the corpus pairs. 0.15 keeps the run time's old depths out.
        const double MaxPenetrationCm = 0.15;

        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        [Test]
        public void ElderlyOnANeutral_StanceToeHoldsStill_AndStaysOutOfTheFloor()
        {
            SecondaryFeatureSet set = FeatureExtractor.Extract(Clip("elderly_001"), new[] { Clip("normal_001"), Clip("normal_003") }).Set;
            TranslationResult result = StyleTranslator.Apply(set, Clip("normal_002"));
            Assert.That(result.Contacts, Is.Not.Null, "a gait gets foot correction");
            MotionClip clip = result.Clip;
            StanceFootMeasure m = StanceFootMeasure.Of(clip, result.Contacts!.AnkleFloorCm, result.Contacts.ToeFloorCm);
            TestContext.WriteLine(m.ToString());
            Assert.That(m.ToeFrames, Is.GreaterThan(clip.FrameCount / 2), "both feet stand for a good share of a slow walk");
            Assert.That(m.ToeSlideCmPerSecond, Is.LessThanOrEqualTo(RealNeutralToeSlideCmPerSecond));
            Assert.That(m.DeepestCm, Is.LessThanOrEqualTo(MaxPenetrationCm));
            // Pinning the toe handed part of the slide to the heel (ankle within 1 cm of its floor): on this pair its median
            // went 5.7 -> 7.1 cm/s while the toe's went 4.6 -> 0.0; turning the foot about the pinned toe, and keeping the toe
            // as the carrier once it carries (a rocking ankle handed the foot back to the heel and the turn snapped back),
            // brought it to 4.66 (measured 2026-12-17).
            Assert.That(m.HeelSlideCmPerSecond, Is.LessThanOrEqualTo(RealElderlyHeelSlideCmPerSecond));
        }
    }
}

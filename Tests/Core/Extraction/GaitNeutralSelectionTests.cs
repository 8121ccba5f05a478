using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// A gait's neutral is chosen by Eq. 3's G after the alignment its features use (gait phase), not after CoTW: on the
    /// shipped elderly take CoTW's G was 0.236 and 0.086 for the two neutrals, both failed alignments (13 cycles onto 8).
    /// </summary>
    public class GaitNeutralSelectionTests
    {
        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        [Test]
        public void GaitLibrary_EachScoreIsGAfterThePhaseAlignment_TheChosenOneTheFeaturesUse()
        {
            ExtractionResult r = FeatureExtractor.Extract(Clip("elderly_001"), new[] { Clip("normal_001"), Clip("normal_002") });
            SecondaryFeatureSet set = r.Set;
            Assert.AreEqual(AlignmentMode.Phase, set.Settings.Alignment);
            int chosen = Array.FindIndex(set.Neutral.Similarity, s => s.Neutral == set.Neutral.Name);
            double g = Similarity.Weighted(r.Style.Signals, r.WarpedNeutral.Signals, r.Style.Weights);
            // The same numbers in the same order: the score is G over exactly the aligned neutral the features read.
            Assert.AreEqual(g, set.Neutral.Similarity[chosen].Score, 1e-12, "the chosen neutral's score is G of the features' alignment");
            foreach (NeutralScore s in set.Neutral.Similarity) Assert.That(s.Score, Is.LessThanOrEqualTo(set.Neutral.Similarity[chosen].Score));
            // Measured (in sample, this take): 0.574 and 0.532 after phase alignment; CoTW gave 0.236 and 0.086.
            Assert.That(set.Neutral.Similarity[0].Score, Is.GreaterThan(0.5));
            Assert.That(set.Neutral.Similarity[1].Score, Is.GreaterThan(0.5));
            Assert.AreEqual(0, set.Settings.CotwSegmentFrames, "a library chosen by phase runs no CoTW");
        }

        [Test]
        public void CotwAsked_TheLibraryIsStillChosenByCotw()
        {
            ExtractionResult r = FeatureExtractor.Extract(Clip("feminine_001"), new[] { Clip("normal_001"), Clip("normal_002") },
                new ExtractionOptions { Alignment = AlignmentMode.Cotw });
            Assert.AreEqual(AlignmentMode.Cotw, r.Set.Settings.Alignment);
            Assert.That(r.Set.Settings.CotwSegmentFrames, Is.GreaterThan(0));
            int chosen = Array.FindIndex(r.Set.Neutral.Similarity, s => s.Neutral == r.Set.Neutral.Name);
            double g = Similarity.Weighted(r.Style.Signals, r.WarpedNeutral.Signals, r.Style.Weights);
            Assert.AreEqual(g, r.Set.Neutral.Similarity[chosen].Score, 1e-9, "CoTW's score is G of its own warp");
        }
    }
}

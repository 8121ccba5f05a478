using System;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using MotionStyle.Core.Tests.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Translation
{
    /// <summary>
    /// A set that lacks what the chosen path needs is refused (issue 25): an empty warp under --alignment cotw was replaced
    /// by a made-up linear one (exit 0, skate 3.85 cm/frame instead of 2.20).
    /// </summary>
    public class CotwRequirementsTests
    {
        [TestCase(0)]
        [TestCase(100)]
        public void CotwWithoutTheWholeWarp_IsRefused_NamingTheSet(int warpFrames)
        {
            // The feminine gait set as shipped in format 1 (phase-extracted: the validation lets a phase set go without a warp).
            SecondaryFeatureSet set = SfSetJson.Read(SfSetValidationTests.FullV1SampleText(), "feminine.sfset");
            set.Neutral.WarpPath = set.Neutral.WarpPath.AsSpan(0, warpFrames).ToArray();
            MotionClip target = BvhReader.ReadFile(TestData.SampleClip("dataset-2_walk_normal_003.bvh"));
            var e = Assert.Throws<ArgumentException>(() => StyleTranslator.Apply(set, target, new TranslationOptions { Alignment = AlignmentMode.Cotw }));
            StringAssert.Contains($"warp path of {warpFrames} of its {set.Source.FrameCount} frames", e!.Message);
            StringAssert.Contains(set.Source.StyleClip, e.Message);
            // The phase path does not read the warp: the same set applies by phase.
            Assert.DoesNotThrow(() => StyleTranslator.Apply(set, target, new TranslationOptions { Alignment = AlignmentMode.Phase, FootCorrection = false }));
        }
    }
}

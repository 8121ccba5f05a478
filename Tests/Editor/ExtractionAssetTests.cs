using System.Collections.Generic;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Authoring.Options;
using MotionStyle.Editor;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;
using AlignmentMode = MotionStyle.Core.Features.AlignmentMode;

namespace MotionStyle.Tests
{
    /// <summary>EditMode: extraction writes an SF set asset with the expected temporal ratio; baking retimes by it.</summary>
    public class ExtractionAssetTests
    {
        [SetUp]
        public void SetUp() => EditorTestClips.CreateScratchFolder();

        [TearDown]
        public void TearDown() => EditorTestClips.DeleteScratchFolder();

        static ExtractorSettings Humanoid() => new ExtractorSettings { Rig = RigType.Humanoid };

        [Test]
        public void Extraction_CreatesAnAsset_WithTheLengthRatioAsTemporal()
        {
            // No foot goals, so no gait phase: Eq. 14's length ratio, 3 s / 2 s.
            AnimationClip neutral = EditorTestClips.Save(EditorTestClips.HumanoidWalk("Walk", 2, 1, 0), EditorTestClips.Root);
            AnimationClip style = EditorTestClips.Save(EditorTestClips.HumanoidWalk("Sad Walk", 3, 1.5, 0.3), EditorTestClips.Root);
            var errors = new List<string>();
            SampledNeutrals library = SampledNeutrals.Sample(new[] { neutral }, Humanoid(), errors);
            Assert.IsEmpty(errors);

            ClipExtractionResult r = ClipExtraction.Extract(style, library);
            string path = AssetNaming.StyleSetPath(EditorTestClips.Root, style.name, StyleSetAssets.ExistsInProject);
            StyleSetAssets.Write(r.Set, path, registerUndo: true);

            var asset = AssetDatabase.LoadAssetAtPath<StyleFeatureSet>(path);
            Assert.That(asset != null, "the asset was written at " + path);
            Assert.AreEqual(EditorTestClips.Root + "/Sad Walk.sfset.asset", path);
            Assert.AreEqual(1.5, asset.Temporal, 1e-6);
            Assert.AreEqual("Walk", asset.NeutralName);

            string second = AssetNaming.StyleSetPath(EditorTestClips.Root, style.name, StyleSetAssets.ExistsInProject);
            Assert.AreEqual(EditorTestClips.Root + "/Sad Walk 1.sfset.asset", second, "an existing asset is never overwritten silently");
        }

        [Test]
        public void Bake_StretchesTheNeutral_ByTheTemporalRatio()
        {
            AnimationClip neutral = EditorTestClips.Save(EditorTestClips.HumanoidWalk("Walk", 2, 1, 0), EditorTestClips.Root);
            AnimationClip style = EditorTestClips.Save(EditorTestClips.HumanoidWalk("Sad Walk", 3, 1.5, 0.3), EditorTestClips.Root);
            SampledNeutrals library = SampledNeutrals.Sample(new[] { neutral }, Humanoid(), null);
            ClipExtractionResult r = ClipExtraction.Extract(style, library);

            var report = new StyledClipReport();
            AnimationClip baked = StyledClipBaker.Bake(r.Set, neutral, new StyledClipSettings(), report);
            try
            {
                Assert.AreEqual(2 * 1.5, baked.length, 0.05, "2 s neutral times temporal 1.5");
                Assert.AreEqual(AlignmentMode.Cotw, report.Alignment);
            }
            finally
            {
                Object.DestroyImmediate(baked);
            }
        }
    }
}

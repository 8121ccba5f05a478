using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>
/// The <see cref="StyleFeatureSet"/> asset keeps every field of a real set: <c>.sfset.json</c> -&gt; asset -&gt;
/// <c>.sfset.json</c> gives the same text (every value written with round-trip precision), on the shipped sample sets
/// and on a set extracted here. The asset's conversion is plain C#; in .NET it runs against the compile-only Unity
/// stand-in, so CI checks it without an Editor.
/// </summary>
public class StyleFeatureSetRoundTripTests
{
    static string SampleSet(string style) => Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Styles", $"walk_{style}.sfset");

    [TestCase("elderly")]
    [TestCase("feminine")]
    public void ShippedSet_JsonToAssetToJson_KeepsEveryValue(string style)
    {
        SecondaryFeatureSet set = SfSetJson.ReadFile(SampleSet(style));
        Assert.IsNotNull(set.Temporal.SpeedRatio, "the sample carries a speed ratio");
        Assert.IsNotEmpty(set.Skeleton.CoordinateFrame, "and a coordinate frame");
        Assert.IsNotNull(set.Residual, "and the movement residual: the asset must carry it through");
        AssertRoundTrip(set);
    }

    public static string[] ShippedSets() =>
        Directory.GetFiles(Path.Combine(Repo.Root, "Samples~"), "*" + SfSetJson.FileExtension, SearchOption.AllDirectories).OrderBy(p => p, System.StringComparer.Ordinal).ToArray();

    /// <summary>Every shipped file through the asset and written compact, as extraction wrote it: the file's own bytes.</summary>
    [TestCaseSource(nameof(ShippedSets))]
    public void ShippedFile_ThroughTheAsset_WritesItsOwnBytes(string path)
    {
        string text = File.ReadAllText(path);
        var asset = new StyleFeatureSet();
        asset.LoadJson(text, path);
        Assert.AreEqual(text, SfSetWriter.Write(asset.ToFeatureSet(), SfSetWriteOptions.Compact));
    }

    [Test]
    public void FreshlyExtractedSet_JsonToAssetToJson_KeepsEveryValue()
    {
        MotionClip style = BvhReader.ReadFile(Repo.SampleClip("dataset-2_walk_masculine_001.bvh"));
        MotionClip[] neutrals = { BvhReader.ReadFile(Repo.SampleClip("dataset-2_walk_normal_001.bvh")) };
        SecondaryFeatureSet set = FeatureExtractor.Extract(style, neutrals).Set;
        Assert.IsNotNull(set.Cycle);
        Assert.IsNotNull(set.Residual, "and movement beyond the cycle (issue 12): the asset must carry it too");
        AssertRoundTrip(set);
    }

    [Test]
    public void SetExtractedWithAnOmegaTolerance_ThroughTheAsset_KeepsIt()
    {
        // The asset used to drop the setting (a set read back from Unity said it stopped at the first maximum).
        MotionClip style = BvhReader.ReadFile(Repo.SampleClip("dataset-2_walk_masculine_001.bvh"));
        MotionClip[] neutrals = { BvhReader.ReadFile(Repo.SampleClip("dataset-2_walk_normal_001.bvh")) };
        SecondaryFeatureSet set = FeatureExtractor.Extract(style, neutrals, new ExtractionOptions { OmegaTolerance = 0.005 }).Set;
        Assert.AreEqual(0.005, set.Settings.OmegaTolerance);
        AssertRoundTrip(set);
    }

    static void AssertRoundTrip(SecondaryFeatureSet set)
    {
        string json = SfSetWriter.Write(set);
        var asset = new StyleFeatureSet();
        asset.LoadJson(json, "test.sfset.json");
        Assert.IsTrue(asset.IsValid(out string message), message);
        string back = SfSetWriter.Write(asset.ToFeatureSet());
        if (back == json) return;
        string[] a = json.Split('\n'), b = back.Split('\n');
        int line = Enumerable.Range(0, System.Math.Min(a.Length, b.Length)).FirstOrDefault(i => a[i] != b[i]);
        Assert.Fail($"JSON differs after the asset, first at line {line + 1}: '{a.ElementAtOrDefault(line)}' became '{b.ElementAtOrDefault(line)}'");
    }
}

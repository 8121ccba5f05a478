using System;
using System.IO;
using System.Linq;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests.PackageTree;

/// <summary>
/// What players ship (Core and Runtime) exposes is exactly the reviewed listing in <c>player-api.approved.txt</c>: a
/// change to the public surface is a diff of that file in the same commit, not a number under a budget. To accept a
/// change, run this test with MOTIONSTYLE_APPROVE_API=1 (it rewrites the file) and review the diff.
/// </summary>
public class PlayerApiTests
{
    static readonly string Approved = Path.Combine(Repo.Root, "Packages", "MotionStyle.Cli.Tests", "PackageTree", "player-api.approved.txt");

    static Type[] PlayerTypes() =>
        typeof(SecondaryFeatureSet).Assembly.GetExportedTypes()
            .Concat(typeof(MotionStyle.StyleFeatureSet).Assembly.GetExportedTypes())
            .ToArray();

    [Test]
    public void PlayerAssemblies_ExportExactlyTheApprovedApi()
    {
        string actual = PublicApiListing.Of(typeof(SecondaryFeatureSet).Assembly, typeof(MotionStyle.StyleFeatureSet).Assembly);
        if (Environment.GetEnvironmentVariable("MOTIONSTYLE_APPROVE_API") == "1")
        {
            File.WriteAllText(Approved, actual);
            Assert.Pass($"wrote {Approved}; review its diff");
        }
        string approved = File.Exists(Approved) ? File.ReadAllText(Approved).Replace("\r\n", "\n") : "";
        if (approved == actual) return;
        string[] want = approved.Split('\n'), got = actual.Split('\n');
        var added = got.Except(want).Take(40).ToArray();
        var removed = want.Except(got).Take(40).ToArray();
        Assert.Fail("The player assemblies' public API differs from player-api.approved.txt (rerun with MOTIONSTYLE_APPROVE_API=1 "
            + "and review the diff).\nadded:\n  " + string.Join("\n  ", added) + "\nremoved:\n  " + string.Join("\n  ", removed));
    }

    [Test]
    public void TheListing_NamesMembersWithTheirSignatures()
    {
        // The listing must see members, not only types: a changed parameter is an API change.
        string listing = PublicApiListing.Of(typeof(SecondaryFeatureSet).Assembly);
        StringAssert.Contains("sealed class MotionStyle.Core.Features.SecondaryFeatureSet", listing);
        StringAssert.Contains("MotionStyle.Core.Signal.LinearInterpolation", listing);
        StringAssert.Contains("public static System.Double FrameOf(System.ReadOnlySpan<System.Double> nonDecreasing, System.Double value)", listing);
    }

    [Test]
    public void TheOfflineTooling_IsNotPartOfThePlayerApi()
    {
        // Writing files, whole-clip foot correction and skate metrics run in the editor and the CLI only (Authoring's
        // Files and Feet). Players read sets (SfSetJson.Read and the DOM it needs stay) but never write them.
        string[] offline = { "BvhWriter", "AtomicFile", "JsonWriter", "JsonBuild", "SfSetWriter", "SfSetWriteOptions", "FootPlantCorrection",
            "CorrectionOptions", "SkateMetric", "SkateReport", "FootSkate" };
        string[] found = PlayerTypes().Select(t => t.Name).Intersect(offline).ToArray();
        Assert.That(found, Is.Empty, "offline types exported by the player assemblies");
        Assert.IsNull(typeof(MotionStyle.StyleFeatureSet).GetMethod("ToJson"), "the player's asset writes no .sfset text");
        Assert.IsNull(typeof(Core.Serialization.SfSetJson).GetMethod("Write"), "Core's SfSetJson only reads");
        Assert.That(typeof(Core.Serialization.JsonValue).GetMethods().Where(m => m.Name is "Set" or "Add" or "NewObject" or "From"),
            Is.Empty, "players read the JSON DOM; building it is Authoring's JsonBuild");
    }

    [Test]
    public void TheModeWordTables_AreNotPartOfThePlayerApi()
    {
        // The string <-> enum tables serve the file format, the asset and the command lines, not game code.
        Assert.IsFalse(PlayerTypes().Any(t => t.Name.StartsWith("ModeWords", StringComparison.Ordinal) || t.Name == "SetModeWords"));
    }
}

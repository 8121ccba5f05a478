using System;
using System.IO;
using System.Text.Json.Nodes;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>
/// Valid inputs at their limits through the tool (issue 25): what the readers accept but the rest cannot carry is
/// refused with exit 2 and one line naming the file, and nothing the tool writes fails its own reader.
/// </summary>
public class CliLimitsTests
{
    string _dir = "";

    [SetUp]
    public void SetUp() => Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-limits-" + Guid.NewGuid().ToString("N")));

    [TearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    static string ShippedSet(string name) => Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Styles", name + ".sfset");

    /// <summary>The shipped elderly set with some top-level fields replaced (JSON values).</summary>
    string EditedSet(string name, params (string key, JsonNode? value)[] edits)
    {
        JsonObject o = JsonNode.Parse(File.ReadAllText(ShippedSet("walk_elderly")))!.AsObject();
        foreach (var (key, value) in edits) o[key] = value;
        string path = Path.Combine(_dir, name);
        File.WriteAllText(path, o.ToJsonString());
        return path;
    }

    static void AssertOneLineNaming(string stderr, string file)
    {
        string[] lines = stderr.TrimEnd().Split('\n');
        Assert.AreEqual(1, lines.Length, stderr);
        StringAssert.StartsWith("error: ", lines[0]);
        StringAssert.Contains(file, lines[0]);
        StringAssert.DoesNotContain("(Parameter '", lines[0]);
    }

    [Test]
    public void Apply_SlowSetAtWeight5_ExitsTwoBeforeAllocating()
    {
        // Before: 285,697 frames (x1024), 3.5 GB and 95 s, exit 0 (OutOfMemoryException under a heap limit).
        string set = EditedSet("slow.sfset", ("speedRatio", 0.25));
        string output = Path.Combine(_dir, "out.bvh");
        var (code, _, stderr) = CliRunner.Run("apply", "-f", set, "--neutral", Repo.SampleClip("dataset-2_walk_normal_003.bvh"), "-o", output, "--weight", "5");
        Assert.AreEqual(2, code, stderr);
        AssertOneLineNaming(stderr, set);
        StringAssert.Contains("1024 times", stderr);
        Assert.IsFalse(File.Exists(output));
    }
}

using System;
using System.IO;
using System.Linq;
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

    /// <summary>The shipped normal_003 walk with one value replaced (frame 4, channel 0: the root's X position).</summary>
    string EditedClip(string name, string value)
    {
        string[] lines = File.ReadAllLines(Repo.SampleClip("dataset-2_walk_normal_003.bvh"));
        int frameTime = Array.FindIndex(lines, l => l.StartsWith("Frame Time", StringComparison.Ordinal));
        string[] row = lines[frameTime + 5].Split(new[] { ' ', '\t' }, StringSplitOptions.RemoveEmptyEntries);
        row[0] = value;
        lines[frameTime + 5] = string.Join(" ", row);
        string path = Path.Combine(_dir, name);
        File.WriteAllLines(path, lines);
        return path;
    }

    [Test]
    public void ConvertApplyAndExtract_OfAClipWithAValueNearDblMax_ExitTwoNamingTheFileAndFrame()
    {
        // Before: convert --fps 60 exited 0 writing NaN tokens its own reader refused; apply wrote 421 NaN frames (exit 0);
        // extract failed with "... (Parameter 'value')" naming no file.
        string clip = EditedClip("big.bvh", "3e307");
        string output = Path.Combine(_dir, "out.bvh");
        foreach (string[] args in new[]
        {
            new[] { "convert", clip, "-o", output, "--fps", "60" },
            new[] { "apply", "-f", ShippedSet("walk_elderly"), "--neutral", clip, "-o", output },
            new[] { "extract", "--style", clip, "--neutral", Repo.SampleClip("dataset-2_walk_normal_001.bvh"), "-o", Path.Combine(_dir, "big.sfset") },
        })
        {
            var (code, _, stderr) = CliRunner.Run(args);
            Assert.AreEqual(2, code, args[0] + ": " + stderr);
            AssertOneLineNaming(stderr, clip);
            StringAssert.Contains("frame 4, channel 0", stderr);
            Assert.IsFalse(File.Exists(output));
        }
    }

    [Test]
    public void ApplyAndConvert_AtARateOutsideTheRange_ExitTwo_AndInfoAgreesWithWhatIsWritten()
    {
        // Before: apply/convert --fps 0.001 wrote Frame Time 1000 (exit 0), which info then refused.
        string clip = Repo.SampleClip("dataset-2_walk_normal_003.bvh");
        string output = Path.Combine(_dir, "out.bvh");
        foreach (string[] args in new[]
        {
            new[] { "convert", clip, "-o", output, "--fps", "0.001" },
            new[] { "convert", clip, "-o", output, "--fps", "1001" },
            new[] { "apply", "-f", ShippedSet("walk_elderly"), "--neutral", clip, "-o", output, "--fps", "0.001" },
        })
        {
            var (code, _, stderr) = CliRunner.Run(args);
            Assert.AreEqual(2, code, string.Join(" ", args) + ": " + stderr);
            StringAssert.Contains("--fps is", stderr);
            StringAssert.Contains("1..1000 Hz", stderr);
            Assert.IsFalse(File.Exists(output));
        }
        Assert.AreEqual(0, CliRunner.Run("convert", clip, "-o", output, "--fps", "1000").code);
        Assert.AreEqual(0, CliRunner.Run("info", output).code, "what convert writes at the top of the range, info reads");
    }

    // Before: exit 1 and 21 lines of help (System.CommandLine's default), where the README promises exit 2 and one line.
    [TestCase("apply --weight abc", "Cannot parse argument 'abc' for option '--weight'")]
    [TestCase("info a.bvh --no-such-option", "--no-such-option")]
    [TestCase("apply -f x.sfset", "Option '--neutral' is required")]
    [TestCase("no-such-command", "no-such-command")]
    public void UsageErrors_ExitTwo_WithOneLine(string commandLine, string expected)
    {
        var (code, stdout, stderr) = CliRunner.Run(commandLine.Split(' '));
        Assert.AreEqual(2, code, stderr);
        string[] lines = stderr.TrimEnd().Split('\n');
        Assert.AreEqual(1, lines.Length, stderr);
        StringAssert.StartsWith("error: ", lines[0]);
        StringAssert.Contains(expected, lines[0]);
        StringAssert.Contains("--help)", lines[0]);
        Assert.AreEqual("", stdout, "no help text on a usage error");
    }

    [Test]
    public void Help_StillExitsZero()
    {
        var (code, stdout, _) = CliRunner.Run("apply", "--help");
        Assert.AreEqual(0, code);
        StringAssert.Contains("--features", stdout);
    }

    [Test]
    public void OutOfRangeOptionsAndUnusableClips_NameTheFile_WithoutDotNetParameterSuffixes()
    {
        string neutral = Repo.SampleClip("dataset-2_walk_normal_003.bvh"), set = ShippedSet("walk_elderly");
        string output = Path.Combine(_dir, "out.bvh");
        // Before: "The style weight must be in [0, 10]. (Parameter 'Weight') got 20."
        var (code, _, stderr) = CliRunner.Run("apply", "-f", set, "--neutral", neutral, "-o", output, "--weight", "20");
        Assert.AreEqual(2, code, stderr);
        AssertOneLineNaming(stderr, set);
        StringAssert.Contains("[0, 10]. (got 20)", stderr);
        // A one-frame clip resampled: before, "Root track has 1 frames, DOFs 0. (Parameter 'root')" naming no file.
        string[] lines = File.ReadAllLines(neutral);
        int framesLine = Array.FindIndex(lines, l => l.StartsWith("Frames:", StringComparison.Ordinal));
        string one = Path.Combine(_dir, "one.bvh");
        File.WriteAllLines(one, lines.Take(framesLine).Append("Frames: 1").Concat(lines.Skip(framesLine + 1).Take(2)));
        var (convertCode, _, convertErr) = CliRunner.Run("convert", one, "-o", output, "--fps", "60");
        if (convertCode != 0)
        {
            Assert.AreEqual(2, convertCode, convertErr);
            AssertOneLineNaming(convertErr, one);
        }
    }
}

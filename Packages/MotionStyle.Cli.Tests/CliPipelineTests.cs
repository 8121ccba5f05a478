using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

public class CliPipelineTests
{
    string _dir = "";

    [SetUp]
    public void SetUp() => Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-cli-" + Guid.NewGuid().ToString("N")));

    [TearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    static (int code, string stdout, string stderr) Run(params string[] args) => CliRunner.Run(args);

    [Test]
    public void ExtractJson_ReportsNeutralScoresBothRatiosAndElapsedMs()
    {
        string set = Path.Combine(_dir, "active.sfset");
        var (code, stdout, stderr) = Run("extract", "--style", Repo.SampleClip("dataset-2_walk_active_001.bvh"),
            "--neutral", Repo.SampleClip("dataset-2_walk_normal_001.bvh"), "--neutral", Repo.SampleClip("dataset-2_walk_normal_002.bvh"), "-o", set, "--json");
        Assert.AreEqual(0, code, stderr);
        JsonElement o = JsonDocument.Parse(stdout).RootElement;
        Assert.AreEqual(2, o.GetProperty("scores").GetArrayLength());
        Assert.That(o.GetProperty("temporalLength").GetDouble(), Is.InRange(0.7, 0.85), "207 / 273 frames, or 265");
        Assert.That(o.GetProperty("temporalCycle").GetDouble(), Is.InRange(0.8, 1.0));
        Assert.AreEqual("cycle", o.GetProperty("temporalUsed").GetString());
        Assert.Greater(o.GetProperty("elapsedMs").GetDouble(), 0);
        Assert.AreEqual(64, SfSetJson.ReadFile(set).DofCount);
    }

    [Test]
    public void ExtractTemporalLength_MakesEq14TheSetsTemporal_AndRejectsAnUnknownValue()
    {
        string set = Path.Combine(_dir, "active.sfset.json");
        var (code, stdout, stderr) = Run("extract", "--style", Repo.SampleClip("dataset-2_walk_active_001.bvh"),
            "--neutral", Repo.SampleClip("dataset-2_walk_normal_001.bvh"), "-o", set, "--json", "--temporal", "length");
        Assert.AreEqual(0, code, stderr);
        JsonElement o = JsonDocument.Parse(stdout).RootElement;
        Assert.AreEqual("length", o.GetProperty("temporalUsed").GetString());
        Assert.AreEqual(o.GetProperty("temporalLength").GetDouble(), o.GetProperty("temporal").GetDouble(), 0.0, "Eq. 14 is the set's temporal");
        Assert.AreEqual((207 - 1) / (273 - 1.0), SfSetJson.ReadFile(set).Temporal.Ratio, 1e-12, "(m_Y - 1) / (m_N - 1) at one rate");
        var bad = Run("extract", "--style", Repo.SampleClip("dataset-2_walk_active_001.bvh"),
            "--neutral", Repo.SampleClip("dataset-2_walk_normal_001.bvh"), "-o", set, "--temporal", "stride");
        Assert.AreEqual(2, bad.code);
        StringAssert.Contains("--temporal", bad.stderr);
    }

    [Test]
    public void Apply_WritesAStyledClip_AndRejectsAnAbsurdWeight()
    {
        string set = Path.Combine(_dir, "e.sfset.json"), output = Path.Combine(_dir, "out.bvh");
        Assert.AreEqual(0, Run("extract", "--style", Repo.SampleClip("dataset-2_walk_elderly_001.bvh"), "--neutral", Repo.SampleClip("dataset-2_walk_normal_001.bvh"), "-o", set).code);
        var (code, stdout, _) = Run("apply", "-f", set, "--neutral", Repo.SampleClip("dataset-2_walk_normal_003.bvh"), "-o", output, "--json");
        Assert.AreEqual(0, code);
        MotionClip clip = BvhReader.ReadFile(output);
        Assert.AreEqual(30.0, clip.FrameRate, 1e-9);
        JsonElement o = JsonDocument.Parse(stdout).RootElement;
        Assert.AreEqual(clip.FrameCount, o.GetProperty("frames").GetInt32());
        Assert.Less(o.GetProperty("skateAfterCmPerFrame").GetDouble(), o.GetProperty("skateBeforeCmPerFrame").GetDouble());
        var bad = Run("apply", "-f", set, "--neutral", Repo.SampleClip("dataset-2_walk_normal_003.bvh"), "-o", output, "--weight", "1e9");
        Assert.AreEqual(2, bad.code);
        StringAssert.Contains("weight", bad.stderr);
    }

    [Test]
    public void Batch_ReportsABrokenClip_AndStillWritesTheOthers()
    {
        string styles = Path.Combine(_dir, "styles");
        Directory.CreateDirectory(styles);
        File.Copy(Repo.SampleClip("dataset-2_walk_active_001.bvh"), Path.Combine(styles, "good.bvh"));
        string text = File.ReadAllText(Repo.SampleClip("dataset-2_walk_masculine_001.bvh"));
        File.WriteAllText(Path.Combine(styles, "broken.bvh"), text.Substring(0, text.Length / 2));
        string neutrals = Path.Combine(_dir, "neutrals");
        Directory.CreateDirectory(neutrals);
        File.Copy(Repo.SampleClip("dataset-2_walk_normal_001.bvh"), Path.Combine(neutrals, "n1.bvh"));
        string output = Path.Combine(_dir, "out");
        var (code, stdout, stderr) = Run("batch", "--styles", styles, "--neutrals", neutrals, "-o", output, "-j", "2");
        Assert.AreEqual(1, code, "a failed clip makes the batch exit non-zero");
        Assert.IsTrue(File.Exists(Path.Combine(output, "good.sfset")));
        Assert.IsFalse(File.Exists(Path.Combine(output, "broken.sfset")));
        StringAssert.Contains("broken", stderr);
        StringAssert.Contains("failed: broken: ", stderr);
        StringAssert.Contains("broken.bvh:", stderr, "the error names the file and line");
        StringAssert.Contains("| good |", stdout);
        Assert.IsTrue(File.Exists(Path.Combine(output, "summary.md")));
        Assert.IsFalse(Directory.GetFiles(output).Any(f => f.EndsWith(".tmp", StringComparison.Ordinal)), "no half-written files");
    }

    [Test]
    public void Demo_RunsOnTheShippedClips()
    {
        var (code, stdout, stderr) = Run("demo", "-o", _dir);
        Assert.AreEqual(0, code, stderr);
        Assert.AreEqual(4, Directory.GetFiles(_dir, "*.sfset").Length);
        Assert.AreEqual(4, Directory.GetFiles(_dir, "*__on__*.bvh").Length);
        StringAssert.Contains("4 of 4 clips done", stdout);
        Assert.IsTrue(File.Exists(Path.Combine(_dir, "report", "index.html")), "the demo writes a playable report");
    }
}

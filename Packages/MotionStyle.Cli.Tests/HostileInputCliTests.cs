using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.Json.Nodes;
using System.Text.RegularExpressions;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>
/// Hostile input through the tool as users run it: headers that claim gigabytes under a 512 MiB heap limit, broken
/// neutrals and targets inside a batch, SF sets that do not fit the clip. Exit 2 (or 1 for a batch), one line naming
/// the file and place, every good result written.
/// </summary>
public class HostileInputCliTests
{
    /// <summary>The heap limit of the issue's containers: 512 MiB.</summary>
    const string HeapLimit = "0x20000000";

    string _dir = "";

    [SetUp]
    public void SetUp() => Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-hostile-" + Guid.NewGuid().ToString("N")));

    [TearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    /// <summary>A skeleton of six-channel joints whose header claims <paramref name="frames"/> frames but holds one frame line.</summary>
    static string HostileHeader(int joints, long frames)
    {
        var sb = new StringBuilder("HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
        for (int j = 1; j < joints; j++) sb.Append($"JOINT J{j}\n{{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
        for (int j = 0; j < joints; j++) sb.Append("}\n");
        sb.Append($"MOTION\nFrames: {frames}\nFrame Time: 0.0333333\n").Append(string.Join(" ", Enumerable.Repeat("0", 6 * joints))).Append('\n');
        return sb.ToString();
    }

    /// <summary>Runs the built tool in a child process with <c>DOTNET_GCHeapHardLimit</c> set, as a limited container would.</summary>
    static (int code, string stdout, string stderr) RunLimited(params string[] args)
    {
        string tool = Path.Combine(AppContext.BaseDirectory, "motionstyle.dll");
        var start = new ProcessStartInfo(Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") is { Length: > 0 } host ? host : "dotnet")
        {
            RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false,
        };
        start.ArgumentList.Add(tool);
        foreach (string a in args) start.ArgumentList.Add(a);
        start.Environment["DOTNET_GCHeapHardLimit"] = HeapLimit;
        start.Environment["DOTNET_gcServer"] = "0";
        using Process p = Process.Start(start)!;
        var stdout = p.StandardOutput.ReadToEndAsync();
        string stderr = p.StandardError.ReadToEnd();
        p.WaitForExit();
        return (p.ExitCode, stdout.Result, stderr);
    }

    // 1 joint x 3e6 frames: the issue's 190-byte file (144 MB before); 8 joints x 1e7 frames claimed 3.8 GB and died
    // of OutOfMemoryException under this limit before; 1e9 frames is over the frame limit.
    [TestCase(1, 3_000_000L, TestName = "Info_Claim3e6Frames_UnderHeapLimit")]
    [TestCase(8, 10_000_000L, TestName = "Info_Claim1e7Frames48Channels_UnderHeapLimit")]
    [TestCase(8, 1_000_000_000L, TestName = "Info_Claim1e9Frames_UnderHeapLimit")]
    public void HostileHeader_UnderHeapLimit_ExitsTwoWithOneLineNamingFileAndLine(int joints, long frames)
    {
        string file = Path.Combine(_dir, "hostile.bvh");
        File.WriteAllText(file, HostileHeader(joints, frames));
        var (code, _, stderr) = RunLimited("info", file);
        Assert.AreEqual(2, code, stderr);
        string[] lines = stderr.TrimEnd().Split('\n');
        Assert.AreEqual(1, lines.Length, stderr);
        StringAssert.IsMatch("^error: " + Regex.Escape(file) + @":\d+: ", lines[0]);
    }

    [Test]
    public void Batch_WithHostileStyleNeutralAndTarget_UnderHeapLimit_WritesEveryGoodResultAndTheSummary()
    {
        string styles = Dir("styles"), neutrals = Dir("neutrals"), targets = Dir("targets"), output = Dir("out");
        File.Copy(Repo.SampleClip("dataset-2_walk_feminine_001.bvh"), Path.Combine(styles, "feminine.bvh"));
        File.WriteAllText(Path.Combine(styles, "hostile_style.bvh"), HostileHeader(8, 10_000_000));
        File.Copy(Repo.SampleClip("dataset-2_walk_normal_001.bvh"), Path.Combine(neutrals, "normal_001.bvh"));
        File.WriteAllText(Path.Combine(neutrals, "hostile_neutral.bvh"), HostileHeader(8, 10_000_000));
        File.Copy(Repo.SampleClip("dataset-2_walk_normal_003.bvh"), Path.Combine(targets, "normal_003.bvh"));
        File.WriteAllText(Path.Combine(targets, "hostile_target.bvh"), HostileHeader(1, 3_000_000));
        // What a run killed between write and rename leaves: a complete temporary beside a missing output.
        string stale = Path.Combine(output, "feminine.sfset.0123abcd.tmp");
        File.WriteAllText(stale, "{}");
        string foreign = Path.Combine(output, "notes.txt.0123abcd.tmp");
        File.WriteAllText(foreign, "not ours to delete");

        var (code, stdout, stderr) = RunLimited("batch", "--styles", styles, "--neutrals", neutrals, "--targets", targets, "-o", output, "-j", "2");

        Assert.AreEqual(1, code, "some inputs failed: " + stderr);
        Assert.IsTrue(File.Exists(Path.Combine(output, "feminine.sfset")), stdout + stderr);
        Assert.IsTrue(File.Exists(Path.Combine(output, "feminine__on__normal_003.bvh")), stdout + stderr);
        string summary = File.ReadAllText(Path.Combine(output, "summary.md"));
        foreach (string failed in new[] { "hostile_style", "neutral hostile_neutral", "target hostile_target" })
            StringAssert.Contains($"| {failed} |", summary);
        StringAssert.Contains("hostile_neutral.bvh:", summary, "the failure names the file and line");
        Assert.IsFalse(File.Exists(stale), "the stale temporary of an output this batch writes is deleted");
        Assert.IsTrue(File.Exists(foreign), "temporaries of other files are left alone");
    }

    [Test]
    public void FolderAsFeatures_SaysItIsAFolder()
    {
        var (code, _, stderr) = CliRunner.Run("apply", "--features", _dir, "--neutral", Repo.SampleClip("dataset-2_walk_normal_003.bvh"), "-o", Path.Combine(_dir, "x.bvh"));
        Assert.AreEqual(2, code);
        Assert.AreEqual($"error: {_dir}: is a folder, not an SF set file", stderr.Trim());
    }

    /// <summary>Clips that do not fit the set, and sets the reader refuses: every message must say where.</summary>
    public static IEnumerable<TestCaseData> MisfitInputs()
    {
        TestCaseData C(string name, string? clipFrom, string? clipTo, string? setEdits, string jsonPath) =>
            new TestCaseData(clipFrom, clipTo, setEdits, jsonPath).SetName(name);
        // Before issue 15: "Joint 3 is 'Torso' in the clip but 'Chest' in the SF set. (Parameter 'skeleton')", no file.
        yield return C("Apply_ClipJointRenamed_NamesFilesAndJsonPath", "JOINT Chest", "JOINT Torso", null, "$.skeleton.joints[3]");
        yield return C("Apply_SpeedRatioTiny_NamesFileAndJsonPath", null, null, "{\"speedRatio\": 1e-300}", "$.speedRatio");
        yield return C("Apply_FpsTiny_NamesFileAndJsonPath", null, null, "{\"fps\": 1e-6}", "$.fps");
        yield return C("Apply_LongStrings_MessageStaysShort", null, null, "{\"styleClip\": \"" + new string('x', 100_000) + "\", \"temporal\": 0}", "$.temporal");
        yield return C("Apply_LongJointName_MessageStaysShort", "JOINT Chest", "JOINT " + new string('C', 100_000), null, "$.skeleton.joints[3]");
    }

    [TestCaseSource(nameof(MisfitInputs))]
    public void MisfitInput_MessageIsOneShortLineNamingFileAndPlace(string? clipFrom, string? clipTo, string? setEdits, string jsonPath)
    {
        string clip = Path.Combine(_dir, "target.bvh");
        string text = File.ReadAllText(Repo.SampleClip("dataset-2_walk_normal_003.bvh"));
        File.WriteAllText(clip, clipFrom == null ? text : text.Replace(clipFrom, clipTo!));
        string set = Path.Combine(_dir, "style.sfset.json");
        var json = JsonNode.Parse(File.ReadAllText(Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Styles", "walk_feminine.sfset")))!.AsObject();
        if (setEdits != null)
            foreach (var edit in JsonNode.Parse(setEdits)!.AsObject().ToList()) json[edit.Key] = edit.Value?.DeepClone();
        File.WriteAllText(set, json.ToJsonString());
        var (code, _, stderr) = CliRunner.Run("apply", "--features", set, "--neutral", clip, "-o", Path.Combine(_dir, "out.bvh"));
        Assert.AreEqual(2, code, stderr);
        string[] lines = stderr.TrimEnd().Split('\n');
        Assert.AreEqual(1, lines.Length, "one line");
        Assert.LessOrEqual(lines[0].Length - "error: ".Length, ErrorText.MaxMessageLength);
        StringAssert.Contains(set, lines[0], "names the set file");
        StringAssert.Contains(jsonPath + ":", lines[0], "names the JSON path");
        Assert.IsFalse(File.Exists(Path.Combine(_dir, "out.bvh")), "nothing is written");
    }

    string Dir(string name) => Directory.CreateDirectory(Path.Combine(_dir, name)).FullName;
}

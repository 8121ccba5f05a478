using System;
using System.IO;
using System.Linq;
using System.Text.Json.Nodes;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Cli.Commands;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>
/// A style clip and its neutral, or a set and its target, in different length units (same skeleton, every bone the same
/// factor longer). Extraction brings the style to the neutrals' unit and says so; apply refuses with exit 2 naming both
/// files and the factor (a set's position tables are derived data: re-extract in the target's unit). Before, both were
/// accepted silently: the styled hips sat at a hundredth of their height, or 94 m up.
/// </summary>
public class CliUnitsTests
{
    string _dir = "";

    [SetUp]
    public void SetUp() => Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-units-" + Guid.NewGuid().ToString("N")));

    [TearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    string InMetres(string sample)
    {
        MotionClip cm = BvhReader.ReadFile(Repo.SampleClip($"dataset-2_walk_{sample}.bvh"));
        string path = Path.Combine(_dir, $"m_{sample}.bvh");
        BvhWriter.WriteFile(ClipUnits.Scaled(cm, 0.01, "m_" + sample), path);
        return path;
    }

    static string Sample(string name) => Repo.SampleClip($"dataset-2_walk_{name}.bvh");

    [Test]
    public void Extract_AMetreStyleOnCentimetreNeutrals_IsScaledToThem_AndSaysSo()
    {
        string set = Path.Combine(_dir, "s.sfset");
        var (code, stdout, stderr) = CliRunner.Run("extract", "--style", InMetres("elderly_001"), "--neutral", Sample("normal_001"), "--neutral", Sample("normal_002"), "-o", set, "--json");
        Assert.AreEqual(0, code, stderr);
        StringAssert.Contains("warning: 'm_elderly_001' is in another length unit than its neutrals", stderr);
        StringAssert.Contains("scaled by 100", stderr);
        JsonArray warnings = JsonNode.Parse(stdout)!["warnings"]!.AsArray();
        Assert.AreEqual(1, warnings.Count, "one warning in --json");
        // The centimetre extraction's speed ratio (the shipped set's 0.664): the style really is in the neutrals' unit now.
        var (_, cmOut, _) = CliRunner.Run("extract", "--style", Sample("elderly_001"), "--neutral", Sample("normal_001"), "--neutral", Sample("normal_002"), "-o", Path.Combine(_dir, "cm.sfset"), "--json");
        Assert.AreEqual(0, JsonNode.Parse(cmOut)!["warnings"]!.AsArray().Count, "no warning for one unit");
        Assert.AreEqual(MotionStyle.Core.Serialization.SfSetJson.ReadFile(Path.Combine(_dir, "cm.sfset")).Temporal.SpeedRatio!.Value,
            MotionStyle.Core.Serialization.SfSetJson.ReadFile(set).Temporal.SpeedRatio!.Value, 1e-6);
    }

    [Test]
    public void Extract_NeutralsInTwoUnits_Exits2NamingBothAndTheFactor()
    {
        string set = Path.Combine(_dir, "s.sfset");
        var (code, _, stderr) = CliRunner.Run("extract", "--style", Sample("elderly_001"), "--neutral", Sample("normal_001"), "--neutral", InMetres("normal_002"), "-o", set);
        Assert.AreEqual(CliErrors.InputError, code);
        StringAssert.StartsWith("error: Clip 'm_normal_002' has the skeleton of neutral 'dataset-2_walk_normal_001' with every bone 0.01 times as long", stderr);
        Assert.IsFalse(File.Exists(set));
    }

    [Test]
    public void Apply_ACentimetreSetOnAMetreTarget_Exits2NamingBothFilesAndTheFactor()
    {
        string set = Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly.sfset");
        string target = InMetres("normal_003"), output = Path.Combine(_dir, "out.bvh");
        var (code, _, stderr) = CliRunner.Run("apply", "-f", set, "--neutral", target, "-o", output);
        Assert.AreEqual(CliErrors.InputError, code);
        StringAssert.StartsWith($"error: {set} on {target}: Clip 'm_normal_003' is in another length unit than the SF set of 'dataset-2_walk_elderly_001': every bone is 0.01 times", stderr);
        Assert.AreEqual(1, stderr.Trim().Split('\n').Length, "one line");
        Assert.IsFalse(File.Exists(output));
    }

    // Skate is printed in the target file's unit and says which: "cm" for a centimetre rig, otherwise "units" with the
    // legs' length (0.801 m here, 80.1 cm in the shipped file). Before, a metre walk's skate read "0.007 cm/frame".
    [Test]
    public void Apply_PrintsSkateInTheFilesUnit_AndSaysWhich()
    {
        string set = Path.Combine(_dir, "m.sfset"), target = InMetres("normal_003");
        Assert.AreEqual(0, CliRunner.Run("extract", "--style", InMetres("elderly_001"), "--neutral", InMetres("normal_001"), "-o", set).code);
        var (code, stdout, stderr) = CliRunner.Run("apply", "-f", set, "--neutral", target, "-o", Path.Combine(_dir, "o.bvh"));
        Assert.AreEqual(0, code, stderr);
        StringAssert.Contains("units/frame (legs 0.801 units long)", stdout);
        StringAssert.DoesNotContain("cm/frame", stdout);
        var (_, json, _) = CliRunner.Run("apply", "-f", set, "--neutral", target, "-o", Path.Combine(_dir, "o.bvh"), "--json");
        Assert.AreEqual("units", (string?)JsonNode.Parse(json)!["lengthUnit"]);
        Assert.AreEqual(0.8007, (double)JsonNode.Parse(json)!["legLength"]!, 0.0001, "m");
        string cmSet = Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly.sfset");
        var (_, cmJson, _) = CliRunner.Run("apply", "-f", cmSet, "--neutral", Sample("normal_003"), "-o", Path.Combine(_dir, "c.bvh"), "--json");
        Assert.AreEqual("cm", (string?)JsonNode.Parse(cmJson)!["lengthUnit"]);
    }
}

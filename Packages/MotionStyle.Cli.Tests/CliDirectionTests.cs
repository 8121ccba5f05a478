using System;
using System.IO;
using System.Text.Json;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>
/// <c>motionstyle apply</c> (offline and <c>--runtime</c>) on a neutral that walks backward: the shipped neutral
/// normal_003 with its frames reversed, under the shipped elderly set (extracted from a forward walk). The summary
/// names the target's direction and says what the direction rule left out; a forward target gets no warning.
/// </summary>
public class CliDirectionTests
{
    string _dir = "";

    [SetUp]
    public void SetUp() => Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-cli-dir-" + Guid.NewGuid().ToString("N")));

    [TearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    static string ElderlySet()
    {
        string stem = Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly");
        return File.Exists(stem + ".sfset") ? stem + ".sfset" : stem + ".sfset.json";
    }

    string Reversed()
    {
        MotionClip clip = BvhReader.ReadFile(Repo.SampleClip("dataset-2_walk_normal_003.bvh"));
        int n = clip.FrameCount, c = clip.ChannelCount;
        var values = new double[clip.Values.Length];
        for (int f = 0; f < n; f++) Array.Copy(clip.Values, (n - 1 - f) * c, values, f * c, c);
        string path = Path.Combine(_dir, "normal_003_backward.bvh");
        BvhWriter.WriteFile(new MotionClip("normal_003_backward", clip.Skeleton, clip.FrameRate, n, values), path, 6);
        return path;
    }

    [TestCase(false)]
    [TestCase(true)]
    public void BackwardTarget_SummarySaysPostureOnly(bool runtime)
    {
        string output = Path.Combine(_dir, "out.bvh");
        var args = runtime
            ? new[] { "apply", "-f", ElderlySet(), "--neutral", Reversed(), "-o", output, "--json", "--runtime", "--fps", "30" }
            : new[] { "apply", "-f", ElderlySet(), "--neutral", Reversed(), "-o", output, "--json" };
        var r = CliRunner.Run(args);
        Assert.AreEqual(0, r.code, r.stderr);
        JsonElement o = JsonDocument.Parse(r.stdout).RootElement;
        Assert.AreEqual("backward", o.GetProperty("travel").GetString());
        JsonElement warnings = o.GetProperty("warnings");
        Assert.AreEqual(1, warnings.GetArrayLength());
        Assert.AreEqual($"target walks backward; style from a forward walk: posture only ({MotionStyle.Core.Playback.DirectionRule.PostureOnlyWeight * 100:0} %)", warnings[0].GetString());
        StringAssert.Contains("warning: target walks backward", r.stderr);
    }

    // A neutral that walks forward, then back the way it came (normal_003, then its frames reversed: the pose and the
    // position continue, the velocity turns round at the join). The runtime path follows the direction of the pose shown
    // (as Unity's root motion does): the first change is to backward, after the pose reaches the join (target time T
    // shown at output time T x the cycle ratio, 0.95 for elderly) and within the smoothed velocity's 1.5 s to turn round.
    // (Later the elderly walk's shorter strides loop the target's cycles, forward ones included: more changes follow.)
    [Test]
    public void ForwardThenBackward_Runtime_FollowsTheTurn()
    {
        MotionClip clip = BvhReader.ReadFile(Repo.SampleClip("dataset-2_walk_normal_003.bvh"));
        int n = clip.FrameCount, c = clip.ChannelCount;
        var values = new double[2 * clip.Values.Length];
        Array.Copy(clip.Values, values, clip.Values.Length);
        for (int f = 0; f < n; f++) Array.Copy(clip.Values, (n - 1 - f) * c, values, (n + f) * c, c);
        string target = Path.Combine(_dir, "normal_003_there_and_back.bvh");
        BvhWriter.WriteFile(new MotionClip("normal_003_there_and_back", clip.Skeleton, clip.FrameRate, 2 * n, values), target, 6);
        double cycleRatio = MotionStyle.Core.Serialization.SfSetJson.ReadFile(ElderlySet()).Temporal.Ratio;

        var r = CliRunner.Run("apply", "-f", ElderlySet(), "--neutral", target, "-o", Path.Combine(_dir, "out.bvh"), "--json", "--runtime", "--fps", "30", "--no-foot-ik");
        Assert.AreEqual(0, r.code, r.stderr);
        JsonElement o = JsonDocument.Parse(r.stdout).RootElement;
        // As a whole the clip goes nowhere: it binds in place and takes forward at the first frame.
        Assert.AreEqual("inPlace", o.GetProperty("travel").GetString());
        JsonElement changes = o.GetProperty("directionChanges");
        TestContext.WriteLine(changes.ToString());
        Assert.AreEqual("forward", changes[0].GetProperty("travel").GetString());
        Assert.Less(changes[0].GetProperty("seconds").GetDouble(), 0.1, "at the first frames, s");
        JsonElement first = changes[1];
        Assert.AreEqual("backward", first.GetProperty("travel").GetString());
        double join = clip.DurationSeconds * cycleRatio;
        Assert.That(first.GetProperty("seconds").GetDouble(), Is.InRange(join, join + 1.5), "after the pose reaches the join, s");
        StringAssert.Contains($"target walks backward; style from a forward walk: posture only ({MotionStyle.Core.Playback.DirectionRule.PostureOnlyWeight * 100:0} %)", o.GetProperty("warnings").ToString());
    }

    [Test]
    public void ForwardTarget_HasNoWarning()
    {
        var r = CliRunner.Run("apply", "-f", ElderlySet(), "--neutral", Repo.SampleClip("dataset-2_walk_normal_003.bvh"), "-o", Path.Combine(_dir, "out.bvh"), "--json");
        Assert.AreEqual(0, r.code, r.stderr);
        JsonElement o = JsonDocument.Parse(r.stdout).RootElement;
        Assert.AreEqual("forward", o.GetProperty("travel").GetString());
        Assert.AreEqual(0, o.GetProperty("warnings").GetArrayLength());
    }
}

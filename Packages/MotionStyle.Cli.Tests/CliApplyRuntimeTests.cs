using System;
using System.IO;
using System.Text.Json;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary><c>motionstyle apply --runtime</c>: the runtime's per-frame code on BVH, held to the offline <c>apply</c>.</summary>
public class CliApplyRuntimeTests
{
    string _dir = "";

    [SetUp]
    public void SetUp() => Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-cli-rt-" + Guid.NewGuid().ToString("N")));

    [TearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    // The shipped set: `.sfset`, or the older `.sfset.json` name.
    static string SampleSet(string style)
    {
        string stem = Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Styles", $"walk_{style}");
        return File.Exists(stem + ".sfset") ? stem + ".sfset" : stem + ".sfset.json";
    }

    // Mean distance of every joint from its place in the other clip, both relative to the hips, frame by frame over
    // the shorter clip, cm (what the body-frame error measures, without its time alignment: the two are in step).
    static double MeanHipsRelativeDistanceCm(MotionClip a, MotionClip b)
    {
        Vec3[] p = ForwardKinematics.WorldPositions(a), q = ForwardKinematics.WorldPositions(b);
        int joints = a.Skeleton.JointCount, hips = a.Skeleton.IndexOf("Hips"), frames = Math.Min(a.FrameCount, b.FrameCount);
        double sum = 0;
        for (int f = 0; f < frames; f++)
            for (int j = 0; j < joints; j++)
                sum += Vec3.Distance(p[f * joints + j] - p[f * joints + hips], q[f * joints + j] - q[f * joints + hips]);
        return sum / (frames * joints);
    }

    // Without foot correction both run the same model; with it the runtime plants per frame as the job does (no
    // look-ahead) and the offline loop plans each stance, 0.45 cm apart here (RuntimeApplicationTests holds that part).
    [Test]
    public void ApplyRuntime_WithJitteredSteps_MatchesApply_AndReportsTheElderlyTiming()
    {
        string offline = Path.Combine(_dir, "offline.bvh"), runtime = Path.Combine(_dir, "runtime.bvh");
        string neutral = Repo.SampleClip("dataset-2_walk_normal_003.bvh");
        var a = CliRunner.Run("apply", "-f", SampleSet("elderly"), "--neutral", neutral, "-o", offline, "--fps", "60", "--no-foot-ik", "--json");
        Assert.AreEqual(0, a.code, a.stderr);
        var b = CliRunner.Run("apply", "-f", SampleSet("elderly"), "--neutral", neutral, "-o", runtime, "--runtime", "--fps", "60", "--dt-jitter", "0.3", "--no-foot-ik", "--json");
        Assert.AreEqual(0, b.code, b.stderr);
        JsonElement o = JsonDocument.Parse(b.stdout).RootElement;
        // The shipped elderly set: speed ratio 0.6641 (the walk lasts 1 / 0.6641 = 1.51 times as long), cycle ratio 0.9504.
        Assert.AreEqual(1 / 0.6640916011006784, o.GetProperty("timeScale").GetDouble(), 1e-9);
        Assert.AreEqual(0.9504, o.GetProperty("cadenceScale").GetDouble(), 1e-9);
        MotionClip x = BvhReader.ReadFile(offline), y = BvhReader.ReadFile(runtime);
        Assert.AreEqual(60.0, y.FrameRate, 1e-9);
        Assert.AreEqual(x.FrameCount, y.FrameCount, 0.01 * x.FrameCount, "duration within 1 %");
        double error = MeanHipsRelativeDistanceCm(y, x);
        TestContext.WriteLine($"apply --runtime vs apply, elderly, 60 fps, jitter 0.3: mean hips-relative joint distance {error:F4} cm");
        Assert.Less(error, 0.3, "cm, mean joint distance (the issue's bound on the body-frame error)");
    }

    [Test]
    public void ApplyRuntime_RejectsJitterWithoutRuntime_AndAbsurdJitter()
    {
        string output = Path.Combine(_dir, "out.bvh"), neutral = Repo.SampleClip("dataset-2_walk_normal_003.bvh");
        var a = CliRunner.Run("apply", "-f", SampleSet("elderly"), "--neutral", neutral, "-o", output, "--dt-jitter", "0.3");
        Assert.AreNotEqual(0, a.code);
        StringAssert.Contains("--runtime", a.stderr + a.stdout);
        var b = CliRunner.Run("apply", "-f", SampleSet("elderly"), "--neutral", neutral, "-o", output, "--runtime", "--dt-jitter", "2");
        Assert.AreNotEqual(0, b.code);
        Assert.IsFalse(File.Exists(output), "nothing written on bad input");
    }
}

using System;
using System.IO;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Cli.Commands;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>Clips that cannot be used as asked: exit 2 with one line naming the clip, like any bad input.</summary>
public class CliDataErrorTests
{
    string _dir = "";

    [SetUp]
    public void SetUp() => Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-data-" + Guid.NewGuid().ToString("N")));

    [TearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    /// <summary>The first <paramref name="frames"/> frames of a shipped clip, written as <paramref name="name"/>.bvh.</summary>
    string Cropped(string sample, int frames, string name)
    {
        MotionClip clip = BvhReader.ReadFile(Repo.SampleClip(sample));
        var values = new double[frames * clip.ChannelCount];
        Array.Copy(clip.Values, values, values.Length);
        string path = Path.Combine(_dir, name + ".bvh");
        BvhWriter.WriteFile(new MotionClip(name, clip.Skeleton, clip.FrameRate, frames, values), path, 6);
        return path;
    }

    [Test]
    public void Extract_ATooShortStyleClip_Exits2NamingIt()
    {
        string stub = Cropped("dataset-2_walk_elderly_001.bvh", 5, "stub");
        var (code, _, stderr) = CliRunner.Run("extract", "--style", stub, "--neutral", Repo.SampleClip("dataset-2_walk_normal_001.bvh"), "-o", Path.Combine(_dir, "s.sfset"));
        Assert.AreEqual(CliErrors.InputError, code);
        StringAssert.StartsWith("error: Clip 'stub' lasts 0.133 s (5 frames at 30 Hz): too short to analyse", stderr);
        Assert.IsFalse(File.Exists(Path.Combine(_dir, "s.sfset")));
    }

    [Test]
    public void Extract_PhaseAlignmentOfAStandingClip_Exits2NamingIt()
    {
        // Half a second of a walk's start holds no alternating swing peaks: not a gait.
        string still = Cropped("dataset-2_walk_elderly_001.bvh", 15, "still");
        var (code, _, stderr) = CliRunner.Run("extract", "--style", still, "--neutral", Repo.SampleClip("dataset-2_walk_normal_001.bvh"),
            "-o", Path.Combine(_dir, "s.sfset"), "--alignment", "phase");
        Assert.AreEqual(CliErrors.InputError, code);
        StringAssert.Contains("Clip 'still' shows no alternating steps", stderr);
    }

    [Test]
    public void Apply_BlendingASetExtractedByCotw_Exits2NamingTheSet()
    {
        string cotw = Path.Combine(_dir, "cotw.sfset"), phase = Path.Combine(_dir, "phase.sfset");
        string neutral = Repo.SampleClip("dataset-2_walk_normal_001.bvh");
        Assert.AreEqual(0, CliRunner.Run("extract", "--style", Repo.SampleClip("dataset-2_walk_active_001.bvh"), "--neutral", neutral, "-o", cotw, "--alignment", "cotw").code);
        Assert.AreEqual(0, CliRunner.Run("extract", "--style", Repo.SampleClip("dataset-2_walk_elderly_001.bvh"), "--neutral", neutral, "-o", phase).code);
        string target = Repo.SampleClip("dataset-2_walk_normal_003.bvh"), output = Path.Combine(_dir, "out.bvh");
        var (code, _, stderr) = CliRunner.Run("apply", "-f", phase, "-f", cotw, "--neutral", target, "-o", output);
        Assert.AreEqual(CliErrors.InputError, code);
        StringAssert.Contains("'dataset-2_walk_active_001' was extracted with CoTW alignment", stderr);
        Assert.AreEqual(0, CliRunner.Run("apply", "-f", phase, "-f", cotw, "--neutral", target, "-o", output, "--alignment", "phase").code, "asked for, the phase blend runs");
    }

    [Test]
    public void TypedDataErrors_AreExpectedFailures()
    {
        Assert.IsTrue(CliErrors.IsExpected(new MotionDataException("c", "is constant.")));
        Assert.IsTrue(CliErrors.IsExpected(new MotionFormatException("f.bvh", 3, "bad")));
        Assert.IsFalse(CliErrors.IsExpected(new NullReferenceException()), "a bug is not bad input");
    }
}

using System;
using System.IO;
using System.Linq;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>
/// A batch split into shards (as a Kubernetes Indexed Job or a CI matrix runs it) and merged must give the bytes one
/// unsharded run gives: every SF set, every styled clip and both summaries. Only timings.json, which holds measured
/// milliseconds, may differ.
/// </summary>
public class CliBatchShardTests
{
    static readonly string Clips = Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Clips");
    static readonly string Target = Repo.SampleClip("dataset-2_walk_normal_003.bvh");
    string _dir = "";
    string _whole = "";

    [OneTimeSetUp]
    public void RunUnsharded()
    {
        Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-shard-" + Guid.NewGuid().ToString("N")));
        _whole = Path.Combine(_dir, "whole");
        var (code, _, stderr) = CliRunner.Run("batch", "--styles", Clips, "--neutrals", Clips, "--targets", Target, "-o", _whole, "-j", "2");
        Assert.AreEqual(0, code, stderr);
    }

    [OneTimeTearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    [TestCase(1)]
    [TestCase(2)]
    [TestCase(3)]
    public void ShardsInTheirOwnFolders_MergeToTheUnshardedBytes(int shards)
    {
        string[] folders = Enumerable.Range(1, shards).Select(k => Path.Combine(_dir, $"n{shards}", $"shard{k}")).ToArray();
        int clips = 0;
        for (int k = 1; k <= shards; k++)
        {
            var (code, _, stderr) = CliRunner.Run("batch", "--styles", Clips, "--neutrals", Clips, "--targets", Target, "-o", folders[k - 1], "-j", "1", "--shard", $"{k}/{shards}");
            Assert.AreEqual(0, code, stderr);
            Assert.IsFalse(File.Exists(Path.Combine(folders[k - 1], "summary.json")), "a shard leaves the summary to the merge");
            int mine = Directory.GetFiles(folders[k - 1], "*.sfset").Length;
            Assert.AreEqual(4 / shards + (k <= 4 % shards ? 1 : 0), mine, $"shard {k}/{shards} takes every {shards}-th of the 4 clips");
            clips += mine;
        }
        Assert.AreEqual(4, clips);
        string merged = Path.Combine(_dir, $"n{shards}", "merged");
        var merge = CliRunner.Run(new[] { "batch-merge" }.Concat(folders).Concat(new[] { "-o", merged }).ToArray());
        Assert.AreEqual(0, merge.code, merge.stderr);
        AssertSameResults(_whole, merged);
    }

    [Test]
    public void ShardsInOneSharedFolder_MergeInPlace()
    {
        string shared = Path.Combine(_dir, "shared");
        for (int k = 1; k <= 3; k++)
            Assert.AreEqual(0, CliRunner.Run("batch", "--styles", Clips, "--neutrals", Clips, "--targets", Target, "-o", shared, "--shard", $"{k}/3").code);
        var merge = CliRunner.Run("batch-merge", shared, "-o", shared);
        Assert.AreEqual(0, merge.code, merge.stderr);
        foreach (string shardFile in Directory.GetFiles(shared, "shard-*-of-3.json")) File.Delete(shardFile);
        AssertSameResults(_whole, shared);
    }

    [Test]
    public void MergeWithAShardMissing_FailsAndNamesIt()
    {
        string folder = Path.Combine(_dir, "partial");
        Assert.AreEqual(0, CliRunner.Run("batch", "--styles", Clips, "--neutrals", Clips, "-o", folder, "--shard", "1/2").code);
        var (code, _, stderr) = CliRunner.Run("batch-merge", folder, "-o", Path.Combine(_dir, "partial-merged"));
        Assert.AreEqual(2, code);
        StringAssert.Contains("2/2 missing", stderr);
        Assert.IsFalse(File.Exists(Path.Combine(_dir, "partial-merged", "summary.json")));
    }

    [TestCase("0/3")]
    [TestCase("4/3")]
    [TestCase("2")]
    public void ABadShard_IsAUsageError(string shard)
    {
        var (code, _, stderr) = CliRunner.Run("batch", "--styles", Clips, "--neutrals", Clips, "-o", Path.Combine(_dir, "bad"), "--shard", shard);
        Assert.AreEqual(2, code);
        StringAssert.Contains("--shard", stderr);
    }

    static void AssertSameResults(string expectedFolder, string actualFolder)
    {
        string[] expected = Files(expectedFolder), actual = Files(actualFolder);
        CollectionAssert.AreEqual(expected, actual, "the same files");
        Assert.AreEqual(4 + 4 + 2, expected.Length, "4 SF sets, 4 styled clips, summary.md and summary.json");
        foreach (string name in expected)
            CollectionAssert.AreEqual(File.ReadAllBytes(Path.Combine(expectedFolder, name)), File.ReadAllBytes(Path.Combine(actualFolder, name)), name);
    }

    static string[] Files(string folder) =>
        Directory.GetFiles(folder).Select(Path.GetFileName).Where(n => n != "timings.json").OrderBy(n => n, StringComparer.Ordinal).ToArray()!;
}

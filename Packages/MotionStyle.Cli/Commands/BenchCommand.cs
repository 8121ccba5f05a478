using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Diagnostics;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// <c>motionstyle bench</c>: the tool's own benchmark of the extraction pipeline and the BVH reader, median of
/// repeated warm runs on one thread. Compare ratios within one run; absolute times vary between machines and runs.
/// </summary>
public static class BenchCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var clips = new Option<string>("--clips") { Description = "Folder of Bandai-style clips (dataset-2_walk_*.bvh).", Required = true };
        var repeats = new Option<int>("--repeats") { Description = "Timed runs per case (median reported).", DefaultValueFactory = _ => 5 };
        var runs = new Option<int>("--runs") { Description = "Runs of each whole command timed from outside (median reported; 0 skips them).", DefaultValueFactory = _ => 3 };
        var command = new Command("bench", "Benchmark whole commands as a user meets them (cold extract, batch per clip), extraction in-process (and how it scales) and BVH reading.") { clips, repeats, runs };
        command.SetAction(r => CliErrors.Run(() => Run(r.GetValue(clips)!, Math.Clamp(r.GetValue(repeats), 1, 100), Console.Out, Math.Clamp(r.GetValue(runs), 0, 50))));
        return command;
    }

    /// <summary>Runs the benchmark and prints a table.</summary>
    public static int Run(string folder, int repeats, TextWriter o, int runs = 3)
    {
        string[] files = Directory.GetFiles(folder, "*.bvh").OrderBy(f => f, StringComparer.Ordinal).ToArray();
        string[] neutralFiles = files.Where(f => f.Contains("_normal_")).ToArray();
        string? styleFile = files.FirstOrDefault(f => !f.Contains("_normal_"));
        if (neutralFiles.Length == 0 || styleFile == null) throw new ArgumentException($"{folder} needs normal and styled clips.");

        // First what a user meets: whole commands, in fresh processes, on the longest stylistic clip.
        if (runs > 0)
        {
            string longest = files.Where(f => !f.Contains("_normal_")).OrderByDescending(f => new FileInfo(f).Length).First();
            BenchWholeCommands.Run(longest, neutralFiles, runs, o);
            o.WriteLine();
        }

        // Reader throughput.
        long bytes = files.Sum(f => new FileInfo(f).Length);
        int frames = 0;
        double readMs = Median(repeats, () => { frames = 0; foreach (string f in files) frames += BvhReader.ReadFile(f).FrameCount; });
        o.WriteLine($"BVH reader: {files.Length} files, {bytes / 1e6:F2} MB, {frames} frames in {readMs:F1} ms = {bytes / 1e6 / (readMs / 1000):F0} MB/s, {frames / (readMs / 1000):F0} frames/s");

        MotionClip style = BvhReader.ReadFile(styleFile);
        var cold = Stopwatch.StartNew();
        FeatureExtractor.Extract(Crop(style, 10.0), new[] { BvhReader.ReadFile(neutralFiles[0]) });
        o.WriteLine($"first extraction in this process (JIT included): {cold.Elapsed.TotalMilliseconds:F0} ms");
        var neutralClips = neutralFiles.Select(BvhReader.ReadFile).ToList();
        var neutrals = Enumerable.Range(0, 5).Select(i => neutralClips[i % neutralClips.Count]).ToList();

        // The headline case: a 10 s, 60-DOF clip at 60 fps against 5 neutrals, CoTW search included.
        MotionClip tenSeconds = Crop(style, 10.0);
        var options = new ExtractionOptions();
        double headline = Median(repeats, () => FeatureExtractor.Extract(tenSeconds, neutrals, options));
        int dofs = FeatureExtractor.Extract(tenSeconds, neutrals, options).Set.DofCount;
        o.WriteLine($"extract 10 s x {dofs} DOFs at 60 fps vs 5 neutrals (CoTW grid searched): {headline:F1} ms (median of {repeats})");
        var fixedCotw = new ExtractionOptions { Cotw = new CotwOptions { SegmentLengthFrames = 30, SlackFrames = 6 } };
        o.WriteLine($"  same with CoTW fixed (segment 30, slack 6): {Median(repeats, () => FeatureExtractor.Extract(tenSeconds, neutrals, fixedCotw)):F1} ms");

        o.WriteLine();
        o.WriteLine("| case | ms |");
        o.WriteLine("| --- | ---: |");
        foreach (double seconds in new[] { 2.5, 5.0, 10.0 })
            o.WriteLine($"| clip {seconds:F1} s, 5 neutrals | {Median(repeats, () => FeatureExtractor.Extract(Crop(style, seconds), neutrals, options)):F1} |");
        foreach (int library in new[] { 1, 2, 5 })
            o.WriteLine($"| clip 10 s, {library} neutral(s) | {Median(repeats, () => FeatureExtractor.Extract(tenSeconds, neutrals.Take(library).ToList(), options)):F1} |");
        foreach (double keep in new[] { 0.25, 0.5, 1.0 })
        {
            var weighted = new ExtractionOptions { WeightOfJoint = j => GaitWeights.ForJoint(j) };
            MotionClip[] subset = KeepJoints(tenSeconds, neutrals, keep, out int kept);
            o.WriteLine($"| clip 10 s, 5 neutrals, ~{kept} DOFs | {Median(repeats, () => FeatureExtractor.Extract(subset[0], subset.Skip(1).ToList(), weighted)):F1} |");
        }
        return 0;
    }

    static double Median(int repeats, Action action)
    {
        // Warm past tiered compilation (tier-1 code arrives after ~30 calls and a 100 ms delay), so steady state is timed.
        for (int i = 0; i < 32; i++) action();
        System.Threading.Thread.Sleep(250);
        for (int i = 0; i < 4; i++) action();
        var times = new List<double>();
        for (int i = 0; i < repeats; i++)
        {
            var w = Stopwatch.StartNew();
            action();
            times.Add(w.Elapsed.TotalMilliseconds);
        }
        times.Sort();
        return times[times.Count / 2];
    }

    static MotionClip Crop(MotionClip clip, double seconds)
    {
        int frames = Math.Min(clip.FrameCount, (int)Math.Round(seconds * clip.FrameRate) + 1);
        var values = new double[frames * clip.ChannelCount];
        Array.Copy(clip.Values, values, values.Length);
        return new MotionClip(clip.Name, clip.Skeleton, clip.FrameRate, frames, values);
    }

    /// <summary>Freezes the rotations of all but a share of the joints (frozen channels become constant and drop out).</summary>
    static MotionClip[] KeepJoints(MotionClip style, IReadOnlyList<MotionClip> neutrals, double share, out int keptDofs)
    {
        var all = new List<MotionClip> { style };
        all.AddRange(neutrals);
        Skeleton s = style.Skeleton;
        int keep = Math.Max(2, (int)Math.Round(s.JointCount * share));
        var result = all.Select(c =>
        {
            MotionClip copy = c.WithName(c.Name);
            for (int j = keep; j < s.JointCount; j++)
                foreach (int ch in s.RotationChannels(j))
                    for (int f = 0; f < copy.FrameCount; f++) copy.Values[f * copy.ChannelCount + ch] = 0;
            return copy;
        }).ToArray();
        keptDofs = DofLayout.Create(result, RotationMode.LogMap).DofCount;
        return result;
    }
}

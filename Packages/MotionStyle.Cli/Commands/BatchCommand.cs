using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Cli.Batch;
using Spectre.Console;

namespace MotionStyle.Cli.Commands;

/// <summary><c>motionstyle batch --styles DIR --neutrals DIR -o DIR [--targets DIR] [--jobs N]</c>.</summary>
public static class BatchCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var styles = new Option<string>("--styles") { Description = "Folder (or file) of stylistic BVH clips; in a mixed folder, clips named *_normal_* are left out.", Required = true };
        var neutrals = new Option<string>("--neutrals") { Description = "Folder of neutral BVH clips (in a mixed folder: the *_normal_* ones).", Required = true };
        var targets = new Option<string?>("--targets") { Description = "Folder or file of neutral clips to apply every style to (optional)." };
        var output = new Option<string>("--output", "-o") { Description = "Output folder.", Required = true };
        var jobs = new Option<int>("--jobs", "-j") { Description = "Parallel clips (default: all cores).", DefaultValueFactory = _ => Environment.ProcessorCount };
        var shard = new Option<string?>("--shard") { Description = "K/N: process shard K of N (every N-th clip by file name, from the K-th); 'batch-merge' joins the shards." };
        var shared = new ExtractCommand.Shared();
        var command = new Command("batch", "Extract SF sets from a folder of clips on all cores, optionally applying each to target neutrals; writes a summary.") { styles, neutrals, targets, output, jobs, shard };
        foreach (Option o in shared.All) command.Options.Add(o);
        command.SetAction(r => CliErrors.Run(() =>
        {
            bool sameFolder = Path.GetFullPath(r.GetValue(styles)!) == Path.GetFullPath(r.GetValue(neutrals)!);
            string[] styleFiles = Clips(r.GetValue(styles)!).Where(f => !sameFolder || !IsNeutral(f)).ToArray();
            string[] neutralFiles = Clips(r.GetValue(neutrals)!).Where(f => !sameFolder || IsNeutral(f)).ToArray();
            string[] targetFiles = r.GetValue(targets) is string t ? Clips(t).ToArray() : Array.Empty<string>();
            if (styleFiles.Length == 0) throw new ArgumentException($"No stylistic .bvh clips in {r.GetValue(styles)}.");
            (int k, int n)? part = r.GetValue(shard) is string text ? BatchPlan.ParseShard(text) : null;
            return RunAndReport(styleFiles, neutralFiles, targetFiles, r.GetValue(output)!, shared.Build(r), Math.Clamp(r.GetValue(jobs), 1, 64), part, shared.WriteOptions(r));
        }));
        return command;
    }

    /// <summary>
    /// Runs a batch (or shard <paramref name="shard"/> of it) with a progress bar, writes summary.md, summary.json and
    /// timings.json (a shard: its shard-K-of-N.json), prints the table; exit 1 if any clip failed.
    /// </summary>
    public static int RunAndReport(string[] styleFiles, string[] neutralFiles, string[] targetFiles, string output, ExtractionOptions options, int jobs,
        (int Shard, int Shards)? shard = null, SfSetWriteOptions? write = null)
    {
        IReadOnlyList<BatchItem> all = BatchPlan.Order(styleFiles);
        IReadOnlyList<BatchItem> items = shard is (int k, int n) ? BatchPlan.Shard(all, k, n) : all;
        var console = AnsiConsole.Create(new AnsiConsoleSettings { Out = new AnsiConsoleOutput(Console.Error) });
        IReadOnlyList<BatchRow> rows = Array.Empty<BatchRow>();
        var watch = System.Diagnostics.Stopwatch.StartNew();
        bool strict = shard != null; // a shard fails fast on an unreadable neutral or target (see BatchRunner.Run)
        if (Console.IsErrorRedirected)
            rows = BatchRunner.Run(items, neutralFiles, targetFiles, output, options, jobs, row => Console.Error.WriteLine($"  {row.Style}: {(row.Error == null ? "ok" : "FAILED")} ({row.Milliseconds:F0} ms)"), default, strict, write);
        else
            console.Progress().AutoClear(true).Start(ctx =>
            {
                ProgressTask task = ctx.AddTask($"extracting {items.Count} clips", maxValue: Math.Max(1, items.Count));
                rows = BatchRunner.Run(items, neutralFiles, targetFiles, output, options, jobs, _ => task.Increment(1), default, strict, write);
            });
        string markdown;
        if (shard is (int sk, int sn))
        {
            BatchFiles.WriteShard(output, sk, sn, all.Count, items, rows);
            markdown = BatchFiles.Markdown(rows);
        }
        else markdown = BatchFiles.WriteSummaries(output, rows);
        Console.Write(markdown);
        var failed = rows.Where(x => x.Error != null).ToList();
        string part = shard is (int pk, int pn) ? $" (shard {pk}/{pn} of {all.Count} clips; merge with 'motionstyle batch-merge')" : "";
        Console.WriteLine($"{rows.Count - failed.Count} of {rows.Count} clips done in {watch.Elapsed.TotalSeconds:F1} s on {jobs} thread(s){part}; results in {output}");
        foreach (BatchRow f in failed) Console.Error.WriteLine($"failed: {f.Style}: {f.Error}");
        return failed.Count > 0 ? 1 : 0;
    }

    static bool IsNeutral(string file) => Path.GetFileName(file).Contains("_normal_", StringComparison.OrdinalIgnoreCase);

    static string[] Clips(string path)
    {
        if (File.Exists(path)) return new[] { path };
        if (!Directory.Exists(path)) throw new DirectoryNotFoundException($"{path} is neither a file nor a folder.");
        return Directory.GetFiles(path, "*.bvh", SearchOption.AllDirectories).OrderBy(f => f, StringComparer.Ordinal).ToArray();
    }
}

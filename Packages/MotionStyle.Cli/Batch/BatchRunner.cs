using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using MotionStyle.Core.Translation;

namespace MotionStyle.Cli.Batch;

/// <summary>One row of a batch summary.</summary>
public sealed record BatchRow(string Style, string? Neutral, double? Score, double? Temporal, string? TemporalSource, double Milliseconds, string? Output, string? Error,
    IReadOnlyList<(string Target, string Path, double? SkateBefore, double? SkateAfter)> Applied);

/// <summary>
/// Extracts every stylistic clip against a neutral library on all cores, writes one .sfset per clip and,
/// when targets are given, the styled BVH of each clip on each target. A failing clip is reported and skipped;
/// every other result is still written. A neutral or target that cannot be read is reported as a failed row and left out.
/// </summary>
public static class BatchRunner
{
    /// <summary>Runs the batch; <paramref name="progress"/> is called once per finished clip (from worker threads).</summary>
    public static IReadOnlyList<BatchRow> Run(IReadOnlyList<string> styleFiles, IReadOnlyList<string> neutralFiles, IReadOnlyList<string> targetFiles,
        string outputFolder, ExtractionOptions options, int parallelism, Action<BatchRow>? progress = null, CancellationToken cancel = default)
    {
        if (neutralFiles.Count == 0) throw new ArgumentException("The neutral library is empty.");
        Directory.CreateDirectory(outputFolder);
        DeleteStaleTemporaries(outputFolder, styleFiles, targetFiles);
        // Neutrals and targets are read once. One that cannot be read is a failed row of its own and is left out: every
        // style is still extracted against the readable neutrals and applied to the readable targets.
        var inputFailures = new List<BatchRow>();
        List<MotionClip> neutrals = ReadInputs(neutralFiles, "neutral", inputFailures);
        List<MotionClip> targets = ReadInputs(targetFiles, "target", inputFailures);
        var rows = new ConcurrentDictionary<int, BatchRow>();
        Parallel.For(0, styleFiles.Count, new ParallelOptions { MaxDegreeOfParallelism = Math.Max(1, parallelism), CancellationToken = cancel }, i =>
        {
            BatchRow row = RunOne(styleFiles[i], neutrals, targets, outputFolder, options);
            rows[i] = row;
            progress?.Invoke(row);
        });
        return inputFailures.Concat(Enumerable.Range(0, styleFiles.Count).Select(i => rows[i])).ToList();
    }

    static List<MotionClip> ReadInputs(IReadOnlyList<string> files, string role, List<BatchRow> failures)
    {
        var clips = new List<MotionClip>();
        foreach (string file in files)
        {
            try { clips.Add(BvhReader.ReadFile(file)); }
            catch (Exception e) when (Commands.CliErrors.IsExpected(e))
            {
                failures.Add(new BatchRow($"{role} {Path.GetFileNameWithoutExtension(file)}", null, null, null, null, 0, null, Commands.CliErrors.OneLine(e),
                    Array.Empty<(string, string, double?, double?)>()));
            }
        }
        return clips;
    }

    /// <summary>
    /// A run killed between writing an output and renaming it leaves "OUTPUT.&lt;tag&gt;.tmp" (see <see cref="AtomicFile"/>); the
    /// next run deletes those of the outputs it writes. Only its own: another batch may be writing into the same folder.
    /// </summary>
    static void DeleteStaleTemporaries(string folder, IReadOnlyList<string> styleFiles, IReadOnlyList<string> targetFiles)
    {
        var owned = new HashSet<string>(StringComparer.Ordinal) { "summary.md", "summary.json" };
        foreach (string style in styleFiles)
        {
            string name = Path.GetFileNameWithoutExtension(style);
            owned.Add(name + SfSetJson.FileExtension);
            foreach (string target in targetFiles) owned.Add($"{name}__on__{Path.GetFileNameWithoutExtension(target)}.bvh");
        }
        foreach (string temp in Directory.EnumerateFiles(folder, "*.tmp"))
            if (AtomicFile.IsTemporaryOf(Path.GetFileName(temp), out string target) && owned.Contains(target))
                try { File.Delete(temp); }
                catch (IOException) { } // still open in another process: not stale, leave it
    }

    static BatchRow RunOne(string file, List<MotionClip> neutrals, List<MotionClip> targets, string outputFolder, ExtractionOptions options)
    {
        var watch = Stopwatch.StartNew();
        string name = Path.GetFileNameWithoutExtension(file);
        try
        {
            MotionClip style = BvhReader.ReadFile(file);
            ExtractionResult result = FeatureExtractor.Extract(style, neutrals, options);
            string setPath = Path.Combine(outputFolder, name + SfSetJson.FileExtension);
            SfSetJson.WriteFile(result.Set, setPath);
            var applied = new List<(string, string, double?, double?)>();
            foreach (MotionClip target in targets)
            {
                TranslationResult t = StyleTranslator.Apply(result.Set, target);
                string outPath = Path.Combine(outputFolder, $"{name}__on__{target.Name}.bvh");
                BvhWriter.WriteFile(t.Clip, outPath, 6);
                applied.Add((target.Name, outPath, t.SkateBefore?.Overall.MeanSlideCmPerFrame, t.SkateAfter?.Overall.MeanSlideCmPerFrame));
            }
            double score = result.Set.Similarity.First(s => s.Neutral == result.Set.Neutral).Score;
            return new BatchRow(name, result.Set.Neutral, score, result.Set.Temporal, result.Set.TemporalSource, watch.Elapsed.TotalMilliseconds, setPath, null, applied);
        }
        // Out of memory on one clip (a limited container) fails that clip, not the batch: the others' results survive.
        catch (Exception e) when (Commands.CliErrors.IsExpected(e) || e is OutOfMemoryException)
        {
            return new BatchRow(name, null, null, null, null, watch.Elapsed.TotalMilliseconds, null, Commands.CliErrors.OneLine(e), Array.Empty<(string, string, double?, double?)>());
        }
    }

    /// <summary>The summary as a markdown table.</summary>
    public static string Markdown(IReadOnlyList<BatchRow> rows)
    {
        var lines = new List<string>
        {
            "| style clip | neutral chosen | G | temporal | ms | result |",
            "| --- | --- | ---: | ---: | ---: | --- |",
        };
        foreach (BatchRow r in rows)
        {
            string result = r.Error != null ? "FAILED: " + r.Error.Replace("|", "\\|")
                : string.Join("; ", new[] { Path.GetFileName(r.Output!) }.Concat(r.Applied.Select(a => $"{Path.GetFileName(a.Path)} (skate {F(a.SkateBefore)} -> {F(a.SkateAfter)} cm/frame)")));
            lines.Add($"| {r.Style} | {r.Neutral ?? "-"} | {F(r.Score)} | {(r.Temporal.HasValue ? $"{r.Temporal:F3} ({r.TemporalSource})" : "-")} | {r.Milliseconds:F0} | {result} |");
        }
        return string.Join("\n", lines) + "\n";
    }

    static string F(double? v) => v.HasValue ? v.Value.ToString("F3", System.Globalization.CultureInfo.InvariantCulture) : "-";
}

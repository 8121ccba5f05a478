using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Cli.Batch;

/// <summary>
/// One row of a batch summary. <see cref="Output"/> and the applied paths are file names in the output folder, so the
/// summary of a batch does not depend on where it ran (shards on other machines merge to the same bytes).
/// </summary>
public sealed record BatchRow(string Style, string? Neutral, double? Score, double? Temporal, TemporalRatio? TemporalSource, double Milliseconds, string? Output, string? Error,
    IReadOnlyList<(string Target, string Path, double? SkateBefore, double? SkateAfter)> Applied,
    IReadOnlyList<KeyValuePair<string, double>>? Stages = null);

/// <summary>
/// Extracts every stylistic clip against a neutral library on all cores, writes one .sfset per clip and,
/// when targets are given, the styled BVH of each clip on each target. A failing clip is reported and skipped;
/// every other result is still written. A neutral or target that cannot be read is reported as a failed row and left out.
/// </summary>
public static class BatchRunner
{
    /// <summary>Runs the batch over every file; <paramref name="progress"/> is called once per finished clip (from worker threads).</summary>
    public static IReadOnlyList<BatchRow> Run(IReadOnlyList<string> styleFiles, IReadOnlyList<string> neutralFiles, IReadOnlyList<string> targetFiles,
        string outputFolder, ExtractionOptions options, int parallelism, Action<BatchRow>? progress = null, CancellationToken cancel = default) =>
        Run(styleFiles.Select((f, i) => new BatchItem(i, f)).ToList(), neutralFiles, targetFiles, outputFolder, options, parallelism, progress, cancel);

    /// <summary>Runs the batch over <paramref name="items"/> (all clips, or one shard's); rows come back in the items' order.</summary>
    /// <remarks>Rows of neutrals or targets that cannot be read come first (none when <paramref name="strictInputs"/>:
    /// then the first such clip throws). Sets are written <paramref name="write"/> (default <see cref="SfSetWriteOptions.Compact"/>).</remarks>
    public static IReadOnlyList<BatchRow> Run(IReadOnlyList<BatchItem> items, IReadOnlyList<string> neutralFiles, IReadOnlyList<string> targetFiles,
        string outputFolder, ExtractionOptions options, int parallelism, Action<BatchRow>? progress = null, CancellationToken cancel = default,
        bool strictInputs = false, SfSetWriteOptions? write = null)
    {
        write ??= SfSetWriteOptions.Compact;
        if (neutralFiles.Count == 0) throw new ArgumentException("The neutral library is empty.");
        Directory.CreateDirectory(outputFolder);
        DeleteStaleTemporaries(outputFolder, items.Select(item => item.File).ToList(), targetFiles);
        // Neutrals and targets are read once, and the library prepared once (gait phases), for every clip of the batch.
        // One that cannot be read is a failed row of its own and is left out: every style is still extracted against the
        // readable neutrals and applied to the readable targets. A shard instead fails fast (strictInputs): its rows must
        // be one piece of the whole batch, and every shard would fail the same way.
        var inputFailures = new List<BatchRow>();
        var library = new NeutralLibrary(ReadInputs(neutralFiles, "neutral", inputFailures, strictInputs));
        List<MotionClip> targets = ReadInputs(targetFiles, "target", inputFailures, strictInputs);
        var rows = new ConcurrentDictionary<int, BatchRow>();
        Parallel.For(0, items.Count, new ParallelOptions { MaxDegreeOfParallelism = Math.Max(1, parallelism), CancellationToken = cancel }, i =>
        {
            BatchRow row = RunOne(items[i].File, library, targets, outputFolder, options, write);
            rows[i] = row;
            progress?.Invoke(row);
        });
        return inputFailures.Concat(Enumerable.Range(0, items.Count).Select(i => rows[i])).ToList();
    }

    static List<MotionClip> ReadInputs(IReadOnlyList<string> files, string role, List<BatchRow> failures, bool strict)
    {
        var clips = new List<MotionClip>();
        foreach (string file in files)
        {
            try { clips.Add(BvhReader.ReadFile(file)); }
            catch (Exception e) when (!strict && Commands.CliErrors.IsExpected(e))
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

    static BatchRow RunOne(string file, NeutralLibrary library, List<MotionClip> targets, string outputFolder, ExtractionOptions options, SfSetWriteOptions write)
    {
        var watch = Stopwatch.StartNew();
        string name = Path.GetFileNameWithoutExtension(file);
        try
        {
            MotionClip style = BvhReader.ReadFile(file);
            double readMs = watch.Elapsed.TotalMilliseconds;
            ExtractionResult result = FeatureExtractor.Extract(style, library, options);
            foreach (string w in result.Warnings) Console.Error.WriteLine($"warning: {file}: {w}");
            string setFile = name + SfSetJson.FileExtension;
            double beforeWrite = watch.Elapsed.TotalMilliseconds;
            SfSetWriter.WriteFile(result.Set, Path.Combine(outputFolder, setFile), write);
            var stages = new List<KeyValuePair<string, double>> { new("read bvh", readMs) };
            stages.AddRange(result.Stages.Milliseconds);
            stages.Add(new("write sfset", watch.Elapsed.TotalMilliseconds - beforeWrite));
            double beforeApply = watch.Elapsed.TotalMilliseconds;
            var applied = new List<(string, string, double?, double?)>();
            foreach (MotionClip target in targets)
            {
                TranslationResult t = StyleTranslator.Apply(result.Set, target);
                string outFile = $"{name}__on__{target.Name}.bvh";
                BvhWriter.WriteFile(t.Clip, Path.Combine(outputFolder, outFile), 6);
                applied.Add((target.Name, outFile, t.SkateBefore?.Overall.MeanSlideCmPerFrame, t.SkateAfter?.Overall.MeanSlideCmPerFrame));
            }
            if (targets.Count > 0) stages.Add(new("apply to targets", watch.Elapsed.TotalMilliseconds - beforeApply));
            double score = result.Set.Neutral.Similarity.First(s => s.Neutral == result.Set.Neutral.Name).Score;
            return new BatchRow(name, result.Set.Neutral.Name, score, result.Set.Temporal.Ratio, result.Set.Temporal.RatioSource, watch.Elapsed.TotalMilliseconds, setFile, null, applied, stages);
        }
        // Out of memory on one clip (a limited container) fails that clip, not the batch: the others' results survive.
        catch (Exception e) when (Commands.CliErrors.IsExpected(e) || e is OutOfMemoryException)
        {
            return new BatchRow(name, null, null, null, null, watch.Elapsed.TotalMilliseconds, null, Commands.CliErrors.OneLine(e), Array.Empty<(string, string, double?, double?)>());
        }
    }
}

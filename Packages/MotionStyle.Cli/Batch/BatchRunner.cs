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

/// <summary>
/// One row of a batch summary. <see cref="Output"/> and the applied paths are file names in the output folder, so the
/// summary of a batch does not depend on where it ran (shards on other machines merge to the same bytes).
/// </summary>
public sealed record BatchRow(string Style, string? Neutral, double? Score, double? Temporal, string? TemporalSource, double Milliseconds, string? Output, string? Error,
    IReadOnlyList<(string Target, string Path, double? SkateBefore, double? SkateAfter)> Applied);

/// <summary>
/// Extracts every stylistic clip against a neutral library on all cores, writes one .sfset.json per clip and,
/// when targets are given, the styled BVH of each clip on each target. A failing clip is reported and skipped;
/// every other result is still written.
/// </summary>
public static class BatchRunner
{
    /// <summary>Runs the batch over every file; <paramref name="progress"/> is called once per finished clip (from worker threads).</summary>
    public static IReadOnlyList<BatchRow> Run(IReadOnlyList<string> styleFiles, IReadOnlyList<string> neutralFiles, IReadOnlyList<string> targetFiles,
        string outputFolder, ExtractionOptions options, int parallelism, Action<BatchRow>? progress = null, CancellationToken cancel = default) =>
        Run(styleFiles.Select((f, i) => new BatchItem(i, f)).ToList(), neutralFiles, targetFiles, outputFolder, options, parallelism, progress, cancel);

    /// <summary>Runs the batch over <paramref name="items"/> (all clips, or one shard's); rows come back in the items' order.</summary>
    public static IReadOnlyList<BatchRow> Run(IReadOnlyList<BatchItem> items, IReadOnlyList<string> neutralFiles, IReadOnlyList<string> targetFiles,
        string outputFolder, ExtractionOptions options, int parallelism, Action<BatchRow>? progress = null, CancellationToken cancel = default)
    {
        if (neutralFiles.Count == 0) throw new ArgumentException("The neutral library is empty.");
        Directory.CreateDirectory(outputFolder);
        // Neutrals and targets are read once, and the library prepared once (gait phases), for every clip of the batch;
        // a broken neutral fails the whole batch with its own message.
        var library = new NeutralLibrary(neutralFiles.Select(BvhReader.ReadFile).ToList());
        List<MotionClip> targets = targetFiles.Select(BvhReader.ReadFile).ToList();
        var rows = new ConcurrentDictionary<int, BatchRow>();
        Parallel.For(0, items.Count, new ParallelOptions { MaxDegreeOfParallelism = Math.Max(1, parallelism), CancellationToken = cancel }, i =>
        {
            BatchRow row = RunOne(items[i].File, library, targets, outputFolder, options);
            rows[i] = row;
            progress?.Invoke(row);
        });
        return Enumerable.Range(0, items.Count).Select(i => rows[i]).ToList();
    }

    static BatchRow RunOne(string file, NeutralLibrary library, List<MotionClip> targets, string outputFolder, ExtractionOptions options)
    {
        var watch = Stopwatch.StartNew();
        string name = Path.GetFileNameWithoutExtension(file);
        try
        {
            MotionClip style = BvhReader.ReadFile(file);
            ExtractionResult result = FeatureExtractor.Extract(style, library, options);
            string setFile = name + ".sfset.json";
            SfSetJson.WriteFile(result.Set, Path.Combine(outputFolder, setFile));
            var applied = new List<(string, string, double?, double?)>();
            foreach (MotionClip target in targets)
            {
                TranslationResult t = StyleTranslator.Apply(result.Set, target);
                string outFile = $"{name}__on__{target.Name}.bvh";
                BvhWriter.WriteFile(t.Clip, Path.Combine(outputFolder, outFile), 6);
                applied.Add((target.Name, outFile, t.SkateBefore?.Overall.MeanSlideCmPerFrame, t.SkateAfter?.Overall.MeanSlideCmPerFrame));
            }
            double score = result.Set.Similarity.First(s => s.Neutral == result.Set.Neutral).Score;
            return new BatchRow(name, result.Set.Neutral, score, result.Set.Temporal, result.Set.TemporalSource, watch.Elapsed.TotalMilliseconds, setFile, null, applied);
        }
        catch (Exception e) when (Commands.CliErrors.IsExpected(e))
        {
            return new BatchRow(name, null, null, null, null, watch.Elapsed.TotalMilliseconds, null, Commands.CliErrors.OneLine(e), Array.Empty<(string, string, double?, double?)>());
        }
    }
}

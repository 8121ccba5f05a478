using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.Json;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Reports;
using MotionStyle.Core.Features;

namespace MotionStyle.Cli.Batch;

/// <summary>
/// The files a batch leaves beside its results: <c>summary.md</c> and <c>summary.json</c> (what was made, no times, so
/// the same inputs give the same bytes however the batch was split; the one batch report format,
/// <see cref="MotionStyle.Authoring.Reports.BatchSummary"/>, which the Unity batch writes too), <c>timings.json</c> (milliseconds per clip and per stage), and
/// for one shard of a batch <c>shard-K-of-N.json</c> (its rows with their places in the whole batch) instead of the
/// summaries, which <c>batch-merge</c> writes once every shard is done.
/// </summary>
public static class BatchFiles
{
    static readonly JsonSerializerOptions Indented = new() { WriteIndented = true };

    /// <summary>The summary as a markdown table (<see cref="MotionStyle.Authoring.Reports.BatchSummary.ResultsMarkdown"/>).</summary>
    public static string Markdown(IReadOnlyList<BatchRow> rows) => MotionStyle.Authoring.Reports.BatchSummary.ResultsMarkdown(rows.Select(Entry));

    /// <summary>summary.json: every row's <see cref="MotionStyle.Authoring.Reports.BatchSummary.EntryJson"/>, in order.</summary>
    public static string Json(IReadOnlyList<BatchRow> rows)
    {
        var array = JsonBuild.NewArray();
        foreach (BatchRow r in rows) array.Add(MotionStyle.Authoring.Reports.BatchSummary.EntryJson(Entry(r)));
        return JsonWriter.Write(array, true); // with its final newline
    }

    /// <summary>A row as the one batch report model holds it.</summary>
    public static BatchEntry Entry(BatchRow r)
    {
        var e = new BatchEntry
        {
            Clip = r.Style, Neutral = r.Neutral, Score = r.Score, Temporal = r.Temporal, TemporalSource = r.TemporalSource,
            ElapsedMs = r.Milliseconds, Output = r.Output, Error = r.Error,
        };
        foreach (var a in r.Applied) e.Applied.Add(new BatchAppliedTarget(a.Target, a.Path, a.SkateBefore, a.SkateAfter));
        return e;
    }

    /// <summary>Writes summary.md, summary.json and timings.json into <paramref name="folder"/>; returns the markdown.</summary>
    public static string WriteSummaries(string folder, IReadOnlyList<BatchRow> rows)
    {
        string markdown = Markdown(rows);
        AtomicFile.WriteAllText(Path.Combine(folder, "summary.md"), markdown);
        AtomicFile.WriteAllText(Path.Combine(folder, "summary.json"), Json(rows));
        AtomicFile.WriteAllText(Path.Combine(folder, "timings.json"),
            JsonSerializer.Serialize(rows.Select(r => new
            {
                style = r.Style,
                ms = Math.Round(r.Milliseconds, 1),
                stages = r.Stages?.ToDictionary(s => s.Key, s => Math.Round(s.Value, 2)),
            }), Indented) + "\n");
        return markdown;
    }

    /// <summary>The file one shard writes instead of the summaries.</summary>
    public static string ShardFileName(int shard, int shards) => $"shard-{shard}-of-{shards}.json";

    /// <summary>Writes shard <paramref name="shard"/> of <paramref name="shards"/>: its rows, their batch indices and the batch's clip count.</summary>
    public static void WriteShard(string folder, int shard, int shards, int total, IReadOnlyList<BatchItem> items, IReadOnlyList<BatchRow> rows)
    {
        var file = new ShardFile
        {
            Shard = shard, Shards = shards, Total = total,
            Rows = items.Select((item, i) => new ShardRow { Index = item.Index, Ms = Math.Round(rows[i].Milliseconds, 1), Row = Dto(rows[i]) }).ToList(),
        };
        AtomicFile.WriteAllText(Path.Combine(folder, ShardFileName(shard, shards)), JsonSerializer.Serialize(file, Indented) + "\n");
    }

    /// <summary>Reads a shard file back.</summary>
    /// <exception cref="FormatException">Not a shard file.</exception>
    public static ShardFile ReadShard(string path)
    {
        try
        {
            return JsonSerializer.Deserialize<ShardFile>(File.ReadAllText(path)) ?? throw new FormatException($"{path}: empty shard file.");
        }
        catch (System.Text.Json.JsonException e)
        {
            throw new FormatException($"{path}: not a batch shard file ({e.Message})");
        }
    }

    /// <summary>A row as a shard file holds it (the shard files are the CLI's own, read back by <c>batch-merge</c>).</summary>
    public static RowDto Dto(BatchRow r) => new()
    {
        Style = r.Style, Neutral = r.Neutral, Score = r.Score, Temporal = r.Temporal, TemporalSource = r.TemporalSource.HasValue ? OptionChoices.Word(r.TemporalSource.Value) : null, Output = r.Output, Error = r.Error,
        Applied = r.Applied.Select(a => new AppliedDto { Target = a.Target, Path = a.Path, SkateBefore = a.SkateBefore, SkateAfter = a.SkateAfter }).ToList(),
    };

    /// <summary>A row back from its JSON form (for merging shards).</summary>
    public static BatchRow FromDto(RowDto d, double ms) =>
        new(d.Style, d.Neutral, d.Score, d.Temporal, d.TemporalSource != null ? OptionChoices.Parse<TemporalRatio>(d.TemporalSource, "temporalSource") : null, ms, d.Output, d.Error, d.Applied.Select(a => (a.Target, a.Path, a.SkateBefore, a.SkateAfter)).ToList());

    /// <summary>One clip in a shard file.</summary>
    public sealed class RowDto
    {
        [System.Text.Json.Serialization.JsonPropertyName("style")] public string Style { get; set; } = "";
        [System.Text.Json.Serialization.JsonPropertyName("neutral")] public string? Neutral { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("score")] public double? Score { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("temporal")] public double? Temporal { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("temporalSource")] public string? TemporalSource { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("output")] public string? Output { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("error")] public string? Error { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("applied")] public List<AppliedDto> Applied { get; set; } = new();
    }

    /// <summary>One styled target of a clip.</summary>
    public sealed class AppliedDto
    {
        [System.Text.Json.Serialization.JsonPropertyName("target")] public string Target { get; set; } = "";
        [System.Text.Json.Serialization.JsonPropertyName("path")] public string Path { get; set; } = "";
        [System.Text.Json.Serialization.JsonPropertyName("skateBefore")] public double? SkateBefore { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("skateAfter")] public double? SkateAfter { get; set; }
    }

    /// <summary>What one shard wrote.</summary>
    public sealed class ShardFile
    {
        [System.Text.Json.Serialization.JsonPropertyName("shard")] public int Shard { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("shards")] public int Shards { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("total")] public int Total { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("rows")] public List<ShardRow> Rows { get; set; } = new();
    }

    /// <summary>A row of a shard with its index in the whole batch.</summary>
    public sealed class ShardRow
    {
        [System.Text.Json.Serialization.JsonPropertyName("index")] public int Index { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("ms")] public double Ms { get; set; }
        [System.Text.Json.Serialization.JsonPropertyName("row")] public RowDto Row { get; set; } = new();
    }
}

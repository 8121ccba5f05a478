#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Options;
using MotionStyle.Core.Serialization;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Reports
{
    /// <summary>What happened to one stylistic clip of a batch.</summary>
    public sealed class BatchEntry
    {
        /// <summary>The stylistic clip's name.</summary>
        public string Clip { get; set; } = "";
        /// <summary>Where it came from (asset path).</summary>
        public string Source { get; set; } = "";
        /// <summary>The written SF set's asset path; null when nothing was written.</summary>
        public string? Output { get; set; }
        /// <summary>The chosen neutral; null on failure before selection.</summary>
        public string? Neutral { get; set; }
        /// <summary>The chosen neutral's similarity G after alignment, in [-1, 1].</summary>
        public double? Score { get; set; }
        /// <summary>The temporal ratio.</summary>
        public double? Temporal { get; set; }
        /// <summary>Which ratio <see cref="Temporal"/> is.</summary>
        public TemporalRatio? TemporalSource { get; set; }
        /// <summary>Wall time spent on the clip, milliseconds (sampling, extraction and writing).</summary>
        public double ElapsedMs { get; set; }
        /// <summary>Why the clip failed; null when it succeeded.</summary>
        public string? Error { get; set; }
        /// <summary>Notes that did not stop the clip (dropped or constant DOFs ...).</summary>
        public List<string> Notes { get; } = new List<string>();
        /// <summary>The targets the set was applied to (CLI batches with targets), in order.</summary>
        public List<BatchAppliedTarget> Applied { get; } = new List<BatchAppliedTarget>();

        /// <summary>True when the clip was converted.</summary>
        public bool Succeeded => Error == null;
    }

    /// <summary>One neutral a batch's SF set was applied to, and the foot skate before and after.</summary>
    public sealed class BatchAppliedTarget
    {
        /// <summary>Records one application.</summary>
        public BatchAppliedTarget(string target, string path, double? skateBefore, double? skateAfter)
        {
            Target = target; Path = path; SkateBefore = skateBefore; SkateAfter = skateAfter;
        }

        /// <summary>The target neutral's name.</summary>
        public string Target { get; }
        /// <summary>The styled clip written.</summary>
        public string Path { get; }
        /// <summary>Foot skate of the neutral, cm/frame.</summary>
        public double? SkateBefore { get; }
        /// <summary>Foot skate of the styled clip, cm/frame.</summary>
        public double? SkateAfter { get; }
    }

    /// <summary>
    /// The result of a batch: one <see cref="BatchEntry"/> per stylistic clip, and the one report format of every
    /// batch, the editor's (Unity <c>-executeMethod</c>, the extractor window) and the CLI's (<c>summary.md</c>,
    /// <c>summary.json</c>): the results table (<see cref="ResultsMarkdown"/>) and each clip's JSON object
    /// (<see cref="EntryJson"/>), neither holding a time, so the same inputs give the same bytes however a batch was split.
    /// The editor adds a headline, its counts and times; plus the process exit code of the headless entry point.
    /// </summary>
    public sealed class BatchSummary
    {
        /// <summary>Exit code: every clip converted.</summary>
        public const int ExitSuccess = 0;
        /// <summary>Exit code: at least one clip failed, or there was nothing to convert.</summary>
        public const int ExitFailures = 1;
        /// <summary>Exit code: bad command-line arguments, or an error before any clip was tried.</summary>
        public const int ExitUsage = 2;

        /// <summary>The entries, in processing order.</summary>
        public List<BatchEntry> Entries { get; } = new List<BatchEntry>();
        /// <summary>Errors not tied to one stylistic clip (a neutral that could not be read ...).</summary>
        public List<string> GeneralErrors { get; } = new List<string>();
        /// <summary>True when the user cancelled the run (the remaining clips were not tried).</summary>
        public bool Cancelled { get; set; }

        /// <summary>Entries that succeeded.</summary>
        public int SucceededCount { get { int n = 0; foreach (var e in Entries) if (e.Succeeded) n++; return n; } }
        /// <summary>Entries that failed.</summary>
        public int FailedCount => Entries.Count - SucceededCount;
        /// <summary>Total time over the entries, milliseconds.</summary>
        public double TotalMs { get { double t = 0; foreach (var e in Entries) t += e.ElapsedMs; return t; } }

        /// <summary>
        /// <see cref="ExitSuccess"/> when every clip converted; <see cref="ExitFailures"/> when one failed, the run was
        /// cancelled, or there were no clips.
        /// </summary>
        public int ExitCode => Entries.Count > 0 && FailedCount == 0 && !Cancelled ? ExitSuccess : ExitFailures;

        /// <summary>Adds an entry and returns it.</summary>
        public BatchEntry Add(BatchEntry entry)
        {
            Entries.Add(entry ?? throw new ArgumentNullException(nameof(entry)));
            return entry;
        }

        /// <summary>One line: "3 of 4 clips converted, 1 failed, 2.35 s".</summary>
        public string Headline()
        {
            string s = string.Format(CultureInfo.InvariantCulture, "{0} of {1} clip{2} converted, {3} failed, {4:0.00} s",
                SucceededCount, Entries.Count, Entries.Count == 1 ? "" : "s", FailedCount, TotalMs / 1000);
            if (Cancelled) s += " (cancelled)";
            if (GeneralErrors.Count > 0) s += $", {GeneralErrors.Count} other error{(GeneralErrors.Count == 1 ? "" : "s")}";
            return s;
        }

        static readonly string[] Header = { "style clip", "neutral chosen", "G", "temporal", "result" };

        /// <summary>A Markdown table, the headline above, the results table (<see cref="ResultsMarkdown"/>) and general errors below.</summary>
        public string ToMarkdown()
        {
            var sb = new StringBuilder();
            sb.Append("**Motion Style batch:** ").Append(Headline()).Append("\n\n");
            sb.Append(ResultsMarkdown(Entries));
            foreach (string g in GeneralErrors) sb.Append("\n- ").Append(EscapeMarkdown(g));
            if (GeneralErrors.Count > 0) sb.Append('\n');
            return sb.ToString();
        }

        /// <summary>
        /// The results table, one row per clip: style clip, neutral chosen, G, temporal ratio (and which), and the result
        /// (what was written, with each styled target's skate, or why it failed). No times. '|' in cells is escaped.
        /// </summary>
        public static string ResultsMarkdown(IEnumerable<BatchEntry> entries)
        {
            if (entries == null) throw new ArgumentNullException(nameof(entries));
            var sb = new StringBuilder();
            sb.Append("| ").Append(string.Join(" | ", Header)).Append(" |\n");
            sb.Append("| --- | --- | ---: | ---: | --- |\n");
            foreach (BatchEntry e in entries)
            {
                sb.Append('|');
                foreach (string c in Cells(e)) sb.Append(' ').Append(EscapeMarkdown(c)).Append(" |");
                sb.Append('\n');
            }
            return sb.ToString();
        }

        /// <summary>Plain text with aligned columns (for consoles without Markdown): the results table's columns.</summary>
        public string ToText()
        {
            var rows = new List<string[]> { Header };
            foreach (BatchEntry e in Entries) rows.Add(Cells(e));
            var width = new int[Header.Length];
            foreach (string[] r in rows)
                for (int c = 0; c < r.Length; c++) width[c] = Math.Max(width[c], r[c].Length);
            var sb = new StringBuilder();
            sb.Append(Headline()).Append('\n');
            foreach (string[] r in rows)
            {
                for (int c = 0; c < r.Length; c++)
                {
                    bool numeric = c >= 2 && c <= 3;
                    string cell = numeric ? r[c].PadLeft(width[c]) : r[c].PadRight(width[c]);
                    sb.Append(c == 0 ? "" : "  ").Append(c == r.Length - 1 ? cell.TrimEnd() : cell);
                }
                sb.Append('\n');
            }
            foreach (string g in GeneralErrors) sb.Append("error: ").Append(g).Append('\n');
            return sb.ToString();
        }

        /// <summary>
        /// The summary as JSON: counts, exit code, and per clip its <see cref="EntryJson"/> with the editor's source asset,
        /// time and notes (null where unknown).
        /// </summary>
        public string ToJson(bool indented = true)
        {
            var root = JsonBuild.NewObject()
                .Set("format", "motionstyle.batch")
                .Set("version", 2)
                .Set("clips", Entries.Count)
                .Set("succeeded", SucceededCount)
                .Set("failed", FailedCount)
                .Set("cancelled", Cancelled)
                .Set("exitCode", ExitCode)
                .Set("totalMs", Round(TotalMs));
            var entries = JsonBuild.NewArray();
            foreach (BatchEntry e in Entries)
            {
                var notes = JsonBuild.NewArray();
                foreach (string n in e.Notes) notes.Add(n);
                entries.Add(EntryJson(e).Set("source", e.Source).Set("ms", Round(e.ElapsedMs)).Set("notes", notes));
            }
            root.Set("entries", entries);
            var general = JsonBuild.NewArray();
            foreach (string g in GeneralErrors) general.Add(g);
            root.Set("errors", general);
            return JsonWriter.Write(root, indented);
        }

        /// <summary>
        /// One clip as JSON, the fields of the results table: style, neutral, score (G), temporal, temporalSource,
        /// output, error and the applied targets (target, path, skateBefore, skateAfter); null where unknown. No time.
        /// </summary>
        public static JsonValue EntryJson(BatchEntry e)
        {
            if (e == null) throw new ArgumentNullException(nameof(e));
            var applied = JsonBuild.NewArray();
            foreach (BatchAppliedTarget a in e.Applied)
                applied.Add(JsonBuild.NewObject()
                    .Set("target", a.Target)
                    .Set("path", a.Path)
                    .Set("skateBefore", JsonValues.NumberOrNull(a.SkateBefore))
                    .Set("skateAfter", JsonValues.NumberOrNull(a.SkateAfter)));
            return JsonBuild.NewObject()
                .Set("style", e.Clip)
                .Set("neutral", JsonValues.StringOrNull(e.Neutral))
                .Set("score", JsonValues.NumberOrNull(e.Score))
                .Set("temporal", JsonValues.NumberOrNull(e.Temporal))
                .Set("temporalSource", e.TemporalSource.HasValue ? JsonBuild.From(OptionChoices.Word(e.TemporalSource.Value)) : JsonBuild.Null)
                .Set("output", JsonValues.StringOrNull(e.Output))
                .Set("error", JsonValues.StringOrNull(e.Error))
                .Set("applied", applied);
        }

        static string[] Cells(BatchEntry e)
        {
            string result;
            if (!e.Succeeded) result = "FAILED: " + OneLine(e.Error!);
            else
            {
                var parts = new List<string> { e.Output ?? "ok" };
                foreach (BatchAppliedTarget a in e.Applied) parts.Add($"{a.Path} (skate {F3(a.SkateBefore)} -> {F3(a.SkateAfter)} cm/frame)");
                result = string.Join("; ", parts);
            }
            return new[]
            {
                e.Clip,
                e.Neutral ?? "-",
                F3(e.Score),
                e.Temporal.HasValue
                    ? F3(e.Temporal) + (e.TemporalSource.HasValue ? " (" + OptionChoices.Word(e.TemporalSource.Value) + ")" : "")
                    : "-",
                result,
            };
        }

        static string F3(double? v) => v.HasValue ? v.Value.ToString("F3", CultureInfo.InvariantCulture) : "-";

        static string OneLine(string s) => s.Replace("\r", " ").Replace("\n", " ");

        static string EscapeMarkdown(string s) => OneLine(s).Replace("|", "\\|");

        static double Round(double ms) => Math.Round(ms, 1);


    }
}

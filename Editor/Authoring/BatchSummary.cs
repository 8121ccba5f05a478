#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using MotionStyle.Core.Serialization;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring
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

        /// <summary>True when the clip was converted.</summary>
        public bool Succeeded => Error == null;
    }

    /// <summary>
    /// The result of a batch conversion: one <see cref="BatchEntry"/> per stylistic clip, as a Markdown table (for logs
    /// and files), as aligned plain text, or as JSON; plus the process exit code of the headless entry point.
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

        static readonly string[] Header = { "Clip", "Neutral", "Score", "Temporal", "Time (ms)", "Result" };

        /// <summary>A Markdown table, one row per clip, with the headline above and general errors below. '|' in cells is escaped.</summary>
        public string ToMarkdown()
        {
            var sb = new StringBuilder();
            sb.Append("**Motion Style batch:** ").Append(Headline()).Append("\n\n");
            sb.Append("| ").Append(string.Join(" | ", Header)).Append(" |\n");
            sb.Append("| --- | --- | ---: | ---: | ---: | --- |\n");
            foreach (BatchEntry e in Entries)
            {
                string[] cells = Cells(e);
                sb.Append('|');
                foreach (string c in cells) sb.Append(' ').Append(EscapeMarkdown(c)).Append(" |");
                sb.Append('\n');
            }
            foreach (string g in GeneralErrors) sb.Append("\n- ").Append(EscapeMarkdown(g));
            if (GeneralErrors.Count > 0) sb.Append('\n');
            return sb.ToString();
        }

        /// <summary>Plain text with aligned columns (for consoles without Markdown).</summary>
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
                    bool numeric = c >= 2 && c <= 4;
                    string cell = numeric ? r[c].PadLeft(width[c]) : r[c].PadRight(width[c]);
                    sb.Append(c == 0 ? "" : "  ").Append(c == r.Length - 1 ? cell.TrimEnd() : cell);
                }
                sb.Append('\n');
            }
            foreach (string g in GeneralErrors) sb.Append("error: ").Append(g).Append('\n');
            return sb.ToString();
        }

        /// <summary>The summary as JSON: counts, exit code, and per clip every field (null where unknown).</summary>
        public string ToJson(bool indented = true)
        {
            var root = JsonValue.NewObject()
                .Set("format", "motionstyle.batch")
                .Set("version", 1)
                .Set("clips", Entries.Count)
                .Set("succeeded", SucceededCount)
                .Set("failed", FailedCount)
                .Set("cancelled", Cancelled)
                .Set("exitCode", ExitCode)
                .Set("totalMs", Round(TotalMs));
            var entries = JsonValue.NewArray();
            foreach (BatchEntry e in Entries)
            {
                var notes = JsonValue.NewArray();
                foreach (string n in e.Notes) notes.Add(n);
                entries.Add(JsonValue.NewObject()
                    .Set("clip", e.Clip)
                    .Set("source", e.Source)
                    .Set("output", StringOrNull(e.Output))
                    .Set("neutral", StringOrNull(e.Neutral))
                    .Set("score", NumberOrNull(e.Score))
                    .Set("temporal", NumberOrNull(e.Temporal))
                    .Set("temporalSource", e.TemporalSource.HasValue ? JsonValue.From(OptionChoices.Word(e.TemporalSource.Value)) : JsonValue.Null)
                    .Set("ms", Round(e.ElapsedMs))
                    .Set("error", StringOrNull(e.Error))
                    .Set("notes", notes));
            }
            root.Set("entries", entries);
            var general = JsonValue.NewArray();
            foreach (string g in GeneralErrors) general.Add(g);
            root.Set("errors", general);
            return JsonWriter.Write(root, indented);
        }

        static string[] Cells(BatchEntry e) => new[]
        {
            e.Clip,
            e.Neutral ?? "-",
            e.Score.HasValue ? e.Score.Value.ToString("0.000", CultureInfo.InvariantCulture) : "-",
            e.Temporal.HasValue ? e.Temporal.Value.ToString("0.000", CultureInfo.InvariantCulture) + (e.TemporalSource == TemporalRatio.Cycle ? " (cycle)" : "") : "-",
            e.ElapsedMs.ToString("0", CultureInfo.InvariantCulture),
            e.Succeeded ? (e.Output != null ? "ok: " + e.Output : "ok") : "FAILED: " + OneLine(e.Error!),
        };

        static string OneLine(string s) => s.Replace("\r", " ").Replace("\n", " ");

        static string EscapeMarkdown(string s) => OneLine(s).Replace("|", "\\|");

        static double Round(double ms) => Math.Round(ms, 1);

        static JsonValue StringOrNull(string? s) => s == null ? JsonValue.Null : JsonValue.From(s);

        static JsonValue NumberOrNull(double? d) => d.HasValue && !double.IsNaN(d.Value) && !double.IsInfinity(d.Value) ? JsonValue.From(d.Value) : JsonValue.Null;
    }
}

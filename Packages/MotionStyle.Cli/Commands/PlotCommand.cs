using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Cli.Report;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using MotionStyle.Evaluation;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// <c>motionstyle plot -o DIR [--style S.bvh --neutral N.bvh ...] [--dof NAME ...] [--corpus DIR | --results R.json] [--format png,svg]</c>:
/// the paper's figures as PNG and SVG.
/// </summary>
public static class PlotCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var output = new Option<string>("--output", "-o") { Description = "Folder to write the figures to.", Required = true };
        var style = new Option<string?>("--style") { Description = "A stylistic BVH clip: draws J(omega), the DOF decomposition and the posture figures." };
        var neutral = new Option<string[]>("--neutral") { Description = "Neutral BVH clips for --style (repeatable).", AllowMultipleArgumentsPerToken = true };
        var dofs = new Option<string[]>("--dof") { Description = "DOFs to draw, e.g. Chest.rz (repeatable; default: the three with the largest average posture offset).", AllowMultipleArgumentsPerToken = true };
        var corpus = new Option<string?>("--corpus") { Description = "A corpus folder: draws the temporal ratio per style (extracts every styled take)." };
        var results = new Option<string?>("--results") { Description = "An `evaluate -o results.json` file: draws the temporal ratio per style from it." };
        var format = new Option<string>("--format") { Description = "png, svg or png,svg.", DefaultValueFactory = _ => "png,svg" };
        var width = new Option<int>("--width") { Description = "Figure width, pixels.", DefaultValueFactory = _ => Figures.Width };
        var height = new Option<int>("--height") { Description = "Figure height, pixels.", DefaultValueFactory = _ => Figures.Height };
        var command = new Command("plot", "Draw the paper's figures: J(omega) with maxima, a DOF's signal, approximation, warped neutral and movement, the posture feature, temporal ratios per style.")
        {
            output, style, neutral, dofs, corpus, results, format, width, height,
        };
        command.SetAction(r => CliErrors.Run(() =>
        {
            (bool png, bool svg) = Formats(r.GetValue(format)!);
            string? s = r.GetValue(style), c = r.GetValue(corpus), res = r.GetValue(results);
            if (s == null && c == null && res == null) throw new ArgumentException("Give --style S.bvh --neutral N.bvh, --corpus DIR or --results results.json.");
            if (c != null && res != null) throw new ArgumentException("Give --corpus or --results, not both.");
            int w = r.GetValue(width), h = r.GetValue(height);
            if (w < 200 || h < 150 || w > 8000 || h > 8000) throw new ArgumentException("--width and --height must be 200..8000 and 150..8000 pixels.");
            var written = new List<string>();
            string dir = r.GetValue(output)!;
            if (s != null)
            {
                string[] ns = r.GetValue(neutral) ?? Array.Empty<string>();
                if (ns.Length == 0) throw new ArgumentException("--style needs at least one --neutral.");
                ExtractionResult extraction = FeatureExtractor.Extract(BvhReader.ReadFile(s), ns.Select(BvhReader.ReadFile).ToList());
                string[] chosen = r.GetValue(dofs) is { Length: > 0 } named ? named : Figures.DefaultDofs(extraction);
                written.AddRange(FeatureFigures(extraction, chosen, dir, png, svg, w, h));
            }
            if (c != null || res != null)
            {
                List<TemporalRow> rows = c != null ? CorpusEvaluation.TemporalSurvey(Corpus.Scan(c)) : ReadTemporal(res!);
                if (rows.Count == 0) throw new ArgumentException("No temporal ratios to draw (no styled takes with neutrals).");
                written.AddRange(Figures.Save(Figures.Temporal(rows), Path.Combine(dir, "temporal"), png, svg, w, h));
            }
            foreach (string path in written) Console.WriteLine(path);
            return 0;
        }));
        return command;
    }

    /// <summary>Parses "png", "svg" or "png,svg".</summary>
    public static (bool png, bool svg) Formats(string value)
    {
        string[] formats = value.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        foreach (string f in formats)
            if (f != "png" && f != "svg") throw new ArgumentException($"--format '{f}' is not png or svg.");
        bool png = formats.Contains("png"), svg = formats.Contains("svg");
        if (!png && !svg) throw new ArgumentException("--format needs png, svg or both.");
        return (png, svg);
    }

    /// <summary>Figs. 2-4 of one extraction: <c>jomega</c>, <c>signal_{dof}</c> and <c>posture_{dof}</c> for each DOF.</summary>
    public static List<string> FeatureFigures(ExtractionResult extraction, IReadOnlyList<string> dofs, string dir, bool png, bool svg, int width = Figures.Width, int height = Figures.Height)
    {
        var written = new List<string>();
        written.AddRange(Figures.Save(Figures.JOmega(extraction, dofs), Path.Combine(dir, "jomega"), png, svg, width, height));
        foreach (string dof in dofs)
        {
            written.AddRange(Figures.Save(Figures.Decomposition(extraction, dof), Path.Combine(dir, "signal_" + Figures.Slug(dof)), png, svg, width, height));
            written.AddRange(Figures.Save(Figures.Posture(extraction, dof), Path.Combine(dir, "posture_" + Figures.Slug(dof)), png, svg, width, height));
        }
        return written;
    }

    /// <summary>The temporal table of an <c>evaluate</c> JSON file.</summary>
    public static List<TemporalRow> ReadTemporal(string path)
    {
        JsonValue root = JsonReader.Parse(File.ReadAllText(path), path);
        if (!root.TryGet("temporal", out JsonValue? temporal)) throw new ArgumentException($"'{path}' has no \"temporal\" table: is it an `evaluate -o results.json` file?");
        var rows = new List<TemporalRow>();
        foreach (JsonValue row in temporal.Items)
            rows.Add(new TemporalRow
            {
                Style = row.Get("style").AsString(),
                Takes = row.Get("takes").AsInt(),
                LengthMean = Number(row, "lengthMean"),
                LengthSd = Number(row, "lengthSd"),
                CycleMean = Number(row, "cycleMean"),
                CycleSd = Number(row, "cycleSd"),
            });
        return rows;
    }

    static double Number(JsonValue row, string key) =>
        row.TryGet(key, out JsonValue? v) && v.Kind == JsonKind.Number ? v.AsDouble() : double.NaN;
}

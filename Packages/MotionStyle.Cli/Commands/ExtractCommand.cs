using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Reports;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Cli.Commands;

/// <summary><c>motionstyle extract --style S.bvh --neutral N1.bvh [--neutral N2.bvh ...] -o F.sfset</c>.</summary>
public static class ExtractCommand
{
    /// <summary>
    /// Options shared by extract and batch: the one extraction option surface (<see cref="ExtractionChoices"/>, which the
    /// Unity window and batch use too), as System.CommandLine options.
    /// </summary>
    public sealed class Shared
    {
        readonly Dictionary<string, Option> _options = new(StringComparer.Ordinal);

        public Shared()
        {
            foreach (ExtractionOption o in ExtractionChoices.All)
                _options[o.Key] = o.IsFlag ? new Option<bool>(o.CliName) { Description = o.Help }
                    : o.Key == "weight" ? new Option<string[]>(o.CliName) { Description = o.Help, AllowMultipleArgumentsPerToken = true }
                    : new Option<string?>(o.CliName) { Description = o.Help };
        }

        public IEnumerable<Option> All => ExtractionChoices.All.Select(o => _options[o.Key]);

        /// <summary>The words given on the command line.</summary>
        public ExtractionChoices Choices(ParseResult r)
        {
            var c = new ExtractionChoices();
            foreach (ExtractionOption o in ExtractionChoices.All)
                c[o.Key] = _options[o.Key] switch
                {
                    Option<bool> flag => r.GetValue(flag) ? "true" : null,
                    Option<string[]> list => r.GetValue(list) is { Length: > 0 } values ? string.Join(",", values) : null,
                    Option<string?> word => r.GetValue(word),
                    _ => null,
                };
            return c;
        }

        /// <summary>How the sets are written: compact (float32 matrices, no per-frame data a cycle form carries) unless --keep-signals.</summary>
        public SfSetWriteOptions WriteOptions(ParseResult r) => new() { KeepSignals = Choices(r).KeepSignals, SinglePrecision = true };

        public ExtractionOptions Build(ParseResult r) => Choices(r).ToOptions();
    }

    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var style = new Option<string>("--style") { Description = "The stylistic BVH clip.", Required = true };
        var neutral = new Option<string[]>("--neutral") { Description = "Neutral BVH clips (repeatable; the best is chosen).", Required = true, AllowMultipleArgumentsPerToken = true };
        var output = new Option<string>("--output", "-o") { Description = "The .sfset file to write.", Required = true };
        var json = new Option<bool>("--json") { Description = "Print a JSON summary." };
        var shared = new Shared();
        var command = new Command("extract", "Extract the secondary features (movement, posture, temporal) of a stylistic clip against a neutral library.") { style, neutral, output, json };
        foreach (Option o in shared.All) command.Options.Add(o);
        command.SetAction(r => CliErrors.Run(() =>
        {
            MotionClip s = BvhReader.ReadFile(r.GetValue(style)!);
            var ns = r.GetValue(neutral)!.Select(BvhReader.ReadFile).ToList();
            ExtractionResult result = FeatureExtractor.Extract(s, ns, shared.Build(r));
            SfSetWriter.WriteFile(result.Set, r.GetValue(output)!, shared.WriteOptions(r));
            // Said on stderr too (as apply does), so a plain run does not pass over a style brought to its neutrals' unit.
            foreach (string w in result.Warnings) Console.Error.WriteLine($"warning: {w}");
            Console.WriteLine(r.GetValue(json) ? CliJson.Text(Summary(result)) : Text(result, r.GetValue(output)!));
            return 0;
        }));
        return command;
    }

    /// <summary>The JSON summary of an extraction.</summary>
    public static JsonValue Summary(ExtractionResult result)
    {
        SecondaryFeatureSet set = result.Set;
        JsonValue omegas = JsonBuild.NewObject();
        foreach (var d in set.Dofs) omegas.Set(d.Name, Math.Round(d.Omega, 4));
        return JsonBuild.NewObject()
            .Set("style", set.Source.StyleClip)
            .Set("neutral", set.Neutral.Name)
            .Set("scores", JsonBuild.Array(set.Neutral.Similarity.Select(x => JsonBuild.NewObject().Set("neutral", x.Neutral).Set("score", Math.Round(x.Score, 6)))))
            .Set("temporal", set.Temporal.Ratio)
            .Set("temporalLength", JsonValues.NumberOrNull(set.Temporal.LengthRatio))
            .Set("temporalCycle", JsonValues.NumberOrNull(set.Temporal.CycleRatio))
            .Set("temporalUsed", OptionChoices.Word(set.Temporal.RatioSource))
            .Set("alignment", OptionChoices.Word(set.Settings.Alignment))
            .Set("dofs", set.DofCount)
            .Set("omegas", omegas)
            .Set("cotw", JsonBuild.NewObject().Set("segmentFrames", set.Settings.CotwSegmentFrames).Set("slackFrames", set.Settings.CotwSlackFrames))
            .Set("elapsedMs", Math.Round(result.ElapsedMs, 2))
            .Set("warnings", CliJson.Strings(result.Warnings));
    }

    static string Text(ExtractionResult result, string path)
    {
        SecondaryFeatureSet set = result.Set;
        string scores = string.Join(", ", set.Neutral.Similarity.Select(x => $"{x.Neutral} {x.Score:F3}"));
        string cycle = set.Temporal.CycleRatio.HasValue ? $"{set.Temporal.CycleRatio:F3}" : "n/a";
        return $"{set.Source.StyleClip}: neutral {set.Neutral.Name} (G: {scores}); temporal {set.Temporal.Ratio:F3} ({OptionChoices.Word(set.Temporal.RatioSource)}; length {set.Temporal.LengthRatio:F3}, cycle {cycle}); " +
               $"{set.DofCount} DOFs, mean omega {set.Dofs.Average(d => d.Omega):F2} Hz; {result.ElapsedMs:F0} ms -> {path}";
    }
}

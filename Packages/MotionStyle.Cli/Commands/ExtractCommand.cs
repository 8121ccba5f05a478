using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.Json.Nodes;
using MotionStyle.Authoring;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Features;
using MotionStyle.Authoring.Signal;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Cli.Commands;

/// <summary><c>motionstyle extract --style S.bvh --neutral N1.bvh [--neutral N2.bvh ...] -o F.sfset</c>.</summary>
public static class ExtractCommand
{
    /// <summary>Options shared by extract and batch.</summary>
    public sealed class Shared
    {
        public Option<string> DofMode { get; } = new("--dof-mode") { Description = "Rotation DOFs: logMap (default) or euler (the paper's joint angles).", DefaultValueFactory = _ => OptionChoices.Word(RotationMode.LogMap) };
        public Option<string> OmegaMode { get; } = new("--omega-mode") { Description = "perDof (argmax J per DOF, default) or sequence (argmax J_seq).", DefaultValueFactory = _ => OptionChoices.Word(MotionStyle.Core.Features.OmegaMode.PerDof) };
        public Option<string> CueFit { get; } = new("--cue-fit") { Description = "leastSquares (default) or interpolating (the paper).", DefaultValueFactory = _ => OptionChoices.Word(MotionStyle.Core.Features.CueFit.LeastSquares) };
        public Option<string> Alignment { get; } = new("--alignment") { Description = "auto (phase for gaits, default), phase or cotw.", DefaultValueFactory = _ => OptionChoices.Word(AlignmentMode.Auto) };
        public Option<double> Fps { get; } = new("--fps") { Description = "Analysis rate, Hz.", DefaultValueFactory = _ => 60.0 };
        public Option<string?> OmegaGrid { get; } = new("--omega-grid") { Description = "min:step:max in Hz (default 0.5:0.25:15)." };
        public Option<double> OmegaTolerance { get; } = new("--omega-tolerance") { Description = "Where omega stops on J(omega): 0 the first maximum, above 0 the lowest omega whose J is within this of the maximum (the paper's 'as soon as').", DefaultValueFactory = _ => ExtractionOptions.DefaultOmegaTolerance };
        public Option<int?> Segment { get; } = new("--cotw-segment") { Description = "CoTW segment length, frames at the analysis rate (default: searched)." };
        public Option<int?> Slack { get; } = new("--cotw-slack") { Description = "CoTW slack, frames (default: searched)." };
        public Option<string> SlackMode { get; } = new("--cotw-slack-mode") { Description = "boundary (each boundary within slack of nominal, default) or cumulative (Nielsen's COW: shifts add up, boundary i within min(i, N-i) x slack).", DefaultValueFactory = _ => OptionChoices.Word(CotwSlackMode.PerBoundary) };
        public Option<string> NeutralSearch { get; } = new("--neutral-search") { Description = "screened (default: one CoTW configuration per candidate, the grid for the winner) or exhaustive (the grid for every candidate).", DefaultValueFactory = _ => OptionChoices.Word(MotionStyle.Core.Features.NeutralSearch.Screened) };
        public Option<string> Temporal { get; } = new("--temporal") { Description = "The set's temporal feature: cycle (gait-cycle period ratio where both clips are gaits, default) or length (the paper's Eq. 14, take durations). The speed ratio is kept either way.", DefaultValueFactory = _ => OptionChoices.Word(TemporalRatio.Cycle) };
        public Option<string> Residual { get; } = new("--residual") { Description = "Gaits: the movement the cycle form does not explain, played on the output's own time: highpass (only above the fold's harmonics, default), all, or off.", DefaultValueFactory = _ => "highpass" };
        public Option<string[]> Weights { get; } = new("--weight") { Description = "JOINT=W overrides of the gait weights (repeatable).", AllowMultipleArgumentsPerToken = true };
        public Option<bool> KeepSignals { get; } = new("--keep-signals") { Description = "Also write the per-frame movement, posture, warp path, neutral signals and J(omega) curves of gait sets (figures, research, apply --alignment cotw); by default a gait set holds its cycle form only." };

        public IEnumerable<Option> All => new Option[] { DofMode, OmegaMode, CueFit, Alignment, Fps, OmegaGrid, OmegaTolerance, Segment, Slack, SlackMode, NeutralSearch, Temporal, Residual, Weights, KeepSignals };

        /// <summary>How the sets are written: compact (float32 matrices, no per-frame data a cycle form carries) unless --keep-signals.</summary>
        public SfSetWriteOptions WriteOptions(ParseResult r) => new() { KeepSignals = r.GetValue(KeepSignals), SinglePrecision = true };

        public ExtractionOptions Build(ParseResult r)
        {
            var o = new ExtractionOptions
            {
                AnalysisFrameRate = r.GetValue(Fps),
                RotationMode = OptionChoices.Parse<RotationMode>(r.GetValue(DofMode), "--dof-mode"),
                OmegaMode = OptionChoices.Parse<OmegaMode>(r.GetValue(OmegaMode), "--omega-mode"),
                CueFit = OptionChoices.Parse<CueFit>(r.GetValue(CueFit), "--cue-fit"),
                Alignment = OptionChoices.Parse<AlignmentMode>(r.GetValue(Alignment), "--alignment"),
                Cotw = new CotwOptions
                {
                    SegmentLengthFrames = r.GetValue(Segment), SlackFrames = r.GetValue(Slack),
                    SlackMode = OptionChoices.Parse<CotwSlackMode>(r.GetValue(SlackMode), "--cotw-slack-mode"),
                },
                NeutralSearch = OptionChoices.Parse<NeutralSearch>(r.GetValue(NeutralSearch), "--neutral-search"),
                Temporal = OptionChoices.Parse<TemporalRatio>(r.GetValue(Temporal), "--temporal"),
                OmegaTolerance = r.GetValue(OmegaTolerance),
            };
            switch (OptionChoices.Parse(r.GetValue(Residual)!, "--residual", ("highpass", 0), ("all", 1), ("off", 2)))
            {
                case 1: o.ResidualCutoffHarmonics = 0; break;
                case 2: o.MovementResidual = false; break;
            }
            if (r.GetValue(OmegaGrid) is string grid)
            {
                string[] p = grid.Split(':');
                if (p.Length != 3 || !double.TryParse(p[0], System.Globalization.CultureInfo.InvariantCulture, out double lo)
                    || !double.TryParse(p[1], System.Globalization.CultureInfo.InvariantCulture, out double step)
                    || !double.TryParse(p[2], System.Globalization.CultureInfo.InvariantCulture, out double hi))
                    throw new ArgumentException($"--omega-grid '{grid}' is not min:step:max in Hz.");
                o.OmegaMinHz = lo; o.OmegaStepHz = step; o.OmegaMaxHz = hi;
            }
            string[] overrides = r.GetValue(Weights) ?? Array.Empty<string>();
            if (overrides.Length > 0)
            {
                var map = new Dictionary<string, double>(StringComparer.OrdinalIgnoreCase);
                foreach (string kv in overrides)
                {
                    int eq = kv.IndexOf('=');
                    if (eq <= 0 || !double.TryParse(kv[(eq + 1)..], System.Globalization.CultureInfo.InvariantCulture, out double w) || w < 0 || double.IsInfinity(w))
                        throw new ArgumentException($"--weight '{kv}' is not JOINT=W with W a finite number >= 0.");
                    map[kv[..eq]] = w;
                }
                o.WeightOfJoint = joint => map.TryGetValue(joint, out double w) ? w : GaitWeights.ForJoint(joint);
            }
            o.Validate();
            return o;
        }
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
            SfSetJson.WriteFile(result.Set, r.GetValue(output)!, shared.WriteOptions(r));
            Console.WriteLine(r.GetValue(json) ? Summary(result).ToJsonString(new JsonSerializerOptions { WriteIndented = true }) : Text(result, r.GetValue(output)!));
            return 0;
        }));
        return command;
    }

    /// <summary>The JSON summary of an extraction.</summary>
    public static JsonObject Summary(ExtractionResult result)
    {
        SecondaryFeatureSet set = result.Set;
        return new JsonObject
        {
            ["style"] = set.StyleClip,
            ["neutral"] = set.Neutral,
            ["scores"] = new JsonArray(set.Similarity.Select(x => (JsonNode)new JsonObject { ["neutral"] = x.Neutral, ["score"] = Math.Round(x.Score, 6) }).ToArray()),
            ["temporal"] = set.Temporal,
            ["temporalLength"] = set.TemporalLength,
            ["temporalCycle"] = set.TemporalCycle,
            ["temporalUsed"] = OptionChoices.Word(set.TemporalSource),
            ["alignment"] = OptionChoices.Word(set.Settings.Alignment),
            ["dofs"] = set.DofCount,
            ["omegas"] = new JsonObject(set.Dofs.Select(d => new KeyValuePair<string, JsonNode?>(d.Name, Math.Round(d.Omega, 4)))),
            ["cotw"] = new JsonObject { ["segmentFrames"] = set.Settings.CotwSegmentFrames, ["slackFrames"] = set.Settings.CotwSlackFrames },
            ["elapsedMs"] = Math.Round(result.ElapsedMs, 2),
        };
    }

    static string Text(ExtractionResult result, string path)
    {
        SecondaryFeatureSet set = result.Set;
        string scores = string.Join(", ", set.Similarity.Select(x => $"{x.Neutral} {x.Score:F3}"));
        string cycle = set.TemporalCycle.HasValue ? $"{set.TemporalCycle:F3}" : "n/a";
        return $"{set.StyleClip}: neutral {set.Neutral} (G: {scores}); temporal {set.Temporal:F3} ({OptionChoices.Word(set.TemporalSource)}; length {set.TemporalLength:F3}, cycle {cycle}); " +
               $"{set.DofCount} DOFs, mean omega {set.Dofs.Average(d => d.Omega):F2} Hz; {result.ElapsedMs:F0} ms -> {path}";
    }
}

using System;
using System.CommandLine;
using System.Diagnostics;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Feet;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using MotionStyle.Core.Signal;
using MotionStyle.Evaluation;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// <c>motionstyle evaluate --corpus DIR [--json] [--styles a,b] [--max-pairs N] [-o results.md]</c>: style translation
/// measured against real styled takes; <c>motionstyle evaluate --skate CLIP.bvh [--json]</c>: the foot-skate metric of any clip.
/// </summary>
public static class EvaluateCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var corpus = new Option<string?>("--corpus") { Description = "A folder of {prefix}_{content}_{style}_{take}.bvh takes ('normal' is the neutral style)." };
        var skate = new Option<string?>("--skate") { Description = "Print the foot-skate metric of one BVH clip (its own contacts) instead." };
        var json = new Option<bool>("--json") { Description = "Print JSON instead of markdown." };
        var styles = new Option<string?>("--styles") { Description = "Comma-separated styles to evaluate (default: all)." };
        var maxPairs = new Option<int?>("--max-pairs") { Description = "At most N ordered take pairs per style (default: all)." };
        var output = new Option<string?>("--output", "-o") { Description = "Also write the results to this file: JSON when it ends in .json, markdown otherwise." };
        var parallel = new Option<int>("--parallel") { Description = "Pairs evaluated at once.", DefaultValueFactory = _ => Math.Max(1, Environment.ProcessorCount) };
        var noTemporal = new Option<bool>("--no-temporal") { Description = "Skip the per-style temporal ratio survey (Table 2)." };
        var quiet = new Option<bool>("--quiet", "-q") { Description = "No progress lines on stderr." };
        var alignment = new Option<string>("--alignment") { Description = "Method variant: auto (gait phase, default), phase or cotw.", DefaultValueFactory = _ => OptionChoices.Word(AlignmentMode.Auto) };
        var dofMode = new Option<string>("--dof-mode") { Description = "Method variant: logMap (default) or euler (the paper's joint angles).", DefaultValueFactory = _ => OptionChoices.Word(RotationMode.LogMap) };
        var cueFit = new Option<string>("--cue-fit") { Description = "Method variant: leastSquares (default) or interpolating (the paper).", DefaultValueFactory = _ => OptionChoices.Word(MotionStyle.Core.Features.CueFit.LeastSquares) };
        var gaitDuration = new Option<string>("--gait-duration") { Description = "Method variant: speed (default) or cadence.", DefaultValueFactory = _ => OptionChoices.Word(GaitDuration.Speed) };
        var temporal = new Option<string>("--temporal") { Description = "Method variant: cycle (default) or length (the paper's Eq. 14) as the set's temporal feature.", DefaultValueFactory = _ => OptionChoices.Word(TemporalRatio.Cycle) };
        var omegaTolerance = new Option<double>("--omega-tolerance") { Description = "Method variant: where omega stops on J(omega), as extract's option.", DefaultValueFactory = _ => ExtractionOptions.DefaultOmegaTolerance };
        var omegaMaxHz = new Option<double>("--omega-max") { Description = "Method variant: the omega grid's top, Hz.", DefaultValueFactory = _ => new ExtractionOptions().OmegaMaxHz };
        var variant = new Option<string?>("--variant") { Description = "A README row's whole method: default, cotw (CoTW alignment), paper (Euler DOFs, CoTW, interpolating cues, Eq. 14, uniform retiming) or no-residual (the defaults without the movement residual). Not combinable with the single method options." };
        var command = new Command("evaluate", "Evaluate style translation on a corpus against real styled takes and two baselines, or measure a clip's foot skate.")
        {
            corpus, skate, json, styles, maxPairs, output, parallel, noTemporal, quiet, alignment, dofMode, cueFit, gaitDuration, temporal, omegaTolerance, omegaMaxHz, variant,
        };
        command.SetAction(r => CliErrors.Run(() =>
        {
            string? clip = r.GetValue(skate), folder = r.GetValue(corpus);
            if ((clip == null) == (folder == null)) throw new ArgumentException("Give either --corpus DIR or --skate CLIP.bvh.");
            if (clip != null) return Skate(clip, r.GetValue(json), Console.Out);
            var options = new CorpusEvaluationOptions
            {
                Styles = r.GetValue(styles)?.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries),
                MaxPairsPerStyle = r.GetValue(maxPairs),
                MaxDegreeOfParallelism = r.GetValue(parallel),
                TemporalSurvey = !r.GetValue(noTemporal),
            };
            AlignmentMode mode = OptionChoices.Parse<AlignmentMode>(r.GetValue(alignment), "--alignment");
            options.Extraction.Alignment = mode;
            options.Translation.Alignment = mode;
            options.Extraction.RotationMode = OptionChoices.Parse<RotationMode>(r.GetValue(dofMode), "--dof-mode");
            options.Extraction.CueFit = OptionChoices.Parse<CueFit>(r.GetValue(cueFit), "--cue-fit");
            options.Translation.GaitDuration = OptionChoices.Parse<GaitDuration>(r.GetValue(gaitDuration), "--gait-duration");
            options.Extraction.Temporal = OptionChoices.Parse<TemporalRatio>(r.GetValue(temporal), "--temporal");
            options.Extraction.OmegaTolerance = r.GetValue(omegaTolerance);
            options.Extraction.OmegaMaxHz = r.GetValue(omegaMaxHz);
            if (r.GetValue(variant) is string named)
            {
                foreach (Option single in new Option[] { alignment, dofMode, cueFit, gaitDuration, temporal, omegaTolerance, omegaMaxHz })
                    if (r.GetResult(single) is { Implicit: false })
                        throw new ArgumentException($"--variant sets the whole method; drop {single.Name} or --variant.");
                EvaluationVariants.Configure(options, OptionChoices.Parse(named, "--variant",
                    ("default", EvaluationVariant.Default), ("cotw", EvaluationVariant.CotwAlignment), ("paper", EvaluationVariant.PaperSettings), ("no-residual", EvaluationVariant.NoResidual)));
            }
            if (!r.GetValue(quiet))
            {
                var gate = new object();
                options.Progress = line => { lock (gate) Console.Error.WriteLine(line); };
            }
            return Corpus(folder!, options, r.GetValue(json), r.GetValue(output), Console.Out, r.GetValue(quiet) ? null : Console.Error);
        }));
        return command;
    }

    /// <summary>Runs the corpus evaluation and prints it; returns the exit code.</summary>
    public static int Corpus(string folder, CorpusEvaluationOptions options, bool json, string? outputPath, TextWriter stdout, TextWriter? log)
    {
        var watch = Stopwatch.StartNew();
        EvaluationResults results = CorpusEvaluation.Run(folder, options);
        watch.Stop();
        stdout.Write(json ? JsonWriter.Write(EvaluationReport.ToJson(results), true) : EvaluationReport.ToMarkdown(results));
        if (outputPath != null)
        {
            bool asJson = outputPath.EndsWith(".json", StringComparison.OrdinalIgnoreCase);
            AtomicFile.WriteAllText(outputPath, asJson ? JsonWriter.Write(EvaluationReport.ToJson(results), true) : EvaluationReport.ToMarkdown(results));
        }
        log?.WriteLine($"evaluated {results.Pairs.Count} pairs in {watch.Elapsed.TotalSeconds:F1} s ({options.MaxDegreeOfParallelism} at once)");
        return 0;
    }

    /// <summary>Prints the skate metric of one clip against its own contacts.</summary>
    public static int Skate(string path, bool json, TextWriter stdout)
    {
        MotionClip clip = BvhReader.ReadFile(path);
        LegRig legs = LegDetection.Detect(clip.Skeleton);
        FootContacts contacts = FootContactDetector.Detect(clip, legs);
        SkateReport report = SkateMetric.Measure(clip, legs, contacts);
        if (json)
        {
            JsonValue o = JsonBuild.NewObject().Set("clip", clip.Name).Set("frames", clip.FrameCount).Set("fps", clip.FrameRate);
            foreach ((string name, FootSkate s) in new[] { ("left", report.Left), ("right", report.Right), ("overall", report.Overall) })
                o.Set(name, JsonBuild.NewObject()
                    .Set("contactFrames", s.ContactFrames).Set("contactShare", Math.Round(s.ContactShare, 6))
                    .Set("meanSlideCmPerFrame", Math.Round(s.MeanSlideCmPerFrame, 6)).Set("maxSlideCmPerFrame", Math.Round(s.MaxSlideCmPerFrame, 6))
                    .Set("meanSlideCmPerSecond", Math.Round(s.MeanSlideCmPerSecond, 6))
                    .Set("meanPenetrationCm", Math.Round(s.MeanPenetrationCm, 6)).Set("maxPenetrationCm", Math.Round(s.MaxPenetrationCm, 6)));
            o.Set("contacts", JsonBuild.NewObject()
                .Set("left", JsonBuild.Array(contacts.Left.Intervals.Select(i => JsonBuild.Array(new double[] { i.StartFrame, i.EndFrame }))))
                .Set("right", JsonBuild.Array(contacts.Right.Intervals.Select(i => JsonBuild.Array(new double[] { i.StartFrame, i.EndFrame })))));
            stdout.Write(JsonWriter.Write(o, true));
        }
        else
        {
            stdout.WriteLine($"{clip.Name}: {clip.FrameCount} frames at {clip.FrameRate:G} fps");
            stdout.WriteLine(report.ToString());
        }
        return 0;
    }
}

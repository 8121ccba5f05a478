using System;
using System.CommandLine;
using System.Linq;
using MotionStyle.Authoring.Feet;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Reports;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Cli.Commands;

/// <summary><c>motionstyle apply --features F.sfset --neutral N.bvh -o OUT.bvh [--weight W] [--runtime [--fps F] [--dt-jitter J]]</c>.</summary>
public static class ApplyCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var features = new Option<string[]>("--features", "-f") { Description = "The .sfset (or .sfset.json) file (repeat to blend several sets).", Required = true, AllowMultipleArgumentsPerToken = true };
        var mix = new Option<string?>("--mix") { Description = "Blend weights of the sets, comma-separated (default: 1 each for one set, equal shares for several)." };
        var neutral = new Option<string>("--neutral") { Description = "The neutral BVH clip to style.", Required = true };
        var output = new Option<string>("--output", "-o") { Description = "The styled BVH file to write.", Required = true };
        var weight = new Option<double>("--weight", "-w") { Description = "Style weight: 0 neutral, 1 as extracted, >1 exaggerates.", DefaultValueFactory = _ => 1.0 };
        var noIk = new Option<bool>("--no-foot-ik") { Description = "Do not correct foot skate." };
        var alignment = new Option<string>("--alignment") { Description = "auto, phase or cotw.", DefaultValueFactory = _ => OptionChoices.Word(AlignmentMode.Auto) };
        var fps = new Option<double?>("--fps") { Description = "Output frame rate, Hz (default: the neutral's); with --runtime, the rate the player is stepped at." };
        var runtime = new Option<bool>("--runtime") { Description = "Step the runtime player's per-frame code (as Unity plays it) instead of the offline loop." };
        var jitter = new Option<double>("--dt-jitter") { Description = "With --runtime: relative jitter of each time step, 0..0.9 (0.3: steps of 0.7..1.3 frames).", DefaultValueFactory = _ => 0.0 };
        var seed = new Option<int>("--seed") { Description = "With --runtime: seed of the time-step jitter.", DefaultValueFactory = _ => 1 };
        var json = new Option<bool>("--json") { Description = "Print a JSON summary." };
        var command = new Command("apply", "Apply an SF set to a neutral clip (style translation), with foot-plant correction.") { features, mix, neutral, output, weight, noIk, alignment, fps, runtime, jitter, seed, json };
        command.SetAction(r => CliErrors.Run(() =>
        {
            if (r.GetValue(fps) is double rate) MotionClip.CheckFrameRate(rate, "--fps");
            SecondaryFeatureSet[] all = r.GetValue(features)!.Select(SfSetJson.ReadFile).ToArray();
            double[] shares = r.GetValue(mix) is string m
                ? m.Split(',').Select(x => double.TryParse(x, System.Globalization.NumberStyles.Float, System.Globalization.CultureInfo.InvariantCulture, out double v) ? v : throw new ArgumentException($"--mix '{m}' is not a list of numbers.")).ToArray()
                : Enumerable.Repeat(1.0 / all.Length, all.Length).ToArray();
            if (shares.Length != all.Length) throw new ArgumentException($"--mix has {shares.Length} weights for {all.Length} sets.");
            var blend = all.Select((x, i) => new WeightedFeatureSet(x, shares[i])).ToArray();
            SecondaryFeatureSet set = all[0];
            MotionClip target = BvhReader.ReadFile(r.GetValue(neutral)!);
            var options = new TranslationOptions
            {
                Weight = r.GetValue(weight),
                FootCorrection = !r.GetValue(noIk),
                OutputFrameRate = r.GetValue(fps),
                Alignment = OptionChoices.Parse<AlignmentMode>(r.GetValue(alignment), "--alignment"),
            };
            if (!r.GetValue(runtime) && r.GetValue(jitter) != 0) throw new ArgumentException("--dt-jitter needs --runtime.");
            TranslationResult result = CliErrors.Naming($"{string.Join(", ", r.GetValue(features)!)} on {r.GetValue(neutral)}", () => r.GetValue(runtime)
                ? StyleTranslator.ApplyRuntime(blend, target, options, r.GetValue(fps), r.GetValue(jitter), r.GetValue(seed))
                : StyleTranslator.Apply(blend, target, options));
            BvhWriter.WriteFile(result.Clip, r.GetValue(output)!, 6);
            JsonValue summary = Summary(result, set);
            LegRig? legs = LegDetection.TryDetect(target.Skeleton);
            // Lengths are in the target file's unit; which one is said (additive keys; the skate keys keep their names).
            summary.Set("lengthUnit", LengthUnits.Word(legs));
            summary.Set("legLength", JsonValues.NumberOrNull(legs?.MeanLengthCm));
            string unit = LengthUnits.Word(legs), note = LengthUnits.Note(legs) is string n ? $" ({n})" : "";
            // Said on stderr too, so a plain run does not pass over what was left out.
            foreach (string w in result.Warnings) Console.Error.WriteLine($"warning: {w}");
            Console.WriteLine(r.GetValue(json) ? CliJson.Text(summary)
                : $"{set.Source.StyleClip} -> {target.Name}: {result.Clip.FrameCount} frames (x{result.TimeScale:F3}, {OptionChoices.Word(result.Alignment)}); skate {Skate(result.SkateBefore, unit)} -> {Skate(result.SkateAfter ?? result.SkateBefore, unit)}{note} -> {r.GetValue(output)}");
            return 0;
        }));
        return command;
    }

    /// <summary>The JSON summary of a translation; where the played frames changed direction, when and to what ("directionChanges").</summary>
    public static JsonValue Summary(TranslationResult result, SecondaryFeatureSet set)
    {
        JsonValue summary = JsonBuild.NewObject()
            .Set("style", set.Source.StyleClip)
            .Set("frames", result.Clip.FrameCount)
            .Set("fps", result.Clip.FrameRate)
            .Set("timeScale", result.TimeScale)
            .Set("cadenceScale", result.PeriodRatio) // the key keeps its 0.1 name (a stable --json schema); the value is the period ratio
            .Set("alignment", OptionChoices.Word(result.Alignment))
            .Set("skateBeforeCmPerFrame", JsonValues.NumberOrNull(result.SkateBefore?.Overall.MeanSlideCmPerFrame))
            .Set("skateAfterCmPerFrame", JsonValues.NumberOrNull(result.SkateAfter?.Overall.MeanSlideCmPerFrame))
            .Set("contactShare", JsonValues.NumberOrNull(result.SkateBefore?.Overall.ContactShare))
            .Set("travel", TravelDirections.Name(result.Travel))
            .Set("warnings", CliJson.Strings(result.Warnings));
        if (result.DirectionChanges.Length > 0)
            summary.Set("directionChanges", JsonBuild.Array(result.DirectionChanges.Select((d, i) => JsonBuild.NewObject()
                .Set("seconds", result.DirectionChangeSeconds[i])
                .Set("travel", TravelDirections.Name(d)))));
        return summary;
    }

    // Three decimals of a cm; three significant digits of another unit (metres: 0.00704, not 0.007).
    static string Skate(SkateReport? r, string unit) => r == null ? "n/a"
        : (unit == "cm" ? r.Overall.MeanSlideCmPerFrame.ToString("F3", System.Globalization.CultureInfo.InvariantCulture)
            : r.Overall.MeanSlideCmPerFrame.ToString("G3", System.Globalization.CultureInfo.InvariantCulture)) + $" {unit}/frame";
}

using System;
using System.CommandLine;
using System.IO;
using MotionStyle.Authoring.Extraction;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// <c>motionstyle demo [-o DIR]</c>: the README's main job on the clips shipped in Samples~: extracts four styles
/// (elderly, active, feminine, masculine) against two neutral walks, translates each onto a third neutral walk, and
/// writes an HTML report of the first.
/// </summary>
public static class DemoCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var output = new Option<string>("--output", "-o") { Description = "Output folder.", DefaultValueFactory = _ => Path.Combine("out", "demo") };
        var clips = new Option<string?>("--clips") { Description = "Folder of the sample clips (default: Samples~/NpcWalkStyling/Clips of this package)." };
        var command = new Command("demo", "Extract styles from the shipped sample clips and translate them onto another neutral walk.") { output, clips };
        command.SetAction(r => CliErrors.Run(() =>
        {
            string folder = r.GetValue(clips) ?? FindSampleClips();
            string F(string name) => Path.Combine(folder, $"dataset-2_walk_{name}.bvh");
            string[] styles = { F("elderly_001"), F("active_001"), F("feminine_001"), F("masculine_001") };
            string[] neutrals = { F("normal_001"), F("normal_002") };
            string[] targets = { F("normal_003") };
            Console.WriteLine($"Motion Style demo: {styles.Length} styles from {folder}, neutral library of {neutrals.Length}, translated onto dataset-2_walk_normal_003");
            int code = BatchCommand.RunAndReport(styles, neutrals, targets, r.GetValue(output)!, new ExtractionOptions(), Environment.ProcessorCount);
            // A playable page of the first style: neutral, translated and (no real take of the target exists) figures.
            string page = ReportCommand.Run(new ReportRequest
            {
                OutputDir = Path.Combine(r.GetValue(output)!, "report"),
                Style = styles[0],
                Neutrals = neutrals,
                Target = targets[0],
            });
            Console.WriteLine($"report: {page}");
            return code;
        }));
        return command;
    }

    static string FindSampleClips()
    {
        foreach (string start in new[] { Directory.GetCurrentDirectory(), AppContext.BaseDirectory })
            for (var d = new DirectoryInfo(start); d != null; d = d.Parent)
            {
                string candidate = Path.Combine(d.FullName, "Samples~", "NpcWalkStyling", "Clips");
                if (Directory.Exists(candidate)) return candidate;
            }
        throw new DirectoryNotFoundException("Samples~/NpcWalkStyling/Clips not found above the current folder; pass --clips.");
    }
}

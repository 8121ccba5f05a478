using System;
using System.CommandLine;
using System.IO;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;

namespace MotionStyle.Cli.Commands;

/// <summary><c>motionstyle convert IN.bvh -o OUT.bvh [--fps N] [--decimals D]</c>.</summary>
public static class ConvertCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var input = new Argument<string>("input") { Description = "BVH file to read." };
        var output = new Option<string>("--output", "-o") { Description = "BVH file to write.", Required = true };
        var fps = new Option<double?>("--fps") { Description = "Resample to this frame rate, Hz (rotations as log-map vectors, cubic, each value within its four neighbouring frames; round((frames - 1) x new / old) + 1 frames: the duration to within half an output frame)." };
        var decimals = new Option<int?>("--decimals") { Description = "Fixed decimals for channel values (default: exact round-trip)." };
        var command = new Command("convert", "Read a BVH file and write it back, optionally resampled.") { input, output, fps, decimals };
        command.SetAction(r => CliErrors.Run(() => Run(r.GetValue(input)!, r.GetValue(output)!, r.GetValue(fps), r.GetValue(decimals), Console.Out)));
        return command;
    }

    /// <summary>Converts <paramref name="inputPath"/> into <paramref name="outputPath"/>.</summary>
    public static int Run(string inputPath, string outputPath, double? fps, int? decimals, TextWriter log)
    {
        if (fps.HasValue) MotionClip.CheckFrameRate(fps.Value, "--fps");
        MotionClip clip = BvhReader.ReadFile(inputPath);
        if (fps.HasValue)
        {
            // The resampled clip must read back: at most the reader's frames, checked before anything is allocated.
            double frames = (clip.FrameCount - 1) * fps.Value / clip.FrameRate + 1;
            if (frames > BvhReader.MaxFrames)
                throw new CliInputException($"{inputPath}: {clip.FrameCount} frames at {clip.FrameRate:0.###} Hz would be {frames:0} at {fps.Value:0.###} Hz, over the {BvhReader.MaxFrames} frames a BVH file may hold.", null!);
            clip = CliErrors.Naming(inputPath, () => ClipResampling.Resample(clip, fps.Value));
        }
        BvhWriter.WriteFile(clip, outputPath, decimals);
        log.WriteLine($"wrote {outputPath}: {clip.FrameCount} frames at {clip.FrameRate:0.###} fps");
        return 0;
    }
}

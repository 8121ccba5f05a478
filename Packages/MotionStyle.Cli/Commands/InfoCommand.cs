using System;
using System.CommandLine;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Reports;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Cli.Commands;

/// <summary><c>motionstyle info CLIP.bvh [--json]</c>: joints, channels, frames, rate, DOFs kept and dropped.</summary>
public static class InfoCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var file = new Argument<string>("clip") { Description = "A BVH file." };
        var json = new Option<bool>("--json") { Description = "Print JSON instead of text." };
        var command = new Command("info", "Describe a BVH clip: joints, channels, frames, frame rate, analysis DOFs kept and dropped.") { file, json };
        command.SetAction(result => CliErrors.Run(() => Run(result.GetValue(file)!, result.GetValue(json), Console.Out)));
        return command;
    }

    /// <summary>Prints the description of <paramref name="path"/>.</summary>
    public static int Run(string path, bool asJson, TextWriter output)
    {
        MotionClip clip = BvhReader.ReadFile(path);
        DofLayout layout = DofLayout.Create(new[] { clip }, RotationMode.LogMap);
        Skeleton s = clip.Skeleton;
        if (asJson)
        {
            JsonValue joints = JsonBuild.Array(s.Joints.Select(j => JsonBuild.NewObject()
                .Set("name", j.Name)
                .Set("parent", JsonValues.StringOrNull(j.Parent >= 0 ? s.Joints[j.Parent].Name : null))
                .Set("channels", CliJson.Strings(j.Channels.Select(c => c.ToString())))));
            JsonValue o = JsonBuild.NewObject()
                .Set("file", Path.GetFileName(path))
                .Set("joints", s.JointCount)
                .Set("channels", s.ChannelCount)
                .Set("frames", clip.FrameCount)
                .Set("fps", clip.FrameRate)
                .Set("durationSeconds", clip.DurationSeconds)
                .Set("motionRoot", s.Joints[layout.MotionRoot].Name)
                .Set("dofsKept", layout.DofCount)
                .Set("dofsDropped", layout.DroppedChannels.Length)
                .Set("kept", CliJson.Strings(layout.Names))
                .Set("dropped", CliJson.Strings(layout.DroppedChannels))
                .Set("skeleton", joints);
            output.WriteLine(CliJson.Text(o));
            return 0;
        }
        output.WriteLine($"{Path.GetFileName(path)}");
        output.WriteLine($"  joints     {s.JointCount} (motion root {s.Joints[layout.MotionRoot].Name})");
        output.WriteLine($"  channels   {s.ChannelCount}");
        output.WriteLine($"  frames     {clip.FrameCount} at {clip.FrameRate:0.###} fps ({clip.DurationSeconds:0.###} s)");
        output.WriteLine($"  DOFs       {layout.DofCount} kept (log-map rotations, root height), {layout.DroppedChannels.Length} constant channels dropped");
        output.WriteLine($"  path       root X/Z and heading kept out of the style DOFs");
        return 0;
    }
}

using System;
using System.IO;

namespace MotionStyle.Cli.Tests;

/// <summary>Locations in the repository for .NET-only tests.</summary>
public static class Repo
{
    static readonly Lazy<string> _root = new(() =>
    {
        for (var d = new DirectoryInfo(AppContext.BaseDirectory); d != null; d = d.Parent)
            if (File.Exists(Path.Combine(d.FullName, "package.json")) && Directory.Exists(Path.Combine(d.FullName, "Runtime")))
                return d.FullName;
        throw new DirectoryNotFoundException("package root not found above " + AppContext.BaseDirectory);
    });

    /// <summary>The package root.</summary>
    public static string Root => _root.Value;

    /// <summary>A clip shipped with the samples.</summary>
    public static string SampleClip(string name) => Path.Combine(Root, "Samples~", "NpcWalkStyling", "Clips", name);

    /// <summary>The shared corpus, or null: MOTIONSTYLE_SHARED_DATA where it names a folder, else ../shared/data beside the
    /// repository (the rule of the Core tests' <c>TestData.SharedDataOrNull</c>).</summary>
    public static string? SharedData
    {
        get
        {
            string? fromEnv = Environment.GetEnvironmentVariable("MOTIONSTYLE_SHARED_DATA");
            if (!string.IsNullOrEmpty(fromEnv) && Directory.Exists(fromEnv)) return fromEnv;
            string d = Path.GetFullPath(Path.Combine(Root, "..", "shared", "data"));
            return Directory.Exists(d) ? d : null;
        }
    }
}

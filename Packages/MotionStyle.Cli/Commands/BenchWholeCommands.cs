using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// The two figures a user meets, timed from outside as whole commands in child processes of this very tool (the same
/// build, ReadyToRun or not, with its runtime settings): one cold <c>extract</c> process, wall time; and the steady-state
/// time per clip of <c>batch -j 1</c>, the difference between a batch of 8 copies of a clip and a batch of 1, over 7.
/// </summary>
public static class BenchWholeCommands
{
    /// <summary>Runs both and prints them; <paramref name="styleFile"/> is the clip (the longest stylistic one).</summary>
    public static void Run(string styleFile, IReadOnlyList<string> neutralFiles, int runs, TextWriter o)
    {
        string work = Path.Combine(Path.GetTempPath(), "motionstyle-bench-" + Guid.NewGuid().ToString("N").Substring(0, 8));
        try
        {
            string one = Path.Combine(work, "one"), eight = Path.Combine(work, "eight"), neutrals = Path.Combine(work, "neutrals");
            foreach (string d in new[] { one, eight, neutrals }) Directory.CreateDirectory(d);
            File.Copy(styleFile, Path.Combine(one, "clip.bvh"));
            for (int i = 1; i <= 8; i++) File.Copy(styleFile, Path.Combine(eight, $"clip{i}.bvh"));
            foreach (string n in neutralFiles) File.Copy(n, Path.Combine(neutrals, Path.GetFileName(n)));
            string[] neutralArgs = neutralFiles.SelectMany(n => new[] { "--neutral", n }).ToArray();
            double seconds = ClipSeconds(styleFile);
            o.WriteLine($"whole commands ({Describe()}), median of {runs}, a {seconds:F1} s clip against {neutralFiles.Count} neutrals:");

            double cold = Median(runs, () => Time(new[] { "extract", "--style", styleFile, "-o", Path.Combine(work, "x.sfset") }.Concat(neutralArgs).ToArray()));
            o.WriteLine($"  one cold 'extract' process, wall: {cold * 1000:F0} ms");
            double b1 = Median(runs, () => Time("batch", "--styles", one, "--neutrals", neutrals, "-o", Path.Combine(work, "out1"), "-j", "1"));
            double b8 = Median(runs, () => Time("batch", "--styles", eight, "--neutrals", neutrals, "-o", Path.Combine(work, "out8"), "-j", "1"));
            o.WriteLine($"  'batch -j 1' per clip, steady state ((8 clips - 1 clip) / 7): {(b8 - b1) / 7 * 1000:F0} ms (1 clip {b1 * 1000:F0} ms, 8 clips {b8 * 1000:F0} ms)");
            WriteStages(Path.Combine(work, "out8", "timings.json"), o);
        }
        finally
        {
            try { Directory.Delete(work, true); } catch (IOException) { } // a temp folder left behind is harmless
        }
    }

    /// <summary>
    /// Where a steady-state clip's time goes: the median over clips 2 to 8 of the last 8-clip batch of each stage's
    /// milliseconds (its timings.json), so a user sees which stage to look at.
    /// </summary>
    static void WriteStages(string timings, TextWriter o)
    {
        using var json = System.Text.Json.JsonDocument.Parse(File.ReadAllText(timings));
        var stages = new List<(string Name, List<double> Ms)>();
        foreach (var row in json.RootElement.EnumerateArray().Skip(1))
        {
            if (!row.TryGetProperty("stages", out var s) || s.ValueKind != System.Text.Json.JsonValueKind.Object) continue;
            foreach (var stage in s.EnumerateObject())
            {
                int i = stages.FindIndex(x => x.Name == stage.Name);
                if (i < 0) { stages.Add((stage.Name, new List<double>())); i = stages.Count - 1; }
                stages[i].Ms.Add(stage.Value.GetDouble());
            }
        }
        if (stages.Count == 0) return;
        double Mid(List<double> v) { v.Sort(); return v[v.Count / 2]; }
        o.WriteLine("    per stage (median of clips 2-8, ms): " + string.Join(", ", stages.Select(x => FormattableString.Invariant($"{x.Name} {Mid(x.Ms):F1}"))));
    }

    /// <summary>Wall seconds of one child process of this tool; a failing child is an error (a benchmark of a failure means nothing).</summary>
    static double Time(params string[] args)
    {
        var (file, prefix) = Self();
        var start = new ProcessStartInfo(file) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        foreach (string a in prefix.Concat(args)) start.ArgumentList.Add(a);
        var watch = Stopwatch.StartNew();
        using Process p = Process.Start(start) ?? throw new InvalidOperationException($"could not start {file}");
        p.OutputDataReceived += (_, _) => { };
        p.BeginOutputReadLine();
        string err = p.StandardError.ReadToEnd();
        p.WaitForExit();
        double s = watch.Elapsed.TotalSeconds;
        if (p.ExitCode != 0) throw new InvalidOperationException($"motionstyle {string.Join(" ", args)} failed ({p.ExitCode}): {err.Trim()}");
        return s;
    }

    /// <summary>How to start this tool again: its apphost (a build, a publish or an installed tool), else the dotnet host with its dll.</summary>
    static (string File, string[] Prefix) Self()
    {
        string dll = typeof(Program).Assembly.Location;
        string? process = Environment.ProcessPath;
        if (process != null && Path.GetFileNameWithoutExtension(process) == "motionstyle") return (process, Array.Empty<string>());
        string apphost = Path.Combine(Path.GetDirectoryName(dll)!, OperatingSystem.IsWindows() ? "motionstyle.exe" : "motionstyle");
        if (File.Exists(apphost)) return (apphost, Array.Empty<string>());
        return ("dotnet", new[] { dll });
    }

    static string Describe()
    {
        // A ReadyToRun image carries a managed native header; an IL-only one does not.
        using var pe = new System.Reflection.PortableExecutable.PEReader(File.OpenRead(typeof(Program).Assembly.Location));
        bool r2r = pe.PEHeaders.CorHeader?.ManagedNativeHeaderDirectory.Size > 0;
        return (r2r ? "ReadyToRun" : "JIT only") + ", " + System.Runtime.InteropServices.RuntimeInformation.FrameworkDescription;
    }

    static double ClipSeconds(string file)
    {
        var clip = Core.Motion.BvhReader.ReadFile(file);
        return clip.DurationSeconds;
    }

    static double Median(int runs, Func<double> f)
    {
        var t = Enumerable.Range(0, runs).Select(_ => f()).OrderBy(x => x).ToList();
        return t[t.Count / 2];
    }
}

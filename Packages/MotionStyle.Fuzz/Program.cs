using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Fuzz;

/// <summary>
/// Fuzzes the BVH and SF-set readers for a fixed time with a fixed seed, and exercises what they accept at the limits
/// (<see cref="Exercises"/>: sets applied at weights and blends over 0..10, also onto accepted clips, clips resampled at
/// 1..1000 Hz, everything written read back). Fails (exit 1) on any untyped exception, any input that allocates more
/// than 64 MiB + 64x its own size while being read, any typed message that is not one line of at most 500 characters
/// naming the file and place, any NaN or Infinity in an output, and anything written that our reader refuses.
/// </summary>
public static class Program
{
    const long BaseBudgetBytes = 64L << 20;
    const long BudgetPerInputByte = 64;

    public static int Main(string[] args)
    {
        if (args.Length > 0 && args[0] == "--measure") return Measure(args.Skip(1));
        double seconds = Arg(args, "--seconds", 120);
        int seed = (int)Arg(args, "--seed", 15);
        int applyEvery = (int)Arg(args, "--apply-every", 20);
        string root = PackageRoot();
        string clips = Path.Combine(root, "Samples~", "NpcWalkStyling", "Clips");
        List<string> bvhSeeds = Directory.GetFiles(clips, "*.bvh").OrderBy(f => f, StringComparer.Ordinal).Select(f => Shorten(File.ReadAllText(f), 20)).ToList();
        List<string> setSeeds = Directory.GetFiles(Path.Combine(root, "Samples~", "NpcWalkStyling", "Styles"), "*.sfset*").Where(f => !f.EndsWith(".meta", StringComparison.Ordinal)).OrderBy(f => f, StringComparer.Ordinal).Select(File.ReadAllText).ToList();
        // Mutating and parsing a 2 MB set takes tens of milliseconds: fuzz mostly cropped copies (60 frames, 80 neutral frames).
        List<string> smallSets = setSeeds.Select(t => Crop(t, 60, 80)).ToList();
        MotionClip target = BvhReader.ReadFile(Path.Combine(clips, "dataset-2_walk_normal_003.bvh"));
        SecondaryFeatureSet[] shipped = setSeeds.Select(t => SfSetJson.Read(t, "shipped.sfset")).ToArray();

        var mutator = new Mutator(seed);
        var stats = new Stats();
        using var exercises = new Exercises(new Random(seed));
        stats.Exercises = exercises;
        SecondaryFeatureSet? previous = null;
        long clipsAccepted = 0;
        var watch = Stopwatch.StartNew();
        for (long i = 0; watch.Elapsed.TotalSeconds < seconds; i++)
        {
            if (i % 8 != 0) // BVH inputs are small and fast: seven for every SF set
            {
                int pick = mutator.Random.Next(10);
                string text = pick == 0 ? mutator.HostileBvhHeader() : mutator.Mutate(bvhSeeds[mutator.Random.Next(bvhSeeds.Count)]);
                object? clip = Read(stats.Bvh, text, "fuzz.bvh", t => BvhReader.Parse(t, "fuzz.bvh"));
                if (clip is MotionClip c && applyEvery > 0)
                {
                    clipsAccepted++;
                    // Resampled as convert --fps does; now and then a shipped set applied onto it (a neutral at the limits).
                    if (clipsAccepted % 4 == 0) exercises.Run(Exercises.Resampling, () => exercises.Convert(c));
                    if (clipsAccepted % (16L * applyEvery) == 0) exercises.Run(Exercises.Applying, () => exercises.Apply(shipped[mutator.Random.Next(shipped.Length)], null, c));
                }
            }
            else
            {
                List<string> pool = mutator.Random.Next(50) == 0 ? setSeeds : smallSets;
                string text = mutator.Mutate(pool[mutator.Random.Next(pool.Count)]);
                object? set = Read(stats.Sets, text, "fuzz.sfset.json", t => SfSetJson.Read(t, "fuzz.sfset.json"));
                if (set is SecondaryFeatureSet s && applyEvery > 0)
                {
                    SecondaryFeatureSet? other = previous;
                    if (stats.Sets.Accepted % 4 == 0) exercises.Run(Exercises.Writing, () => exercises.WriteThenRead(s));
                    if (stats.Sets.Accepted % applyEvery == 0) exercises.Run(Exercises.Applying, () => exercises.Apply(s, other, target));
                    previous = s;
                }
            }
        }
        stats.Print(watch.Elapsed.TotalSeconds, seed);
        return stats.Failed ? 1 : 0;
    }

    /// <summary><c>--measure FILE...</c>: bytes each file's read allocates (beyond its text), and how it ends.</summary>
    static int Measure(IEnumerable<string> files)
    {
        foreach (string file in files)
        {
            string text = File.ReadAllText(file);
            bool bvh = file.EndsWith(".bvh", StringComparison.OrdinalIgnoreCase);
            long before = GC.GetAllocatedBytesForCurrentThread();
            string outcome;
            try { outcome = bvh ? "read: " + BvhReader.Parse(text, file).FrameCount + " frames" : "read: " + SfSetJson.Read(text, file).Source.FrameCount + " frames"; }
            catch (Exception e) { outcome = e.GetType().Name + ": " + ErrorText.OneLine(e.Message); }
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            Console.WriteLine($"{file}: {new FileInfo(file).Length} bytes, read allocated {allocated} bytes; {outcome}");
        }
        return 0;
    }

    static object? Read(ReaderStats stats, string text, string source, Func<string, object> read)
    {
        long size = Encoding.UTF8.GetByteCount(text);
        long before = GC.GetAllocatedBytesForCurrentThread();
        long started = Stopwatch.GetTimestamp();
        object? result = null;
        try
        {
            result = read(text);
            stats.Accepted++;
        }
        catch (Exception e) when (e is MotionFormatException || e is JsonException)
        {
            stats.Rejected++;
            string m = e.Message;
            bool placed = e is MotionFormatException f ? f.Line > 0 : ((JsonException)e).Line > 0 || ((JsonException)e).JsonPath != null;
            if (m.Contains('\n') || m.Length > ErrorText.MaxMessageLength || !m.StartsWith(source, StringComparison.Ordinal) || !placed)
                stats.Note(stats.BadMessages, m);
        }
        catch (Exception e)
        {
            stats.Note(stats.Untyped, e.GetType().Name + ": " + e.Message);
        }
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        stats.ReadSeconds += Stopwatch.GetElapsedTime(started).TotalSeconds;
        stats.Bytes += size;
        stats.MaxAllocated = Math.Max(stats.MaxAllocated, allocated);
        stats.MaxPerByte = Math.Max(stats.MaxPerByte, (double)allocated / Math.Max(1, size));
        if (allocated > BaseBudgetBytes + BudgetPerInputByte * size)
            stats.Note(stats.OverBudget, $"{size}-byte input allocated {allocated} bytes: {Head(text)}");
        return result;
    }

    /// <summary>The set cut to its first <paramref name="frames"/> frames and its neutral to <paramref name="neutralFrames"/> (the warp stays inside).</summary>
    static string Crop(string json, int frames, int neutralFrames)
    {
        SecondaryFeatureSet set = SfSetJson.Read(json, "seed.sfset.json");
        set.Source.FrameCount = frames;
        set.Timeline.Movement = set.Timeline.Movement.Take(frames).ToArray();
        set.Timeline.Posture = set.Timeline.Posture.Take(frames).ToArray();
        set.Neutral.WarpPath = set.Neutral.WarpPath.Take(frames).ToArray();
        set.Neutral.FrameCount = neutralFrames;
        set.Neutral.Signals = set.Neutral.Signals.Take(neutralFrames).ToArray();
        set.Omega = null; // the full-size seeds (one input in 50) carry the J(omega) curves
        string text = SfSetJson.Write(set);
        SfSetJson.Read(text, "cropped.sfset.json"); // the seed itself must be valid
        return text;
    }

    static string Shorten(string bvh, int frames)
    {
        int motion = bvh.IndexOf("MOTION", StringComparison.Ordinal);
        int pos = motion;
        for (int line = 0; line < 3 + frames && pos >= 0; line++) pos = bvh.IndexOf('\n', pos + 1);
        string head = pos > 0 ? bvh.Substring(0, pos + 1) : bvh;
        int framesAt = head.IndexOf("Frames:", motion, StringComparison.Ordinal);
        int end = head.IndexOf('\n', framesAt);
        return head.Substring(0, framesAt) + "Frames: " + frames + head.Substring(end);
    }

    static string Head(string text) => ErrorText.Cut(text.Replace('\n', ' '));

    static double Arg(string[] args, string name, double fallback)
    {
        int i = Array.IndexOf(args, name);
        return i >= 0 && i + 1 < args.Length ? double.Parse(args[i + 1], CultureInfo.InvariantCulture) : fallback;
    }

    static string PackageRoot()
    {
        for (var d = new DirectoryInfo(AppContext.BaseDirectory); d != null; d = d.Parent)
            if (File.Exists(Path.Combine(d.FullName, "package.json")) && Directory.Exists(Path.Combine(d.FullName, "Samples~")))
                return d.FullName;
        throw new DirectoryNotFoundException("package root not found above " + AppContext.BaseDirectory);
    }

    sealed class ReaderStats
    {
        public long Accepted, Rejected, MaxAllocated;
        public double MaxPerByte, ReadSeconds;
        public long Bytes;
        public readonly List<string> Untyped = new(), BadMessages = new(), OverBudget = new();
        public void Note(List<string> list, string what) { list.Add(ErrorText.OneLine(what)); }
    }

    sealed class Stats
    {
        public readonly ReaderStats Bvh = new(), Sets = new();
        public Exercises? Exercises;
        public void Note(List<string> list, string what) => list.Add(ErrorText.OneLine(what));

        public bool Failed => Bvh.Untyped.Count + Sets.Untyped.Count + Bvh.OverBudget.Count + Sets.OverBudget.Count
                              + Bvh.BadMessages.Count + Sets.BadMessages.Count > 0 || Exercises?.Failed == true;

        public void Print(double seconds, int seed)
        {
            Console.WriteLine($"fuzz: seed {seed}, {seconds:F0} s, heap limit {Environment.GetEnvironmentVariable("DOTNET_GCHeapHardLimit") ?? "none"}");
            foreach (var (name, r) in new[] { ("bvh", Bvh), ("sfset", Sets) })
            {
                Console.WriteLine($"  {name}: {r.Accepted + r.Rejected + r.Untyped.Count} inputs, {r.Accepted} accepted, {r.Rejected} typed errors, {r.Untyped.Count} untyped, " +
                                  $"{r.BadMessages.Count} messages without file/place or too long, {r.OverBudget.Count} over the allocation budget; " +
                                  $"{r.Bytes / 1048576.0:F0} MiB read in {r.ReadSeconds:F1} s; max allocated {r.MaxAllocated / 1048576.0:F1} MiB, max {r.MaxPerByte:F1} bytes per input byte");
                foreach (string s in r.Untyped.Concat(r.BadMessages).Concat(r.OverBudget).Take(10)) Console.WriteLine("    " + s);
            }
            Exercises?.Print();
            Console.WriteLine(Failed ? "FAILED" : "passed");
        }
    }
}

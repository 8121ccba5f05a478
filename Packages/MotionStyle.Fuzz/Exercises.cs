using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Fuzz;

/// <summary>
/// What the program does with accepted input at the limits of its ranges (issue 25): sets applied at weights over the
/// whole 0..10 and blended with shares over 0..10, clips resampled as <c>convert --fps</c> does at rates over 1..1000 Hz,
/// and everything written (resampled and applied clips, accepted sets) read back by our own readers. A refusal must be
/// typed; an output must be finite and must read back.
/// </summary>
public sealed class Exercises : IDisposable
{
    readonly Random _random;
    readonly System.Diagnostics.Stopwatch _wall = System.Diagnostics.Stopwatch.StartNew(), _busy = new();
    readonly System.Diagnostics.Stopwatch[] _kinds = { new(), new(), new() };
    readonly string _dir = Path.Combine(Path.GetTempPath(), "ms-fuzz-" + Guid.NewGuid().ToString("N"));

    public long Converted, ConvertRefused, Applied, ApplyRefused, Blended, WrittenRead, WriteRefused;
    public readonly List<string> Untyped = new(), NonFinite = new(), NotReadBack = new();

    public Exercises(Random random)
    {
        _random = random;
        Directory.CreateDirectory(_dir);
    }

    /// <summary>Kinds of exercise, each given its own share of the run.</summary>
    public const int Resampling = 0, Applying = 1, Writing = 2;

    /// <summary>
    /// Runs <paramref name="exercise"/> while its kind has taken under 15 % of the run (45 % for the three): they are
    /// slower than a read (a resampling to 1000 Hz, an apply at 20 times the target's length), and the readers must keep
    /// most of the time; a share per kind keeps one from starving the others.
    /// </summary>
    public void Run(int kind, Action exercise)
    {
        if (_kinds[kind].Elapsed.TotalSeconds > 0.15 * _wall.Elapsed.TotalSeconds) return;
        _busy.Start();
        _kinds[kind].Start();
        try { exercise(); }
        finally { _busy.Stop(); _kinds[kind].Stop(); }
    }

    public bool Failed => Untyped.Count + NonFinite.Count + NotReadBack.Count > 0;

    /// <summary>A weight over the whole range 0..10, its ends and 1 one time in four each.</summary>
    double Weight() => _random.Next(4) switch { 0 => 0, 1 => 10, 2 => 1, _ => 10 * _random.NextDouble() };

    /// <summary>A rate over 1..1000 Hz, the ends one time in three each.</summary>
    double Rate() => _random.Next(3) switch { 0 => MotionClip.MinFrameRate, 1 => MotionClip.MaxFrameRate, _ => 1 + 999 * _random.NextDouble() };

    /// <summary><c>convert --fps</c>: the clip resampled (the frame bound as convert checks it), the result finite and read back.</summary>
    public void Convert(MotionClip clip)
    {
        double rate = Rate();
        if ((clip.FrameCount - 1) * rate / clip.FrameRate + 1 > 200_000) return; // convert refuses past the reader's frames; the fuzz stays fast
        MotionClip resampled;
        try { resampled = ClipResampling.Resample(clip, rate); }
        catch (Exception e) when (Typed(e)) { ConvertRefused++; return; }
        catch (Exception e) { Untyped.Add(Line($"convert --fps {rate}: {e.GetType().Name}: {e.Message}")); return; }
        Converted++;
        if (!resampled.Values.All(double.IsFinite)) NonFinite.Add(Line($"convert --fps {rate}: {resampled.Values.Count(v => !double.IsFinite(v))} non-finite values"));
        WriteThenRead(resampled, $"convert --fps {rate}");
    }

    /// <summary>An accepted set applied at a weight over 0..10 (onto <paramref name="target"/>); sometimes blended with <paramref name="other"/>.</summary>
    public void Apply(SecondaryFeatureSet set, SecondaryFeatureSet? other, MotionClip target)
    {
        bool blend = other != null && _random.Next(3) == 0;
        var sets = blend ? new[] { new WeightedFeatureSet(set, Weight()), new WeightedFeatureSet(other!, Weight()) } : new[] { new WeightedFeatureSet(set, 1) };
        var options = new TranslationOptions { Weight = Weight(), FootCorrection = _random.Next(2) == 0 };
        string what = blend ? $"blend {sets[0].Weight:G3}/{sets[1].Weight:G3} at weight {options.Weight:G3}" : $"apply at weight {options.Weight:G3}";
        TranslationResult r;
        try { r = StyleTranslator.Apply(sets, target, options); }
        catch (Exception e) when (Typed(e)) { ApplyRefused++; return; }
        catch (Exception e) { Untyped.Add(Line($"{what}: {e.GetType().Name}: {e.Message}")); return; }
        Applied++;
        if (blend) Blended++;
        if (!r.Clip.Values.All(double.IsFinite) || !double.IsFinite(r.TimeScale))
            NonFinite.Add(Line($"{what}: time scale {r.TimeScale}, {r.Clip.FrameCount} frames"));
        else WriteThenRead(r.Clip, what);
    }

    /// <summary>A clip we write must either be refused with a typed error before a byte is written, or read back.</summary>
    public void WriteThenRead(MotionClip clip, string what)
    {
        string path = Path.Combine(_dir, "w.bvh");
        try { BvhWriter.WriteFile(clip, path, _random.Next(2) == 0 ? 6 : null); }
        catch (MotionFormatException) { WriteRefused++; return; }
        catch (Exception e) { Untyped.Add(Line($"{what}: write: {e.GetType().Name}: {e.Message}")); return; }
        try { BvhReader.ReadFile(path); WrittenRead++; }
        catch (Exception e) { NotReadBack.Add(Line($"{what}: written clip does not read back: {e.Message}")); }
    }

    /// <summary>A set we write (an accepted one) must read back.</summary>
    public void WriteThenRead(SecondaryFeatureSet set)
    {
        string path = Path.Combine(_dir, "w.sfset");
        try { SfSetWriter.WriteFile(set, path, _random.Next(2) == 0 ? SfSetWriteOptions.Full : SfSetWriteOptions.Compact); }
        catch (JsonException) { WriteRefused++; return; }
        catch (Exception e) { Untyped.Add(Line($"set write: {e.GetType().Name}: {e.Message}")); return; }
        try { SfSetJson.ReadFile(path); WrittenRead++; }
        catch (Exception e) { NotReadBack.Add(Line($"written set does not read back: {e.Message}")); }
    }

    public void Print()
    {
        Console.WriteLine($"  limits ({_busy.Elapsed.TotalSeconds:F0} s): {Converted} resampled ({ConvertRefused} refused), {Applied} applied at weights 0..10 ({Blended} blends; {ApplyRefused} refused), " +
                          $"{WrittenRead} written and read back ({WriteRefused} refused before writing); {Untyped.Count} untyped, {NonFinite.Count} non-finite, {NotReadBack.Count} not read back");
        foreach (string s in Untyped.Concat(NonFinite).Concat(NotReadBack).Take(10)) Console.WriteLine("    " + s);
    }

    public void Dispose() { try { Directory.Delete(_dir, true); } catch (IOException) { } }

    static bool Typed(Exception e) =>
        e is ArgumentException || e is InvalidOperationException || e is FormatException || e is MotionDataException;

    static string Line(string s) => ErrorText.OneLine(s);
}

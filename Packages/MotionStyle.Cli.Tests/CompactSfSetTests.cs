using System;
using System.Collections;
using System.IO;
using System.IO.Compression;
using System.Linq;
using System.Reflection;
using System.Text;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>
/// Compact SF sets (issue 14): a gait set written without the per-frame data its cycle form carries, matrices at float32
/// precision, is at most 400 KB for a 13.8 s, 64-DOF walk, applies as the full set does, and old full-size files load.
/// </summary>
public class CompactSfSetTests
{
    /// <summary>The issue's bound on a 13 s, 64-DOF walk's set, bytes (file and Unity asset alike).</summary>
    const int MaxCompactBytes = 400 * 1024;

    /// <summary>
    /// Largest difference allowed between a translation by the compact set and by the full set, in the output's units
    /// (degrees for rotation channels, cm for positions). The player tabulates posture + movement as float32 tables, so a
    /// compact set changes a table entry by at most about 1.5 float spacings of the sum (float32 rounding of posture and
    /// movement separately, then of their sum); at the largest values a walk's channels reach (~100 cm or degrees) a float
    /// spacing is 7.6e-6. Decoding and foot IK pass that on about one to one: measured 1e-5 on the shipped walks (BVH
    /// text at 6 decimals), so 1e-4 leaves a decade of margin and still refuses any real change (a frame of motion moves
    /// channels by 0.1 to several units).
    /// </summary>
    const double Tolerance = 1e-4;
    const int MaxFramesMovedByALock = 3;

    string _dir = "";

    [SetUp]
    public void SetUp() => Directory.CreateDirectory(_dir = Path.Combine(Path.GetTempPath(), "ms-compact-" + Guid.NewGuid().ToString("N")));

    [TearDown]
    public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

    static MotionClip Clip(string name) => BvhReader.ReadFile(Repo.SampleClip($"dataset-2_walk_{name}.bvh"));

    static string ShippedSet(string style) => Path.Combine(Repo.Root, "Samples~", "NpcWalkStyling", "Styles", $"walk_{style}.sfset");

    /// <summary>The feminine sample as shipped before compaction: a format-version-1 file of the previous writer.</summary>
    static string OldFullFileText() => GzipText("walk_feminine_v1.sfset.json.gz");

    /// <summary>
    /// The shipped feminine sample's extraction (the README's command, through <c>FeatureExtractor.Extract</c>) written
    /// whole by <c>SfSetWriter.Write</c> at 17 digits: the same set, residual included, before float32 compaction.
    /// </summary>
    static string FullFileText() => GzipText("walk_feminine_full.sfset.json.gz");

    static string GzipText(string name)
    {
        string path = Path.Combine(Repo.Root, "Tests", "Core", "Serialization", "Data", name);
        using var gz = new GZipStream(File.OpenRead(path), CompressionMode.Decompress);
        using var reader = new StreamReader(gz, Encoding.UTF8);
        return reader.ReadToEnd();
    }

    string[] ExtractArgs(string style, string output) => new[]
    {
        "extract", "--style", Repo.SampleClip($"dataset-2_walk_{style}_001.bvh"),
        "--neutral", Repo.SampleClip("dataset-2_walk_normal_001.bvh"), "--neutral", Repo.SampleClip("dataset-2_walk_normal_002.bvh"), "-o", output,
    };

    [Test]
    public void Extract_OfA13SecondWalk_IsUnder400KB_AndKeepSignalsWritesThePerFrameData()
    {
        string compact = Path.Combine(_dir, "elderly.sfset"), kept = Path.Combine(_dir, "elderly_kept.sfset");
        var (code, _, stderr) = CliRunner.Run(ExtractArgs("elderly", compact));
        Assert.AreEqual(0, code, stderr);
        (code, _, stderr) = CliRunner.Run(ExtractArgs("elderly", kept).Append("--keep-signals").ToArray());
        Assert.AreEqual(0, code, stderr);
        long compactBytes = new FileInfo(compact).Length, keptBytes = new FileInfo(kept).Length;
        TestContext.WriteLine($"13.8 s elderly walk, 64 DOFs: compact {compactBytes / 1024.0:F0} KB, --keep-signals {keptBytes / 1024.0:F0} KB");

        SecondaryFeatureSet small = SfSetJson.ReadFile(compact);
        Assert.AreEqual(64, small.DofCount);
        Assert.Greater(small.Source.FrameCount / small.Source.FrameRate, 13.0, "a walk of more than 13 s");
        Assert.LessOrEqual(compactBytes, MaxCompactBytes);
        Assert.AreEqual(2, small.Version);
        Assert.IsNotNull(small.Cycle);
        Assert.AreEqual(0, small.Timeline.Movement.Length + small.Timeline.Posture.Length + small.Neutral.WarpPath.Length + small.Neutral.Signals.Length);

        SecondaryFeatureSet full = SfSetJson.ReadFile(kept);
        Assert.AreEqual(1, full.Version, "with the per-frame data, version-1 readers read it");
        Assert.AreEqual(full.Source.FrameCount, full.Timeline.Movement.Length);
        Assert.AreEqual(full.Source.FrameCount, full.Timeline.Posture.Length);
        Assert.AreEqual(full.Source.FrameCount, full.Neutral.WarpPath.Length);
        Assert.AreEqual(full.Neutral.FrameCount, full.Neutral.Signals.Length);
        Assert.IsNotNull(full.Omega);
        Assert.Greater(keptBytes, 4 * compactBytes);
    }

    [TestCase("elderly")]
    [TestCase("feminine")]
    public void ShippedSampleSet_IsWhatExtractWritesToday(string style)
    {
        // The sample's README documents this command; a set shipped by an older extractor (before the movement residual,
        // say) would play differently from what a user re-extracting gets.
        string written = Path.Combine(_dir, style + ".sfset");
        var (code, _, stderr) = CliRunner.Run(ExtractArgs(style, written));
        Assert.AreEqual(0, code, stderr);
        SecondaryFeatureSet today = SfSetJson.ReadFile(written), shipped = SfSetJson.ReadFile(ShippedSet(style));
        Assert.IsNotNull(shipped.Residual, "the extractor keeps a movement residual for a walk");
        Assert.AreEqual(File.ReadAllText(written), File.ReadAllText(ShippedSet(style)),
            $"re-extract Samples~/NpcWalkStyling/Styles/walk_{style}.sfset with the README's command (residual {today.Residual != null})");
    }

    [Test]
    public void OldFullSizeFile_StillLoads_AndItsAssetAndCompactFormKeepEveryValueApplicationReads()
    {
        string text = OldFullFileText();
        SecondaryFeatureSet old = SfSetJson.Read(text, "walk_feminine_v1.sfset.json");
        Assert.AreEqual(1, old.Version);
        Assert.AreEqual(old.Source.FrameCount, old.Timeline.Movement.Length);
        Assert.AreEqual(old.Source.FrameCount, old.Neutral.WarpPath.Length);
        Assert.Greater(old.Neutral.Signals.Length, 1);
        Assert.AreEqual(text, SfSetWriter.Write(old), "a full write reproduces the old file byte for byte");
        var asset = Asset(old);
        Assert.IsTrue(asset.IsValid(out string message), message);

        SecondaryFeatureSet compact = SfSetJson.Read(SfSetWriter.Write(old, SfSetWriteOptions.Compact), "compact.sfset");
        Assert.AreEqual(old.Temporal.Ratio, compact.Temporal.Ratio, 0.0);
        Assert.AreEqual(old.Temporal.SpeedRatio!.Value, compact.Temporal.SpeedRatio!.Value, 0.0);
        for (int k = 0; k < old.Cycle!.Samples; k++)
            for (int d = 0; d < old.DofCount; d++)
                Assert.AreEqual((float)old.Cycle.Movement[k][d], (float)compact.Cycle!.Movement[k][d], 0f, "the float the player's table holds");
    }

    [TestCase(false, TestName = "CompactSet_AppliesAsTheFullSet_Offline")]
    [TestCase(true, TestName = "CompactSet_AppliesAsTheFullSet_Runtime")]
    public void CompactSet_AppliesAsTheFullSet(bool runtime)
    {
        // The shipped sample's extraction written whole (17 digits) against the shipped compact file.
        SecondaryFeatureSet full = SfSetJson.Read(FullFileText(), "walk_feminine_full.sfset.json");
        SecondaryFeatureSet compact = SfSetJson.ReadFile(ShippedSet("feminine"));
        Assert.AreEqual(0, compact.Timeline.Movement.Length, "the shipped sample is compact");
        Assert.AreEqual(full.Source.FrameCount, full.Timeline.Movement.Length, "the fixture holds the per-frame data");
        Assert.IsNotNull(compact.Residual, "the shipped sample carries the movement residual the extractor writes today");
        Assert.IsNotNull(full.Residual);
        foreach (string target in new[] { "normal_003", "normal_001" })
        {
            MotionClip clip = Clip(target);
            TranslationResult a = runtime ? StyleTranslator.ApplyRuntime(new[] { new WeightedFeatureSet(full, 1) }, clip, null, 30, 0.3, 7) : StyleTranslator.Apply(full, clip);
            TranslationResult b = runtime ? StyleTranslator.ApplyRuntime(new[] { new WeightedFeatureSet(compact, 1) }, clip, null, 30, 0.3, 7) : StyleTranslator.Apply(compact, clip);
            Assert.AreEqual(a.Clip.FrameCount, b.Clip.FrameCount, "same timing: the scalars keep double precision");
            double worst = 0;
            int framesApart = 0;
            for (int f = 0; f < a.Clip.FrameCount; f++)
            {
                double frameWorst = 0;
                for (int c = 0; c < a.Clip.ChannelCount; c++) frameWorst = Math.Max(frameWorst, Math.Abs(a.Clip[f, c] - b.Clip[f, c]));
                if (frameWorst > Tolerance) framesApart++;
                else worst = Math.Max(worst, frameWorst);
            }
            TestContext.WriteLine($"feminine on {target} ({(runtime ? "runtime, 30 fps, jitter 0.3" : "offline")}): max abs channel difference {worst:E2} on all but {framesApart} frame(s)");
            Assert.LessOrEqual(worst, Tolerance);
            // The foot plant locks where the neutral's contact weight, sampled between frames, crosses a threshold: the
            // float-rounded set can move a lock by a frame. Measured offline on normal_003: frames 257-258 (one leg, 0.42
            // degrees); everything else within 1e-5.
            Assert.LessOrEqual(framesApart, MaxFramesMovedByALock, "frames where a lock moved");
        }
    }

    [Test]
    public void CompactCotwSet_KeepsItsPerFrameData_AndAppliesAsTheFullSet()
    {
        // A set extracted for CoTW alignment (as every non-gait set is) keeps movement, posture, warp and neutral signals,
        // at float32 precision: the target's CoTW alignment to the stored neutral must not move.
        MotionClip[] neutrals = { Clip("normal_001"), Clip("normal_002") };
        SecondaryFeatureSet extracted = FeatureExtractor.Extract(Clip("elderly_001"), neutrals, new ExtractionOptions { Alignment = AlignmentMode.Cotw }).Set;
        SecondaryFeatureSet full = SfSetJson.Read(SfSetWriter.Write(extracted), "full.sfset");
        string text = SfSetWriter.Write(extracted, SfSetWriteOptions.Compact);
        SecondaryFeatureSet compact = SfSetJson.Read(text, "compact.sfset");
        Assert.AreEqual(1, compact.Version);
        Assert.AreEqual(compact.Source.FrameCount, compact.Timeline.Movement.Length);
        Assert.AreEqual(compact.Source.FrameCount, compact.Neutral.WarpPath.Length);
        Assert.AreEqual(compact.Neutral.FrameCount, compact.Neutral.Signals.Length);
        Assert.IsNotNull(compact.Omega, "J(omega) stays with sets that keep their per-frame data");
        TestContext.WriteLine($"CoTW set of the elderly walk: full {SfSetWriter.Write(full).Length / 1024.0:F0} KB, compact {text.Length / 1024.0:F0} KB");
        var options = new TranslationOptions { Alignment = AlignmentMode.Cotw };
        MotionClip target = Clip("normal_003");
        TranslationResult a = StyleTranslator.Apply(full, target, options), b = StyleTranslator.Apply(compact, target, options);
        Assert.AreEqual(AlignmentMode.Cotw, b.Alignment);
        Assert.AreEqual(a.Clip.FrameCount, b.Clip.FrameCount);
        double worst = 0;
        for (int f = 0; f < a.Clip.FrameCount; f++)
            for (int c = 0; c < a.Clip.ChannelCount; c++) worst = Math.Max(worst, Math.Abs(a.Clip[f, c] - b.Clip[f, c]));
        TestContext.WriteLine($"elderly (CoTW) on normal_003: max abs channel difference {worst:E2}");
        Assert.LessOrEqual(worst, Tolerance);
    }

    [Test]
    public void CompactGaitSet_AskedForCotw_SaysHowToGetTheSignals()
    {
        SecondaryFeatureSet compact = SfSetJson.ReadFile(ShippedSet("elderly"));
        var e = Assert.Throws<ArgumentException>(() => StyleTranslator.Apply(compact, Clip("normal_003"), new TranslationOptions { Alignment = AlignmentMode.Cotw }))!;
        StringAssert.Contains("--keep-signals", e.Message);
    }

    [Test]
    public void UnityAsset_OfTheCompactSet_IsUnder400KB()
    {
        // Without an Editor the asset's serialised size is estimated from its serialised fields (Unity's binary form:
        // 8 bytes a double, 4 an int, array lengths and string bytes); the asset stores the set's arrays as double[].
        SecondaryFeatureSet extracted = FeatureExtractor.Extract(Clip("elderly_001"), new[] { Clip("normal_001"), Clip("normal_002") }).Set;
        long compact = SerializedBytes(Asset(SfSetJson.ReadFile(ShippedSet("elderly"))));
        long full = SerializedBytes(Asset(extracted));
        TestContext.WriteLine($"StyleFeatureSet of the 13.8 s elderly walk, estimated binary size: compact {compact / 1024.0:F0} KB, full {full / 1024.0:F0} KB");
        Assert.LessOrEqual(compact, MaxCompactBytes);
        Assert.Greater(full, 4 * compact, "the full-size asset holds the per-frame arrays");
    }

    // The compile-only Unity stand-in has no CreateInstance; the asset's conversion is plain C# (as in StyleFeatureSetRoundTripTests).
    static StyleFeatureSet Asset(SecondaryFeatureSet set)
    {
        var asset = new StyleFeatureSet();
        asset.CopyFrom(set);
        return asset;
    }

    /// <summary>Bytes of the [SerializeField] fields of <paramref name="o"/>, recursively, as Unity's binary serialisation stores them.</summary>
    static long SerializedBytes(object o)
    {
        long bytes = 0;
        for (Type? t = o.GetType(); t != null && t != typeof(object); t = t.BaseType)
            foreach (FieldInfo f in t.GetFields(BindingFlags.Instance | BindingFlags.NonPublic | BindingFlags.Public | BindingFlags.DeclaredOnly))
            {
                if (f.GetCustomAttribute<UnityEngine.SerializeField>() == null && !f.IsPublic) continue;
                bytes += ValueBytes(f.GetValue(o));
            }
        return bytes;
    }

    static long ValueBytes(object? v) => v switch
    {
        null => 4,
        double => 8,
        int or float or bool => 4,
        string s => 4 + Align4(Encoding.UTF8.GetByteCount(s)),
        double[] a => 4 + 8L * a.Length,
        int[] a => 4 + 4L * a.Length,
        bool[] a => 4 + Align4(a.Length),
        IEnumerable e => 4 + e.Cast<object?>().Sum(ValueBytes),
        _ => SerializedBytes(v),
    };

    static long Align4(long n) => (n + 3) / 4 * 4;
}

using System;
using System.CommandLine;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Options;
using MotionStyle.Cli.Commands;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests;

/// <summary>
/// One option surface for extraction (<see cref="ExtractionChoices"/>): the CLI's <c>extract</c>/<c>batch</c>, the Unity
/// batch (<c>-executeMethod</c>, <see cref="BatchArguments"/>) and the extractor window (<see cref="ExtractorSettings"/>,
/// whose advanced foldout writes the same words) reach all 15 options (the 14 of the review and --omega-tolerance) and build the same options from the same words.
/// Before, the Unity window and batch reached 5 of the 14 (rate, omega grid and mode, alignment, a fixed CoTW).
/// </summary>
public class OptionSurfaceTests
{
    // Every option away from its default.
    static readonly (string Key, string Word)[] NonDefault =
    {
        ("dof-mode", "euler"), ("omega-mode", "sequence"), ("cue-fit", "interpolating"), ("alignment", "cotw"), ("fps", "30"),
        ("omega-grid", "1:0.5:10"), ("omega-tolerance", "0.005"), ("cotw-segment", "20"), ("cotw-slack", "4"), ("cotw-slack-mode", "cumulative"),
        ("neutral-search", "exhaustive"), ("temporal", "length"), ("residual", "off"), ("weight", "Hips=3,Head=0.5"), ("keep-signals", "true"),
    };

    static string Describe(ExtractionOptions o) => string.Join(" ", o.RotationMode, o.OmegaMode, o.CueFit, o.Alignment, o.AnalysisFrameRate,
        o.OmegaMinHz, o.OmegaStepHz, o.OmegaMaxHz, o.OmegaTolerance, o.Cotw.SegmentLengthFrames, o.Cotw.SlackFrames, o.Cotw.SlackMode, o.NeutralSearch, o.Temporal,
        o.MovementResidual, o.ResidualCutoffHarmonics, o.WeightOfJoint?.Invoke("Hips"), o.WeightOfJoint?.Invoke("Head"), o.WeightOfJoint?.Invoke("UpperLeg_L"));

    [Test]
    public void TheSurface_HasTheFifteenOptions_OfExtract() =>
        Assert.AreEqual(15, ExtractionChoices.All.Count);

    [Test]
    public void Cli_UnityBatch_AndWindowSettings_BuildTheSameOptions_FromTheSameWords()
    {
        Assert.AreEqual(NonDefault.Length, ExtractionChoices.All.Count, "every option is exercised");
        // The CLI, as extract parses its command line.
        var shared = new ExtractCommand.Shared();
        var command = new RootCommand();
        foreach (Option o in shared.All) command.Options.Add(o);
        string[] cliArgs = NonDefault.SelectMany(x => x.Key == "keep-signals" ? new[] { "--keep-signals" }
            : x.Key == "weight" ? x.Word.Split(',').SelectMany(w => new[] { "--weight", w }) : new[] { "--" + x.Key, x.Word }).ToArray();
        ParseResult parsed = command.Parse(cliArgs);
        Assert.AreEqual(0, parsed.Errors.Count, string.Join("; ", parsed.Errors.Select(e => e.Message)));
        ExtractionOptions cli = shared.Build(parsed);
        Assert.IsTrue(shared.WriteOptions(parsed).KeepSignals);
        // The Unity batch (-executeMethod's command line).
        string[] batchArgs = new[] { "-styleFolder", "Assets/S", "-neutralFolder", "Assets/N", "-outputFolder", "Assets/O" }
            .Concat(NonDefault.SelectMany(x => x.Key == "keep-signals" ? new[] { ExtractionChoices.Find(x.Key)!.BatchName }
                : new[] { ExtractionChoices.Find(x.Key)!.BatchName, x.Word })).ToArray();
        ExtractorSettings batch = BatchArguments.Parse(batchArgs).Settings;
        // The window: its fields write the typed properties, its advanced foldout the words.
        var window = new ExtractorSettings();
        foreach (var (key, word) in NonDefault) window.Choices[key] = word;

        Assert.AreEqual(Describe(cli), Describe(batch.ToExtractionOptions()), "Unity batch = CLI");
        Assert.AreEqual(Describe(cli), Describe(window.ToExtractionOptions()), "window = CLI");
        Assert.IsTrue(batch.Choices.KeepSignals && window.Choices.KeepSignals);
        // And the words really moved the options off their defaults (LogMap PerDof LeastSquares Auto 60 0.5 0.25 15 ...).
        StringAssert.StartsWith("Euler Sequence Interpolating Cotw 30 1 0.5 10 0.005 20 4 Cumulative Exhaustive Length False", Describe(cli));
    }

    [Test]
    public void WindowTypedFields_AreTheSameWords()
    {
        var s = new ExtractorSettings { AnalysisRateHz = 30, OmegaMinHz = 1, OmegaMaxHz = 10, CotwSegmentFrames = 20, CotwSlackFrames = 4 };
        Assert.AreEqual("30", s.Choices["fps"]);
        Assert.AreEqual("1:0.25:10", s.Choices["omega-grid"]);
        Assert.AreEqual(Describe(new ExtractionChoices { ["fps"] = "30", ["omega-grid"] = "1:0.25:10", ["cotw-segment"] = "20", ["cotw-slack"] = "4" }.ToOptions()),
            Describe(s.ToExtractionOptions()));
        Assert.AreEqual(Describe(new ExtractionOptions()), Describe(new ExtractorSettings().ToExtractionOptions()), "no defaults of its own");
    }

    [Test]
    public void ABadWord_InTheUnityBatch_NamesItsBatchOption()
    {
        var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(new[]
            { "-styleFolder", "Assets/S", "-neutralFolder", "Assets/N", "-outputFolder", "Assets/O", "-cueFit", "wiggly" }));
        StringAssert.Contains("-cueFit", e!.Message);
        StringAssert.Contains("wiggly", e.Message);
    }
}

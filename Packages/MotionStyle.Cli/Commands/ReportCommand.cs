using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Translation;
using MotionStyle.Cli.Report;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Evaluation;

namespace MotionStyle.Cli.Commands;

/// <summary>What <see cref="ReportCommand.Run"/> builds the report from: a corpus, or one style applied to one target.</summary>
public sealed class ReportRequest
{
    /// <summary>Folder to write index.html, figures/ and (corpus mode) results.json and results.md to.</summary>
    public string OutputDir { get; set; } = "";
    /// <summary>Corpus mode: evaluate this folder.</summary>
    public string? Corpus { get; set; }
    /// <summary>Corpus mode: the styles (null: all).</summary>
    public IReadOnlyList<string>? Styles { get; set; }
    /// <summary>Corpus mode: pair limit per style.</summary>
    public int? MaxPairs { get; set; }
    /// <summary>Corpus mode: pairs at once.</summary>
    public int Parallel { get; set; } = Math.Max(1, Environment.ProcessorCount);
    /// <summary>Single mode: the stylistic clip.</summary>
    public string? Style { get; set; }
    /// <summary>Single mode: the neutral library.</summary>
    public IReadOnlyList<string> Neutrals { get; set; } = Array.Empty<string>();
    /// <summary>Single mode: the neutral clip to style.</summary>
    public string? Target { get; set; }
    /// <summary>Single mode, optional: the real styled take of the target, to compare with.</summary>
    public string? Real { get; set; }
    /// <summary>DOFs for the figures (empty: chosen automatically).</summary>
    public IReadOnlyList<string> Dofs { get; set; } = Array.Empty<string>();
    /// <summary>Progress lines, or null.</summary>
    public TextWriter? Log { get; set; }
}

/// <summary>
/// <c>motionstyle report -o DIR (--corpus DIR [--styles a,b] [--max-pairs N] | --style S.bvh --neutral N.bvh ... --target T.bvh [--real R.bvh])</c>:
/// a self-contained HTML report with a skeleton player, the evaluation tables and the figures.
/// </summary>
public static class ReportCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var output = new Option<string>("--output", "-o") { Description = "Folder for index.html, figures/ and the results.", Required = true };
        var corpus = new Option<string?>("--corpus") { Description = "Evaluate this corpus and show one pair per style." };
        var styles = new Option<string?>("--styles") { Description = "Corpus mode: comma-separated styles (default: all)." };
        var maxPairs = new Option<int?>("--max-pairs") { Description = "Corpus mode: at most N pairs per style." };
        var parallel = new Option<int>("--parallel") { Description = "Corpus mode: pairs evaluated at once.", DefaultValueFactory = _ => Math.Max(1, Environment.ProcessorCount) };
        var style = new Option<string?>("--style") { Description = "Single mode: the stylistic BVH clip." };
        var neutral = new Option<string[]>("--neutral") { Description = "Single mode: neutral BVH clips (repeatable).", AllowMultipleArgumentsPerToken = true };
        var target = new Option<string?>("--target") { Description = "Single mode: the neutral clip to style." };
        var real = new Option<string?>("--real") { Description = "Single mode, optional: the real styled take to compare with." };
        var dofs = new Option<string[]>("--dof") { Description = "DOFs for the figures (repeatable; default: the three with the largest posture offset).", AllowMultipleArgumentsPerToken = true };
        var command = new Command("report", "Write a self-contained HTML report: skeletons played side by side (neutral, translated, real), evaluation tables and figures.")
        {
            output, corpus, styles, maxPairs, parallel, style, neutral, target, real, dofs,
        };
        command.SetAction(r => CliErrors.Run(() =>
        {
            string path = Run(new ReportRequest
            {
                OutputDir = r.GetValue(output)!,
                Corpus = r.GetValue(corpus),
                Styles = r.GetValue(styles)?.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries),
                MaxPairs = r.GetValue(maxPairs),
                Parallel = r.GetValue(parallel),
                Style = r.GetValue(style),
                Neutrals = r.GetValue(neutral) ?? Array.Empty<string>(),
                Target = r.GetValue(target),
                Real = r.GetValue(real),
                Dofs = r.GetValue(dofs) ?? Array.Empty<string>(),
                Log = Console.Error,
            });
            Console.WriteLine(path);
            return 0;
        }));
        return command;
    }

    /// <summary>Writes the report; returns the path of index.html.</summary>
    /// <exception cref="ArgumentException">Neither or both modes are given, or a mode lacks an input.</exception>
    public static string Run(ReportRequest request)
    {
        if (string.IsNullOrWhiteSpace(request.OutputDir)) throw new ArgumentException("An output folder is required.");
        bool corpusMode = request.Corpus != null, singleMode = request.Style != null || request.Target != null;
        if (corpusMode == singleMode) throw new ArgumentException("Give either --corpus DIR or --style S.bvh --neutral N.bvh --target T.bvh.");
        Directory.CreateDirectory(request.OutputDir);
        string figuresDir = Path.Combine(request.OutputDir, "figures");
        return corpusMode ? CorpusReport(request, figuresDir) : SingleReport(request, figuresDir);
    }

    static string CorpusReport(ReportRequest request, string figuresDir)
    {
        var options = new CorpusEvaluationOptions
        {
            Styles = request.Styles,
            MaxPairsPerStyle = request.MaxPairs,
            MaxDegreeOfParallelism = request.Parallel,
            KeepClips = true,
        };
        if (request.Log != null)
        {
            var gate = new object();
            options.Progress = line => { lock (gate) request.Log.WriteLine(line); };
        }
        EvaluationResults results = CorpusEvaluation.Run(request.Corpus!, options);
        AtomicFile.WriteAllText(Path.Combine(request.OutputDir, "results.json"), JsonWriter.Write(EvaluationReport.ToJson(results), true));
        string markdown = EvaluationReport.ToMarkdown(results);
        AtomicFile.WriteAllText(Path.Combine(request.OutputDir, "results.md"), markdown);

        var scenes = new List<PlayerScene>();
        foreach (string style in results.Styles)
        {
            PairEvaluation? p = results.Pairs.FirstOrDefault(x => x.Style == style && x.Clips != null);
            if (p == null) continue;
            PairClips c = p.Clips!;
            scenes.Add(new PlayerScene($"{style}: {Short(p.Source)} applied to {Short(p.TargetNeutral)}, against {Short(p.Target)}", new[]
            {
                new PlayerClip("neutral (input)", c.Neutral, null),
                new PlayerClip($"translated ({p.Method.ErrorCm:F1} cm)", c.Translated, c.TranslatedContacts),
                new PlayerClip($"additive layer ({p.Additive.ErrorCm:F1} cm)", c.Additive, null),
                new PlayerClip("real styled take", c.Real, null),
            }));
        }
        if (scenes.Count == 0) throw new ArgumentException("The corpus gave no pair to show.");

        // Figures from the pair where translation helped most against the neutral.
        PairEvaluation best = results.Pairs.Where(x => x.Clips != null)
            .OrderByDescending(x => x.Neutral.ErrorCm - x.Method.ErrorCm).ThenBy(x => x.Source, StringComparer.Ordinal).First();
        var figures = FeatureFigures(best.Clips!.Extraction, request.Dofs, figuresDir);
        if (results.Temporal.Count > 0)
        {
            Figures.Save(Figures.Temporal(results.Temporal), Path.Combine(figuresDir, "temporal"), true, true);
            figures.Add(new ReportFigure("Temporal ratio per style, Eq. 14 (lengths) beside the gait-cycle ratio (the paper's Fig. 5 / Table 2).", Path.Combine(figuresDir, "temporal.png")));
        }
        string intro = $"Style translation on {results.Corpus}: for each style, the style of one take is extracted against the neutral library and applied to another take's neutral, " +
                       "then compared with that take's real styled performance. The player shows the first pair of each style.";
        return Write(request.OutputDir, "Motion Style report: " + results.Corpus, intro, scenes, markdown, figures, Credits(scenes));
    }

    static string SingleReport(ReportRequest request, string figuresDir)
    {
        if (request.Style == null || request.Target == null || request.Neutrals.Count == 0)
            throw new ArgumentException("Single mode needs --style, at least one --neutral and --target.");
        MotionClip style = BvhReader.ReadFile(request.Style);
        var neutrals = request.Neutrals.Select(BvhReader.ReadFile).ToList();
        MotionClip target = BvhReader.ReadFile(request.Target);
        MotionClip? real = request.Real != null ? BvhReader.ReadFile(request.Real) : null;
        ExtractionResult extraction = FeatureExtractor.Extract(style, neutrals);
        TranslationResult translation = StyleTranslator.Apply(extraction.Set, target);
        MotionClip chosen = neutrals.First(n => n.Name == extraction.Set.Neutral.Name);
        MotionClip additive = AdditiveLayer.Apply(style, chosen, target);

        var md = new StringBuilder();
        var ci = CultureInfo.InvariantCulture;
        md.Append("## Extraction and translation\n\n| quantity | value |\n| --- | ---: |\n");
        md.Append($"| style clip | {style.Name} |\n| chosen neutral | {extraction.Set.Neutral.Name} |\n");
        foreach (NeutralScore s in extraction.Set.Neutral.Similarity) md.Append(string.Format(ci, "| G after CoTW, {0} | {1:F3} |\n", s.Neutral, s.Score));
        md.Append(string.Format(ci, "| temporal ratio, length (Eq. 14) | {0:F3} |\n", extraction.Set.Temporal.LengthRatio));
        md.Append(extraction.Set.Temporal.CycleRatio.HasValue ? string.Format(ci, "| temporal ratio, cycle | {0:F3} |\n", extraction.Set.Temporal.CycleRatio.Value) : "| temporal ratio, cycle | n/a |\n");
        md.Append($"| alignment | {OptionChoices.Word(translation.Alignment)} |\n");
        md.Append(string.Format(ci, "| target | {0} ({1:F2} s) |\n| translated | {2} frames ({3:F2} s, ×{4:F3}) |\n", target.Name, target.DurationSeconds, translation.Clip.FrameCount, translation.Clip.DurationSeconds, translation.TimeScale));
        if (translation.SkateBefore != null)
            md.Append(string.Format(ci, "| foot slide before correction | {0:F3} cm/frame |\n| foot slide after correction | {1:F3} cm/frame |\n",
                translation.SkateBefore.Overall.MeanSlideCmPerFrame, (translation.SkateAfter ?? translation.SkateBefore).Overall.MeanSlideCmPerFrame));
        md.Append(string.Format(ci, "| extraction time | {0:F0} ms |\n", extraction.ElapsedMs));
        if (real != null)
        {
            md.Append("\n## Against the real styled take\n\nMean body-frame position error of the hips and every joint below them, after CoTW alignment of the real take onto each output.\n\n");
            md.Append("| output | error cm | G | duration s |\n| --- | ---: | ---: | ---: |\n");
            foreach ((string label, MotionClip clip) in new[] { ("translated", translation.Clip), ("neutral unchanged", target), ("additive layer", additive) })
            {
                BodyFrameErrorResult e = BodyFrameError.Measure(clip, real);
                md.Append(string.Format(ci, "| {0} | {1:F2} | {2:F3} | {3:F2} |\n", label, e.MeanCm, e.Similarity, clip.DurationSeconds));
            }
            md.Append(string.Format(ci, "| real take {0} | | | {1:F2} |\n", real.Name, real.DurationSeconds));
        }

        var clips = new List<PlayerClip>
        {
            new("neutral (input)", target, null),
            new("translated", translation.Clip, translation.Contacts),
            new("additive layer", additive, null),
        };
        if (real != null) clips.Add(new PlayerClip("real styled take", real, null));
        var scenes = new List<PlayerScene> { new($"{Short(style.Name)} applied to {Short(target.Name)}", clips) };
        var figures = FeatureFigures(extraction, request.Dofs, figuresDir);
        string intro = $"The style of {style.Name} extracted against {neutrals.Count} neutral clip(s) and applied to {target.Name}.";
        return Write(request.OutputDir, "Motion Style report: " + Short(style.Name), intro, scenes, md.ToString(), figures, Credits(scenes));
    }

    static List<ReportFigure> FeatureFigures(ExtractionResult extraction, IReadOnlyList<string> dofs, string dir)
    {
        string[] chosen = dofs.Count > 0 ? dofs.ToArray() : Figures.DefaultDofs(extraction);
        PlotCommand.FeatureFigures(extraction, chosen, dir, png: true, svg: true);
        string of = $"{extraction.Set.Source.StyleClip} against {extraction.Set.Neutral.Name}";
        var figures = new List<ReportFigure>
        {
            new($"J(ω) per DOF and J_seq with their maxima: the cue rate that makes the approximation most like the aligned neutral ({of}; the paper's Fig. 2).", Path.Combine(dir, "jomega.png")),
        };
        foreach (string dof in chosen)
        {
            figures.Add(new ReportFigure($"{dof}: signal, cue-spline approximation, aligned neutral and movement feature ({of}; Fig. 3).", Path.Combine(dir, "signal_" + Figures.Slug(dof) + ".png")));
            figures.Add(new ReportFigure($"{dof}: posture feature per segment and smoothed ({of}; Fig. 4).", Path.Combine(dir, "posture_" + Figures.Slug(dof) + ".png")));
        }
        return figures;
    }

    static string Write(string dir, string title, string intro, List<PlayerScene> scenes, string markdown, List<ReportFigure> figures, List<string> credits)
    {
        string html = ReportHtml.Page(title, intro, ReportScenes.ToJson(scenes), markdown, figures, credits);
        string path = Path.Combine(dir, "index.html");
        AtomicFile.WriteAllText(path, html);
        return Path.GetFullPath(path);
    }

    static List<string> Credits(List<PlayerScene> scenes)
    {
        var credits = new List<string> { "Made by motionstyle report: a self-contained page, no network access needed." };
        if (scenes.SelectMany(s => s.Clips).Any(c => c.Clip.Name.StartsWith("dataset-", StringComparison.Ordinal)))
            credits.Add("Motion data: Bandai Namco Research Motion Dataset (Kobayashi, Liao, Inoue, Yojima, Takahashi, \"Motion Capture Dataset for Practical Use of AI-based Motion Editing and Stylization\", arXiv:2306.08861, 2023), CC BY-NC 4.0.");
        return credits;
    }

    static string Short(string name) => name.StartsWith("dataset-", StringComparison.Ordinal) && name.IndexOf('_') > 0 ? name[(name.IndexOf('_') + 1)..] : name;
}

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Options;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Evaluation;
using ScottPlot;

namespace MotionStyle.Cli.Report;

/// <summary>The paper's figures, drawn with ScottPlot: J(omega) (Fig. 2), a DOF's decomposition (Fig. 3), posture (Fig. 4), temporal ratios (Fig. 5 / Table 2).</summary>
public static class Figures
{
    /// <summary>Default figure size, pixels.</summary>
    public const int Width = 900, Height = 480;

    /// <summary>Seconds of signal the time-series figures show at most (a whole 15 s walk is hard to read).</summary>
    public const double WindowSeconds = 6;

    static readonly Color[] Palette =
    {
        Color.FromHex("#1f77b4"), Color.FromHex("#d62728"), Color.FromHex("#2ca02c"), Color.FromHex("#9467bd"),
        Color.FromHex("#ff7f0e"), Color.FromHex("#8c564b"), Color.FromHex("#17becf"),
    };

    /// <summary>The unit of a DOF's values: cm for positions and heights, degrees for rotations.</summary>
    public static string Unit(string dof) =>
        dof.EndsWith(".height", StringComparison.Ordinal) || dof.EndsWith("position", StringComparison.Ordinal) ? "cm" : "deg";

    /// <summary>
    /// DOFs to plot when none are named: the <paramref name="count"/> weighted rotation DOFs with the largest average
    /// posture offset (Eq. 11) against the neutral, i.e. where the style shows most; ties by name, deterministic.
    /// </summary>
    public static string[] DefaultDofs(ExtractionResult result, int count = 3)
    {
        DofMatrix y = result.Style;
        double[] posture = result.Set.Timeline.PostureAverage;
        return Enumerable.Range(0, y.DofCount)
            .Where(d => y.Weights[d] > 0 && Unit(y.Names[d]) == "deg")
            .Select(d => (name: y.Names[d], size: Math.Abs(posture[d])))
            .OrderByDescending(x => x.size).ThenBy(x => x.name, StringComparer.Ordinal)
            .Take(count).Select(x => x.name).ToArray();
    }

    static int IndexOf(ExtractionResult result, string dof)
    {
        int d = result.Style.IndexOf(dof);
        if (d < 0)
            throw new ArgumentException($"DOF '{dof}' is not among the clip's ({string.Join(", ", result.Style.Names.Take(8))}, ...).");
        return d;
    }

    /// <summary>Fig. 2: J(omega) of each DOF and J_seq, with each curve's maximum marked.</summary>
    public static Plot JOmega(ExtractionResult result, IReadOnlyList<string> dofs)
    {
        OmegaCurves curves = result.Set.Omega ?? throw new ArgumentException("The extraction holds no J(omega) curves.");
        var plt = new Plot();
        double[] x = curves.OmegaHz;
        for (int i = 0; i < dofs.Count; i++)
        {
            int d = IndexOf(result, dofs[i]);
            AddCurveWithMaximum(plt, x, curves.J[d], $"J {dofs[i]}", Palette[i % Palette.Length], 2);
        }
        if (curves.JSeq.Length == x.Length) AddCurveWithMaximum(plt, x, curves.JSeq, "J_seq (weighted, all DOFs)", Colors.Black, 3f);
        plt.Title($"J(ω) of {result.Set.Source.StyleClip} against {result.Set.Neutral.Name}");
        plt.XLabel("cue rate ω (Hz)");
        plt.YLabel("J = ρ(Y_approx, Ñ) (correlation, unitless)");
        plt.ShowLegend(Alignment.LowerRight);
        return plt;
    }

    static void AddCurveWithMaximum(Plot plt, double[] x, double[] y, string label, Color color, float width)
    {
        var line = plt.Add.ScatterLine(x, y, color);
        line.LineWidth = width;
        int best = 0;
        for (int k = 1; k < y.Length; k++) if (y[k] > y[best]) best = k;
        line.LegendText = $"{label}: max at ω = {x[best]:0.##} Hz";
        var marker = plt.Add.Marker(x[best], y[best], MarkerShape.FilledCircle, 9, color);
        marker.LegendText = "";
    }

    /// <summary>Fig. 3: a DOF's signal Y, its cue-spline approximation, the warped neutral and the movement feature Y - Y_approx.</summary>
    public static Plot Decomposition(ExtractionResult result, string dof)
    {
        int d = IndexOf(result, dof);
        double rate = result.Style.FrameRate;
        int n = Window(result.Style.FrameCount, rate);
        double[] t = Time(n, rate);
        double[] y = result.Style.Signals[d][..n], approx = result.Approximation.Signals[d][..n], neutral = result.WarpedNeutral.Signals[d][..n];
        double[] movement = y.Zip(approx, (a, b) => a - b).ToArray();
        double omega = result.Set.Dofs[d].Omega;
        var plt = new Plot();
        Line(plt, t, y, "Y: style signal", Palette[0], 1.5f);
        Line(plt, t, approx, $"Y_approx: cue spline at ω = {omega:0.##} Hz", Palette[1], 2f);
        Line(plt, t, neutral, $"Ñ: neutral {result.Set.Neutral.Name} aligned ({OptionChoices.Word(result.Alignment)})", Palette[2], 1.5f);
        Line(plt, t, movement, "movement feature Y − Y_approx", Palette[3], 1.5f);
        string unit = Unit(dof);
        plt.Title($"{dof} of {result.Set.Source.StyleClip}{Shown(n, result.Style.FrameCount, rate)}");
        plt.XLabel("time (s)");
        plt.YLabel($"{dof} ({unit})");
        plt.ShowLegend(Edge.Bottom);
        return plt;
    }

    /// <summary>Fig. 4: the posture feature of a DOF, per segment between cues (Eq. 12) and smoothed (Eq. 13).</summary>
    public static Plot Posture(ExtractionResult result, string dof)
    {
        int d = IndexOf(result, dof);
        double rate = result.Style.FrameRate;
        int n = Window(result.PostureSegments[d].Length, rate);
        double[] segments = result.PostureSegments[d][..n];
        double[] t = Time(n, rate);
        double[] smooth = result.Set.Timeline.Posture.Take(n).Select(row => row[d]).ToArray();
        var plt = new Plot();
        var step = plt.Add.ScatterLine(t, segments, Palette[4]);
        step.ConnectStyle = ConnectStyle.StepHorizontal;
        step.LineWidth = 1.5f;
        step.LegendText = "posture per segment (Eq. 12)";
        Line(plt, Time(smooth.Length, rate), smooth, $"smoothed, r = {result.Set.Settings.PostureSmoothing:0.###} (Eq. 13)", Palette[0], 2.5f);
        plt.Add.HorizontalLine(result.Set.Timeline.PostureAverage[d], 1, Colors.Gray).LegendText = $"average {result.Set.Timeline.PostureAverage[d]:0.##} (Eq. 11)";
        string unit = Unit(dof);
        plt.Title($"Posture feature of {dof}: {result.Set.Source.StyleClip}{Shown(n, result.PostureSegments[d].Length, rate)}");
        plt.XLabel("time (s)");
        plt.YLabel($"posture offset, style − neutral ({unit})");
        plt.ShowLegend(Edge.Bottom);
        return plt;
    }

    /// <summary>Fig. 5 / Table 2: mean temporal ratio per style, Eq. 14 (lengths) beside the cycle-based ratio, with standard deviations.</summary>
    public static Plot Temporal(IReadOnlyList<TemporalRow> rows)
    {
        var plt = new Plot();
        var bars = new List<Bar>();
        var ticks = new List<Tick>();
        for (int i = 0; i < rows.Count; i++)
        {
            TemporalRow r = rows[i];
            bars.Add(new Bar { Position = 3 * i, Value = r.LengthMean, Error = r.LengthSd, FillColor = Palette[0] });
            if (!double.IsNaN(r.CycleMean)) bars.Add(new Bar { Position = 3 * i + 1, Value = r.CycleMean, Error = r.CycleSd, FillColor = Palette[4] });
            ticks.Add(new Tick(3 * i + 0.5, r.Style));
        }
        plt.Add.Bars(bars);
        plt.Axes.Bottom.TickGenerator = new ScottPlot.TickGenerators.NumericManual(ticks.ToArray());
        plt.Add.HorizontalLine(1, 1, Colors.Gray);
        plt.Legend.ManualItems.Add(new LegendItem { LabelText = "length ratio m_Y / m_N (Eq. 14)", FillColor = Palette[0] });
        plt.Legend.ManualItems.Add(new LegendItem { LabelText = "cycle ratio (gait period, style / neutral)", FillColor = Palette[4] });
        plt.ShowLegend(Alignment.UpperRight);
        plt.Axes.Margins(bottom: 0);
        plt.Title("Temporal ratio per style (mean ± sd over takes)");
        plt.XLabel("style");
        plt.YLabel("ratio, style / neutral (unitless; > 1 slower)");
        return plt;
    }

    static void Line(Plot plt, double[] x, double[] y, string label, Color color, float width)
    {
        var line = plt.Add.ScatterLine(x, y, color);
        line.LineWidth = width;
        line.LegendText = label;
    }

    static int Window(int frames, double rate) => Math.Min(frames, (int)Math.Round(WindowSeconds * rate) + 1);

    static string Shown(int shown, int frames, double rate) => shown < frames ? $" (first {WindowSeconds:0} s of {(frames - 1) / rate:0.#})" : "";

    static double[] Time(int frames, double rate)
    {
        var t = new double[frames];
        for (int i = 0; i < frames; i++) t[i] = i / rate;
        return t;
    }

    /// <summary>File-name-safe form of a DOF name.</summary>
    public static string Slug(string s) => new string(s.Select(c => char.IsLetterOrDigit(c) || c == '-' ? c : '_').ToArray());

    /// <summary>Saves <paramref name="plt"/> as <c>{basePath}.png</c> and/or <c>.svg</c>; returns the paths written.</summary>
    public static List<string> Save(Plot plt, string basePath, bool png, bool svg, int width = Width, int height = Height)
    {
        string? folder = Path.GetDirectoryName(Path.GetFullPath(basePath));
        if (!string.IsNullOrEmpty(folder)) Directory.CreateDirectory(folder);
        var written = new List<string>();
        if (png) { plt.SavePng(basePath + ".png", width, height); written.Add(basePath + ".png"); }
        if (svg) { plt.SaveSvg(basePath + ".svg", width, height); written.Add(basePath + ".svg"); }
        return written;
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using MotionStyle.Authoring.Options;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Reports
{
    /// <summary>How serious a validation message is (maps onto the editor's info, warning and error boxes).</summary>
    public enum Severity
    {
        /// <summary>Worth knowing.</summary>
        Info,
        /// <summary>Usable, but probably not what was meant.</summary>
        Warning,
        /// <summary>The set cannot be applied as it is.</summary>
        Error,
    }

    /// <summary>One finding about an SF set.</summary>
    public readonly struct ValidationMessage
    {
        /// <summary>Creates a message.</summary>
        public ValidationMessage(Severity severity, string text) { Severity = severity; Text = text; }
        /// <summary>How serious.</summary>
        public Severity Severity { get; }
        /// <summary>What is wrong, and where.</summary>
        public string Text { get; }
        /// <inheritdoc/>
        public override string ToString() => Severity + ": " + Text;
    }

    /// <summary>Human-readable summary and validation of an SF set, for the inspector, the window and the batch log.</summary>
    public static class SfSetReport
    {
        /// <summary>Best similarity below which the neutral match is reported as weak.</summary>
        public const double WeakScore = 0.5;
        /// <summary>Temporal ratios outside [1 / this, this] are reported as unusual.</summary>
        public const double UnusualTemporal = 3;

        /// <summary>Summary lines: source, neutral and score, temporal, DOFs and frames, omega range, cycle form.</summary>
        public static List<string> Summarize(SecondaryFeatureSet set)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            var c = CultureInfo.InvariantCulture;
            var lines = new List<string>();
            lines.Add("Style clip: " + (set.Source.StyleClip.Length > 0 ? set.Source.StyleClip : "(unnamed)"));
            NeutralScore? chosen = ScoreOf(set, set.Neutral.Name);
            lines.Add("Neutral: " + (set.Neutral.Name.Length > 0 ? set.Neutral.Name : "(none)")
                      + (chosen != null ? string.Format(c, " (G = {0:0.000}, best of {1})", chosen.Score, set.Neutral.Similarity.Length) : ""));
            lines.Add(string.Format(c, "Temporal: {0:0.000} ({1}; length ratio {2:0.000}{3})", set.Temporal.Ratio, OptionChoices.Word(set.Temporal.RatioSource), set.Temporal.LengthRatio,
                set.Temporal.CycleRatio.HasValue ? string.Format(c, ", cycle ratio {0:0.000}", set.Temporal.CycleRatio.Value) : ""));
            double seconds = set.Source.FrameRate > 0 && set.Source.FrameCount > 1 ? (set.Source.FrameCount - 1) / set.Source.FrameRate : 0;
            lines.Add(string.Format(c, "{0} DOFs, {1} frames at {2:0.##} Hz ({3:0.00} s)", set.DofCount, set.Source.FrameCount, set.Source.FrameRate, seconds));
            if (set.DofCount > 0)
            {
                double min = double.MaxValue, max = double.MinValue;
                foreach (DofFeature d in set.Dofs) { min = Math.Min(min, d.Omega); max = Math.Max(max, d.Omega); }
                lines.Add(min == max ? string.Format(c, "Omega: {0:0.##} Hz ({1})", min, OptionChoices.Word(set.Settings.OmegaMode))
                                     : string.Format(c, "Omega: {0:0.##} .. {1:0.##} Hz ({2})", min, max, OptionChoices.Word(set.Settings.OmegaMode)));
            }
            lines.Add(set.Cycle != null
                ? string.Format(c, "Cycle form: {0} phase samples over {1:0.#} cycles (style period {2:0.000} s)", set.Cycle.Samples, set.Cycle.Cycles, set.Cycle.StylePeriodSeconds)
                : "No cycle form: applied by CoTW alignment to the set's neutral");
            lines.Add("Alignment: " + OptionChoices.Word(set.Settings.Alignment));
            return lines;
        }

        /// <summary>Candidate neutrals by decreasing similarity.</summary>
        public static NeutralScore[] RankedCandidates(SecondaryFeatureSet set)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            var ranked = (NeutralScore[])set.Neutral.Similarity.Clone();
            // Stable: equal scores keep library order.
            var order = new int[ranked.Length];
            for (int i = 0; i < order.Length; i++) order[i] = i;
            Array.Sort(order, (a, b) =>
            {
                int s = set.Neutral.Similarity[b].Score.CompareTo(set.Neutral.Similarity[a].Score);
                return s != 0 ? s : a.CompareTo(b);
            });
            for (int i = 0; i < order.Length; i++) ranked[i] = set.Neutral.Similarity[order[i]];
            return ranked;
        }

        /// <summary>
        /// Everything that makes the set unusable (errors) or suspicious (warnings): structure (DOF, frame and row counts),
        /// non-finite values, temporal ratio, weights, neutral match, CoTW data.
        /// </summary>
        public static List<ValidationMessage> Validate(SecondaryFeatureSet set)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            var c = CultureInfo.InvariantCulture;
            var m = new List<ValidationMessage>();
            void Error(string s) => m.Add(new ValidationMessage(Severity.Error, s));
            void Warn(string s) => m.Add(new ValidationMessage(Severity.Warning, s));
            void Info(string s) => m.Add(new ValidationMessage(Severity.Info, s));

            if (set.Version > SecondaryFeatureSet.CurrentVersion)
                Error($"Format version {set.Version} is newer than this package reads ({SecondaryFeatureSet.CurrentVersion}); update the package.");
            if (!(set.Source.FrameRate > 0) || double.IsInfinity(set.Source.FrameRate)) Error(string.Format(c, "Frame rate is {0}; it must be positive.", set.Source.FrameRate));
            if (set.DofCount == 0) Error("The set has no DOFs.");
            // A compact gait set holds no per-frame features or warp: its cycle form is what applies.
            bool compact = SfSetJson.CycleFormCarries(set) && set.Timeline.Movement.Length == 0;
            if (compact) Info("Compact set: the cycle form only (no per-frame features, warp or neutral signals; re-extract with --keep-signals for them).");
            else
            {
                CheckRows(set.Timeline.Movement, "Movement", set.Source.FrameCount, set.DofCount, Error);
                CheckRows(set.Timeline.Posture, "Posture", set.Source.FrameCount, set.DofCount, Error);
            }
            if (set.Timeline.PostureAverage.Length != set.DofCount)
                Error($"Average posture has {set.Timeline.PostureAverage.Length} values for {set.DofCount} DOFs.");
            else CheckFinite(set.Timeline.PostureAverage, "Average posture", Error);
            if (set.Neutral.WarpPath.Length != set.Source.FrameCount && !(compact && set.Neutral.WarpPath.Length == 0))
                Error($"The warp path has {set.Neutral.WarpPath.Length} entries for {set.Source.FrameCount} frames.");
            if (!(set.Temporal.Ratio > 0) || double.IsInfinity(set.Temporal.Ratio))
                Error(string.Format(c, "Temporal ratio is {0}; it must be positive.", set.Temporal.Ratio));
            else if (set.Temporal.Ratio > UnusualTemporal || set.Temporal.Ratio < 1 / UnusualTemporal)
                Warn(string.Format(c, "Temporal ratio {0:0.###} is unusual: the style plays {1:0.#} times {2} than its neutral.", set.Temporal.Ratio,
                    set.Temporal.Ratio > 1 ? set.Temporal.Ratio : 1 / set.Temporal.Ratio, set.Temporal.Ratio > 1 ? "slower" : "faster"));
            var names = new HashSet<string>(StringComparer.Ordinal);
            double weightSum = 0;
            for (int d = 0; d < set.DofCount; d++)
            {
                DofFeature f = set.Dofs[d];
                if (f == null) { Error($"DOF {d} is missing."); continue; }
                if (!names.Add(f.Name)) Error($"DOF name '{f.Name}' appears twice.");
                if (!(f.Weight >= 0) || double.IsInfinity(f.Weight)) Error(string.Format(c, "DOF '{0}' has weight {1}.", f.Name, f.Weight));
                else weightSum += f.Weight;
                if (!(f.Omega > 0) || double.IsInfinity(f.Omega)) Warn(string.Format(c, "DOF '{0}' has omega {1} Hz.", f.Name, f.Omega));
            }
            if (set.DofCount > 0 && weightSum <= 0) Warn("Every DOF has weight 0: nothing took part in neutral selection or alignment.");
            if (set.Neutral.Similarity.Length == 0) Warn("No candidate scores are recorded.");
            else
            {
                NeutralScore? chosen = ScoreOf(set, set.Neutral.Name);
                if (chosen == null) Warn($"The chosen neutral '{set.Neutral.Name}' is not among the scored candidates.");
                else if (chosen.Score < WeakScore)
                    Warn(string.Format(c, "Weak neutral match: G = {0:0.000} (below {1}). The library may lack a neutral of the same action.", chosen.Score, WeakScore));
            }
            if (set.Cycle == null)
            {
                if (set.Neutral.Signals.Length < 2) Error("No cycle form and no neutral signals: the set cannot be aligned to any target.");
                else Info("Not a gait (no cycle form): targets are aligned to the set's neutral by CoTW when bound.");
            }
            else
            {
                CheckRows(set.Cycle.Movement, "Cycle movement", set.Cycle.Samples, set.DofCount, Error);
                CheckRows(set.Cycle.Posture, "Cycle posture", set.Cycle.Samples, set.DofCount, Error);
            }
            if (set.Neutral.Signals.Length > 0)
                CheckRows(set.Neutral.Signals, "Neutral signals", set.Neutral.FrameCount, set.DofCount, Error);
            return m;
        }

        /// <summary>The worst severity among <paramref name="messages"/>, or null when there are none.</summary>
        public static Severity? Worst(IEnumerable<ValidationMessage> messages)
        {
            Severity? worst = null;
            foreach (ValidationMessage v in messages)
                if (worst == null || v.Severity > worst.Value) worst = v.Severity;
            return worst;
        }

        static NeutralScore? ScoreOf(SecondaryFeatureSet set, string neutral)
        {
            foreach (NeutralScore s in set.Neutral.Similarity)
                if (s != null && s.Neutral == neutral) return s;
            return null;
        }

        static void CheckRows(double[][] rows, string what, int frames, int dofs, Action<string> error)
        {
            if (rows == null) { error(what + " is missing."); return; }
            if (rows.Length != frames) { error($"{what} has {rows.Length} frames, expected {frames}."); return; }
            for (int f = 0; f < rows.Length; f++)
            {
                if (rows[f] == null || rows[f].Length != dofs) { error($"{what} frame {f} has {rows[f]?.Length ?? 0} values for {dofs} DOFs."); return; }
                for (int d = 0; d < dofs; d++)
                    if (double.IsNaN(rows[f][d]) || double.IsInfinity(rows[f][d])) { error($"{what} is not finite at frame {f}, DOF {d}."); return; }
            }
        }

        static void CheckFinite(double[] values, string what, Action<string> error)
        {
            for (int i = 0; i < values.Length; i++)
                if (double.IsNaN(values[i]) || double.IsInfinity(values[i])) { error($"{what} is not finite at DOF {i}."); return; }
        }
    }
}

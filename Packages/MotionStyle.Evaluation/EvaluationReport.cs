using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Options;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Evaluation
{
    /// <summary>Renders <see cref="EvaluationResults"/> as JSON (every number rounded to 6 decimals) and as markdown tables.</summary>
    public static class EvaluationReport
    {
        /// <summary>The JSON document of the results (deterministic: same results, same text).</summary>
        public static JsonValue ToJson(EvaluationResults r)
        {
            if (r == null) throw new ArgumentNullException(nameof(r));
            JsonValue root = JsonBuild.NewObject();
            root.Set("format", "motionstyle.evaluation");
            root.Set("version", 1);
            root.Set("corpus", r.Corpus);
            root.Set("styles", JsonBuild.Array(Strings(r.Styles)));
            root.Set("maxPairsPerStyle", r.MaxPairsPerStyle.HasValue ? JsonBuild.From(r.MaxPairsPerStyle.Value) : JsonBuild.Null);
            root.Set("metric", "mean body-frame position error of the hips and every joint below them, cm, over the same whole gait cycles of both (each from its first left mid-swing), after CoTW alignment of the real take onto the output");
            JsonValue styles = JsonBuild.NewArray();
            foreach (StyleSummary s in r.PerStyle) styles.Add(Summary(s));
            root.Set("perStyle", styles);
            root.Set("overall", Summary(r.Overall));
            JsonValue temporal = JsonBuild.NewArray();
            foreach (TemporalRow t in r.Temporal)
            {
                JsonValue row = JsonBuild.NewObject()
                    .Set("style", t.Style).Set("takes", t.Takes)
                    .Set("lengthMean", Num(t.LengthMean)).Set("lengthSd", Num(t.LengthSd))
                    .Set("cycleMean", Num(t.CycleMean)).Set("cycleSd", Num(t.CycleSd));
                JsonValue takes = JsonBuild.NewArray();
                foreach (TemporalTake k in t.PerTake)
                    takes.Add(JsonBuild.NewObject().Set("take", k.Take).Set("neutral", k.Neutral).Set("length", Num(k.Length)).Set("cycle", Num(k.Cycle)));
                row.Set("perTake", takes);
                temporal.Add(row);
            }
            root.Set("temporal", temporal);
            root.Set("classifier", JsonBuild.NewObject()
                .Set("kind", "nearest centroid, z-scored descriptors, trained on every real take")
                .Set("descriptors", JsonBuild.Array(Strings(r.DescriptorNames)))
                .Set("realLeaveOneOutAccuracy", Num(r.RealLeaveOneOutAccuracy))
                .Set("real", Confusion(r.RealConfusion))
                .Set("method", Confusion(r.MethodConfusion))
                .Set("methodSourceHeldOut", Confusion(r.MethodConfusionHeldOut))
                .Set("additive", Confusion(r.AdditiveConfusion)));
            JsonValue pairs = JsonBuild.NewArray();
            foreach (PairEvaluation p in r.Pairs)
            {
                pairs.Add(JsonBuild.NewObject()
                    .Set("style", p.Style).Set("content", p.Content)
                    .Set("source", p.Source).Set("target", p.Target).Set("targetNeutral", p.TargetNeutral)
                    .Set("library", JsonBuild.Array(Strings(p.Library)))
                    .Set("chosenNeutral", p.ChosenNeutral).Set("alignment", OptionChoices.Word(p.Alignment))
                    .Set("realDurationS", Num(p.RealDurationSeconds)).Set("timeScale", Num(p.TimeScale))
                    .Set("temporalLength", Num(p.TemporalLength)).Set("temporalCycle", p.TemporalCycle.HasValue ? Num(p.TemporalCycle.Value) : JsonBuild.Null)
                    .Set("method", Score(p.Method)).Set("neutral", Score(p.Neutral)).Set("additive", Score(p.Additive))
                    .Set("skateBeforeCmPerFrame", Num(p.SkateBeforeCmPerFrame)).Set("skateAfterCmPerFrame", Num(p.SkateAfterCmPerFrame))
                    .Set("realSkateCmPerFrame", Num(p.RealSkateCmPerFrame)));
            }
            root.Set("pairs", pairs);
            root.Set("skipped", JsonBuild.Array(Strings(r.Skipped)));
            return root;
        }

        /// <summary>The results as markdown: fidelity, recognisability, foot skate and temporal tables, then every pair.</summary>
        public static string ToMarkdown(EvaluationResults r)
        {
            if (r == null) throw new ArgumentNullException(nameof(r));
            var sb = new StringBuilder();
            sb.Append("# Style translation evaluation").Append(r.Corpus.Length > 0 ? ": " + r.Corpus : "").Append("\n\n");
            sb.Append(F("{0} pairs over {1} styles{2}. Error: mean body-frame position error (cm) of the hips and every joint below them against the real styled take, over the same number of whole gait cycles of both (each from its first left mid-swing: CoTW fixes both ends), after CoTW alignment; lower is better. ",
                r.Overall.Pairs, r.Styles.Length, r.MaxPairsPerStyle.HasValue ? F(" (at most {0} per style)", r.MaxPairsPerStyle.Value) : ""));
            sb.Append("Baselines: the neutral unchanged, and an additive rotation layer (the style take's per-joint rotation deltas against its neutral, time-normalised, multiplied onto the target). ");
            sb.Append("G is the paper's correlation index of the output and the aligned real take, shown beside: it is blind to posture offsets and amplitude.\n\n");

            if (r.Pairs.Count == 0)
            {
                sb.Append("No pair to evaluate: a style needs at least two takes and a neutral take with the target's take number.\n");
                AppendTemporal(sb, r);
                AppendSkipped(sb, r);
                return sb.ToString();
            }

            sb.Append("## Translation fidelity\n\n");
            sb.Append("| style | pairs | method cm | neutral cm | additive cm | beats neutral | beats additive | G method | G neutral | G additive | duration error method | duration error neutral / additive |\n");
            sb.Append("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
            var rows = new List<StyleSummary>(r.PerStyle) { r.Overall };
            foreach (StyleSummary s in rows)
            {
                string name = s.Style == "overall" ? "**overall**" : s.Style;
                sb.Append(F("| {0} | {1} | {2:F2} ± {3:F2} | {4:F2} ± {5:F2} | {6:F2} ± {7:F2} | {8:P0} | {9:P0} | {10:F3} | {11:F3} | {12:F3} | {13:P1} ({14:F2} s) | {15:P1} ({16:F2} s) |\n",
                    name, s.Pairs, s.Method.MeanErrorCm, s.Method.SdErrorCm, s.Neutral.MeanErrorCm, s.Neutral.SdErrorCm, s.Additive.MeanErrorCm, s.Additive.SdErrorCm,
                    s.BeatsNeutralShare, s.BeatsAdditiveShare, s.Method.MeanSimilarity, s.Neutral.MeanSimilarity, s.Additive.MeanSimilarity,
                    s.Method.MeanDurationErrorRelative, s.Method.MeanDurationErrorSeconds, s.Neutral.MeanDurationErrorRelative, s.Neutral.MeanDurationErrorSeconds));
            }

            sb.Append("\n## Style recognisability\n\n");
            sb.Append(F("A nearest-centroid classifier over {0} descriptors (temporal ratio, cycle period, hips height, mean body-frame position and RMS body-frame speed of each end joint), trained on every real take. ",
                r.DescriptorNames.Length));
            sb.Append(F("Leave-one-out accuracy on the real takes: {0:P0}. Recognised as the intended style: method {1:P0} ({2:P0} with the source take A left out of training), additive layer {3:P0} ({4:P0}), neutral {5:P0}.\n\n",
                r.RealLeaveOneOutAccuracy, r.MethodConfusion.Accuracy, r.MethodConfusionHeldOut.Accuracy, r.AdditiveConfusion.Accuracy,
                r.Overall.Additive.RecognisedShareHeldOut, r.Overall.Neutral.RecognisedShare));
            AppendConfusion(sb, "Method outputs (rows: intended style, columns: recognised)", r.MethodConfusion);
            AppendConfusion(sb, "Method outputs, classifier trained without the source take A", r.MethodConfusionHeldOut);
            AppendConfusion(sb, "Additive layer outputs", r.AdditiveConfusion);
            AppendConfusion(sb, "Real takes, leave one out", r.RealConfusion);

            sb.Append("## Foot skate\n\n");
            sb.Append("Mean horizontal slide of the planted foot during the target neutral's contacts, cm/frame.\n\n");
            sb.Append("| style | before correction | after correction | additive layer | neutral input | real takes (own contacts) |\n");
            sb.Append("| --- | ---: | ---: | ---: | ---: | ---: |\n");
            foreach (StyleSummary s in rows)
                sb.Append(F("| {0} | {1:F3} | {2:F3} | {3:F3} | {4:F3} | {5:F3} |\n", s.Style == "overall" ? "**overall**" : s.Style,
                    s.SkateBeforeCmPerFrame, s.SkateAfterCmPerFrame, s.Additive.MeanSkateCmPerFrame, s.Neutral.MeanSkateCmPerFrame, s.RealSkateCmPerFrame));

            AppendTemporal(sb, r);

            sb.Append("\n## Pairs\n\n");
            sb.Append("| style | source A | target B | B's neutral | chosen neutral | method cm | neutral cm | additive cm | duration B s | method s | recognised (method / additive) |\n");
            sb.Append("| --- | --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | --- |\n");
            foreach (PairEvaluation p in r.Pairs)
                sb.Append(F("| {0} | {1} | {2} | {3} | {4} | {5:F2} | {6:F2} | {7:F2} | {8:F2} | {9:F2} | {10} / {11} |\n",
                    p.Style, p.Source, p.Target, p.TargetNeutral, p.ChosenNeutral, p.Method.ErrorCm, p.Neutral.ErrorCm, p.Additive.ErrorCm,
                    p.RealDurationSeconds, p.Method.DurationSeconds, p.Method.Predicted, p.Additive.Predicted));
            AppendSkipped(sb, r);
            return sb.ToString();
        }

        static void AppendTemporal(StringBuilder sb, EvaluationResults r)
        {
            if (r.Temporal.Count > 0)
            {
                sb.Append("\n## Temporal ratio per style\n\n");
                sb.Append("Every styled take extracted against the whole neutral library: Eq. 14 (take duration over the chosen neutral's, the paper's definition) and the ratio of mean gait-cycle periods.\n\n");
                sb.Append("| style | takes | length ratio (Eq. 14) | cycle ratio |\n| --- | ---: | ---: | ---: |\n");
                foreach (TemporalRow t in r.Temporal)
                    sb.Append(F("| {0} | {1} | {2:F3} ± {3:F3} | {4} |\n", t.Style, t.Takes, t.LengthMean, t.LengthSd,
                        double.IsNaN(t.CycleMean) ? "n/a" : F("{0:F3} ± {1:F3}", t.CycleMean, t.CycleSd)));
            }
        }

        static void AppendSkipped(StringBuilder sb, EvaluationResults r)
        {
            if (r.Skipped.Count > 0)
            {
                sb.Append("\nSkipped:\n\n");
                foreach (string s in r.Skipped) sb.Append("- ").Append(s).Append('\n');
            }
        }

        static void AppendConfusion(StringBuilder sb, string title, ConfusionMatrix m)
        {
            sb.Append("**").Append(title).Append(F("** — accuracy {0:P0} of {1}\n\n", m.Accuracy, m.Total));
            var used = new List<int>();
            for (int i = 0; i < m.Labels.Length; i++)
            {
                int row = 0, col = 0;
                for (int j = 0; j < m.Labels.Length; j++) { row += m.Counts[i][j]; col += m.Counts[j][i]; }
                if (row > 0 || col > 0) used.Add(i);
            }
            sb.Append("| |");
            foreach (int j in used) sb.Append(' ').Append(m.Labels[j]).Append(" |");
            sb.Append("\n| --- |");
            foreach (int _ in used) sb.Append(" ---: |");
            sb.Append('\n');
            foreach (int i in used)
            {
                int total = 0;
                foreach (int c in m.Counts[i]) total += c;
                if (total == 0) continue;
                sb.Append("| ").Append(m.Labels[i]).Append(" |");
                foreach (int j in used)
                {
                    int c = m.Counts[i][j];
                    sb.Append(' ').Append(i == j && c > 0 ? "**" + c + "**" : c.ToString(CultureInfo.InvariantCulture)).Append(" |");
                }
                sb.Append('\n');
            }
            sb.Append('\n');
        }

        static JsonValue Summary(StyleSummary s) => JsonBuild.NewObject()
            .Set("style", s.Style).Set("pairs", s.Pairs)
            .Set("method", ScoreSummary(s.Method)).Set("neutral", ScoreSummary(s.Neutral)).Set("additive", ScoreSummary(s.Additive))
            .Set("beatsNeutralShare", Num(s.BeatsNeutralShare)).Set("beatsAdditiveShare", Num(s.BeatsAdditiveShare))
            .Set("skateBeforeCmPerFrame", Num(s.SkateBeforeCmPerFrame)).Set("skateAfterCmPerFrame", Num(s.SkateAfterCmPerFrame))
            .Set("realSkateCmPerFrame", Num(s.RealSkateCmPerFrame));

        static JsonValue ScoreSummary(ScoreSummary s) => JsonBuild.NewObject()
            .Set("meanErrorCm", Num(s.MeanErrorCm)).Set("sdErrorCm", Num(s.SdErrorCm)).Set("meanG", Num(s.MeanSimilarity))
            .Set("meanDurationErrorRelative", Num(s.MeanDurationErrorRelative)).Set("meanDurationErrorS", Num(s.MeanDurationErrorSeconds))
            .Set("meanSkateCmPerFrame", Num(s.MeanSkateCmPerFrame)).Set("recognisedShare", Num(s.RecognisedShare))
            .Set("recognisedShareSourceHeldOut", Num(s.RecognisedShareHeldOut));

        static JsonValue Score(ClipScore s) => JsonBuild.NewObject()
            .Set("errorCm", Num(s.ErrorCm)).Set("g", Num(s.Similarity)).Set("durationS", Num(s.DurationSeconds))
            .Set("durationErrorS", Num(s.DurationErrorSeconds)).Set("durationErrorRelative", Num(s.DurationErrorRelative))
            .Set("skateCmPerFrame", Num(s.SkateCmPerFrame)).Set("recognised", s.Predicted)
            .Set("recognisedSourceHeldOut", s.PredictedHeldOut);

        static JsonValue Confusion(ConfusionMatrix m)
        {
            JsonValue counts = JsonBuild.NewArray();
            foreach (int[] row in m.Counts)
            {
                var d = new double[row.Length];
                for (int i = 0; i < d.Length; i++) d[i] = row[i];
                counts.Add(JsonBuild.Array(d));
            }
            return JsonBuild.NewObject().Set("labels", JsonBuild.Array(Strings(m.Labels))).Set("counts", counts).Set("accuracy", Num(m.Accuracy));
        }

        static JsonValue Num(double v) => double.IsNaN(v) || double.IsInfinity(v) ? JsonBuild.Null : JsonBuild.From(Math.Round(v, 6));

        static IEnumerable<JsonValue> Strings(IEnumerable<string> items)
        {
            foreach (string s in items) yield return JsonBuild.From(s);
        }

        static string F(string format, params object[] args) => string.Format(CultureInfo.InvariantCulture, format, args);
    }
}

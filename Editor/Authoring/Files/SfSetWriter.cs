#nullable enable
using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Files
{
    /// <summary>
    /// Writes the <c>.sfset</c> file <see cref="SfSetJson"/> reads: <see cref="SfSetWriteOptions.Full"/> round-trips
    /// exactly (doubles written shortest-round-trip), <see cref="SfSetWriteOptions.Compact"/> leaves out the per-frame
    /// data a gait set's cycle form carries and writes matrices at float32 precision. A file is written with the oldest
    /// version that reads it: 1 when it holds the per-frame features, 2 (compact gait set) when not. Offline only
    /// (extraction, the editor, the CLI); players read sets, they never write them.
    /// </summary>
    public static class SfSetWriter
    {
        /// <summary>The JSON text of every field <paramref name="set"/> holds, at double precision (indented; numeric rows on one line each).</summary>
        public static string Write(SecondaryFeatureSet set) => Write(set, SfSetWriteOptions.Full);

        /// <summary>The JSON text of <paramref name="set"/> as <paramref name="options"/> say (see <see cref="SfSetWriteOptions"/>).</summary>
        public static string Write(SecondaryFeatureSet set, SfSetWriteOptions options)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (options == null) throw new ArgumentNullException(nameof(options));
            bool single = options.SinglePrecision;
            // Per-frame data is written unless the cycle form carries what application reads (and the set holds it at all).
            bool carried = SfSetJson.CycleFormCarries(set);
            bool PerFrame(Array values) => !carried || (options.KeepSignals && values.Length > 0);
            bool v1Readable = PerFrame(set.Timeline.Movement) && PerFrame(set.Timeline.Posture) && PerFrame(set.Neutral.WarpPath);
            JsonValue o = JsonBuild.NewObject();
            o.Set("format", SecondaryFeatureSet.FormatName);
            o.Set("version", v1Readable ? 1 : SecondaryFeatureSet.CurrentVersion);
            o.Set("fps", set.Source.FrameRate);
            o.Set("frames", set.Source.FrameCount);
            TemporalFeatures temporal = set.Temporal;
            o.Set("temporal", temporal.Ratio);
            o.Set("temporalLength", temporal.LengthRatio);
            o.Set("temporalCycle", temporal.CycleRatio.HasValue ? JsonBuild.From(temporal.CycleRatio.Value) : JsonBuild.Null);
            o.Set("temporalSource", SetModeWords.Temporal.Word(temporal.RatioSource));
            o.Set("speedRatio", temporal.SpeedRatio.HasValue ? JsonBuild.From(temporal.SpeedRatio.Value) : JsonBuild.Null);
            JsonValue dofs = JsonBuild.NewArray();
            foreach (DofFeature d in set.Dofs)
                dofs.Add(JsonBuild.NewObject().Set("name", d.Name).Set("weight", d.Weight).Set("omega", d.Omega));
            o.Set("dofs", dofs);
            if (PerFrame(set.Timeline.Movement)) o.Set("movement", set.Timeline.Movement, single);
            if (PerFrame(set.Timeline.Posture)) o.Set("posture", set.Timeline.Posture, single);
            o.Set("postureAverage", set.Timeline.PostureAverage);
            ChosenNeutral neutral = set.Neutral;
            o.Set("neutral", neutral.Name);
            JsonValue similarity = JsonBuild.NewArray();
            foreach (NeutralScore s in neutral.Similarity)
                similarity.Add(JsonBuild.NewObject().Set("neutral", s.Neutral).Set("score", s.Score));
            o.Set("similarity", similarity);
            if (PerFrame(neutral.WarpPath)) o.Set("warpPath", neutral.WarpPath);
            o.Set("neutralFrames", neutral.FrameCount);
            if (PerFrame(neutral.Signals)) o.Set("neutralSignals", neutral.Signals, single);
            o.Set("styleClip", set.Source.StyleClip);
            o.Set("neutralClips", Strings(set.Source.NeutralClips));
            o.Set("skeleton", WriteSkeleton(set.Skeleton));
            if (set.Cycle != null)
                o.Set("cycle", JsonBuild.NewObject()
                    .Set("samples", set.Cycle.Samples)
                    .Set("stylePeriodSeconds", set.Cycle.StylePeriodSeconds)
                    .Set("neutralPeriodSeconds", set.Cycle.NeutralPeriodSeconds)
                    .Set("cycles", set.Cycle.Cycles)
                    .Set("movement", set.Cycle.Movement, single)
                    .Set("posture", set.Cycle.Posture, single));
            if (set.Residual != null)
                o.Set("movementResidual", JsonBuild.NewObject().Set("dofs", Ints(set.Residual.Dofs)).Set("values", set.Residual.Values));
            // J(omega) is for figures only; gait sets keep it with the other research data.
            if (set.Omega != null && (!carried || options.KeepSignals))
                o.Set("omegaCurves", JsonBuild.NewObject().Set("omegaHz", set.Omega.OmegaHz).Set("j", set.Omega.J, single).Set("jSeq", set.Omega.JSeq));
            // Forward (the default) is left out, so forward sets stay as they were written.
            if (set.Source.Travel != TravelDirection.Forward) o.Set("travel", TravelDirections.Name(set.Source.Travel));
            ExtractionSettings st = set.Settings;
            JsonValue settings = JsonBuild.NewObject()
                .Set("omegaMode", SetModeWords.Omega.Word(st.OmegaMode)).Set("cueFit", SetModeWords.CueFit.Word(st.CueFit))
                .Set("cotwSegmentFrames", st.CotwSegmentFrames).Set("cotwSlackFrames", st.CotwSlackFrames)
                .Set("postureSmoothing", st.PostureSmoothing).Set("alignment", SetModeWords.Alignment.Word(st.Alignment))
                .Set("neutralSearch", SetModeWords.NeutralSearch.Word(st.NeutralSearch));
            // The first maximum (0) is left out, so sets extracted by it stay as they were written.
            if (st.OmegaTolerance != 0) settings.Set("omegaTolerance", st.OmegaTolerance);
            o.Set("settings", settings);
            return JsonWriter.Write(o, true);
        }

        /// <summary>Writes an SF set file atomically, every field at double precision.</summary>
        public static void WriteFile(SecondaryFeatureSet set, string path) => WriteFile(set, path, SfSetWriteOptions.Full);

        /// <summary>Writes an SF set file atomically as <paramref name="options"/> say.</summary>
        public static void WriteFile(SecondaryFeatureSet set, string path, SfSetWriteOptions options) => AtomicFile.WriteAllText(path, Checked(set, path, options));

        // The text of a set that our own reader will take back: the reader's checks run before anything is written, and
        // a value JSON cannot hold (NaN, Infinity) is refused naming the file, not a .NET parameter.
        static string Checked(SecondaryFeatureSet set, string path, SfSetWriteOptions options)
        {
            try
            {
                SfSetValidation.Check(set, path);
                return Write(set, options);
            }
            catch (JsonException e) { throw new JsonException(path, 0, 0, e.JsonPath, "not written: " + e.Problem, e); }
            catch (ArgumentException e) when (!(e is ArgumentNullException))
            {
                string problem = e.ParamName != null ? e.Message.Replace($" (Parameter '{e.ParamName}')", "") : e.Message;
                throw new JsonException(path, 0, 0, null, "not written: " + problem, e);
            }
        }

        static JsonValue WriteSkeleton(SkeletonDescription s)
        {
            JsonValue channels = JsonBuild.NewArray();
            foreach (string[] c in s.Channels) channels.Add(Strings(c));
            JsonValue parents = JsonBuild.NewArray();
            foreach (int p in s.Parents) parents.Add(p);
            return JsonBuild.NewObject()
                .Set("joints", Strings(s.Joints))
                .Set("parents", parents)
                .Set("channels", channels)
                .Set("offsets", s.Offsets)
                .Set("rotationMode", SetModeWords.Rotation.Word(s.RotationMode))
                .Set("motionRoot", s.MotionRoot)
                .Set("coordinateFrame", s.CoordinateFrame)
                .Set("reference", s.Reference);
        }

        static JsonValue Strings(string[] values)
        {
            JsonValue a = JsonBuild.NewArray();
            foreach (string v in values) a.Add(v);
            return a;
        }

        static JsonValue Ints(int[] values)
        {
            JsonValue a = JsonBuild.NewArray();
            foreach (int v in values) a.Add(v);
            return a;
        }
    }
}

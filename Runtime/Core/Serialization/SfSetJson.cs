#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// The <c>.sfset.json</c> file: a versioned JSON form of <see cref="SecondaryFeatureSet"/>. Written <see cref="SfSetWriteOptions.Full"/>
    /// it round-trips exactly (doubles written shortest-round-trip); <see cref="SfSetWriteOptions.Compact"/> leaves out the
    /// per-frame data a gait set's cycle form carries and writes matrices at float32 precision. Unknown fields are ignored,
    /// so newer files still read; a newer version than this code knows is refused with a clear message. A file is written
    /// with the oldest version that reads it: 1 when it holds the per-frame features, 2 (compact gait set) when not.
    /// </summary>
    public static class SfSetJson
    {
        /// <summary>The file extension SF sets are written with (one period: Unity's ScriptedImporter matches only the
        /// last extension before 6000.3). Files named ".sfset.json" by earlier versions read the same.</summary>
        public const string FileExtension = ".sfset";

        /// <summary>The JSON text of every field <paramref name="set"/> holds, at double precision (indented; numeric rows on one line each).</summary>
        public static string Write(SecondaryFeatureSet set) => Write(set, SfSetWriteOptions.Full);

        /// <summary>The JSON text of <paramref name="set"/> as <paramref name="options"/> say (see <see cref="SfSetWriteOptions"/>).</summary>
        public static string Write(SecondaryFeatureSet set, SfSetWriteOptions options)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (options == null) throw new ArgumentNullException(nameof(options));
            bool single = options.SinglePrecision;
            // Per-frame data is written unless the cycle form carries what application reads (and the set holds it at all).
            bool carried = SfSetWriteOptions.CycleFormCarries(set);
            bool PerFrame(Array values) => !carried || (options.KeepSignals && values.Length > 0);
            bool v1Readable = PerFrame(set.Timeline.Movement) && PerFrame(set.Timeline.Posture) && PerFrame(set.Neutral.WarpPath);
            JsonValue o = JsonValue.NewObject();
            o.Set("format", SecondaryFeatureSet.FormatName);
            o.Set("version", v1Readable ? 1 : SecondaryFeatureSet.CurrentVersion);
            o.Set("fps", set.Source.FrameRate);
            o.Set("frames", set.Source.FrameCount);
            TemporalFeatures temporal = set.Temporal;
            o.Set("temporal", temporal.Ratio);
            o.Set("temporalLength", temporal.LengthRatio);
            o.Set("temporalCycle", temporal.CycleRatio.HasValue ? JsonValue.From(temporal.CycleRatio.Value) : JsonValue.Null);
            o.Set("temporalSource", SetModeWords.Temporal.Word(temporal.RatioSource));
            o.Set("speedRatio", temporal.SpeedRatio.HasValue ? JsonValue.From(temporal.SpeedRatio.Value) : JsonValue.Null);
            JsonValue dofs = JsonValue.NewArray();
            foreach (DofFeature d in set.Dofs)
                dofs.Add(JsonValue.NewObject().Set("name", d.Name).Set("weight", d.Weight).Set("omega", d.Omega));
            o.Set("dofs", dofs);
            if (PerFrame(set.Timeline.Movement)) o.Set("movement", set.Timeline.Movement, single);
            if (PerFrame(set.Timeline.Posture)) o.Set("posture", set.Timeline.Posture, single);
            o.Set("postureAverage", set.Timeline.PostureAverage);
            ChosenNeutral neutral = set.Neutral;
            o.Set("neutral", neutral.Name);
            JsonValue similarity = JsonValue.NewArray();
            foreach (NeutralScore s in neutral.Similarity)
                similarity.Add(JsonValue.NewObject().Set("neutral", s.Neutral).Set("score", s.Score));
            o.Set("similarity", similarity);
            if (PerFrame(neutral.WarpPath)) o.Set("warpPath", neutral.WarpPath);
            o.Set("neutralFrames", neutral.FrameCount);
            if (PerFrame(neutral.Signals)) o.Set("neutralSignals", neutral.Signals, single);
            o.Set("styleClip", set.Source.StyleClip);
            o.Set("neutralClips", Strings(set.Source.NeutralClips));
            o.Set("skeleton", WriteSkeleton(set.Skeleton));
            if (set.Cycle != null)
                o.Set("cycle", JsonValue.NewObject()
                    .Set("samples", set.Cycle.Samples)
                    .Set("stylePeriodSeconds", set.Cycle.StylePeriodSeconds)
                    .Set("neutralPeriodSeconds", set.Cycle.NeutralPeriodSeconds)
                    .Set("cycles", set.Cycle.Cycles)
                    .Set("movement", set.Cycle.Movement, single)
                    .Set("posture", set.Cycle.Posture, single));
            if (set.Residual != null)
                o.Set("movementResidual", JsonValue.NewObject().Set("dofs", Ints(set.Residual.Dofs)).Set("values", set.Residual.Values));
            // J(omega) is for figures only; gait sets keep it with the other research data.
            if (set.Omega != null && (!carried || options.KeepSignals))
                o.Set("omegaCurves", JsonValue.NewObject().Set("omegaHz", set.Omega.OmegaHz).Set("j", set.Omega.J, single).Set("jSeq", set.Omega.JSeq));
            // Forward (the default) is left out, so forward sets stay as they were written.
            if (set.Source.Travel != Kinematics.TravelDirection.Forward) o.Set("travel", Kinematics.TravelDirections.Name(set.Source.Travel));
            ExtractionSettings st = set.Settings;
            JsonValue settings = JsonValue.NewObject()
                .Set("omegaMode", SetModeWords.Omega.Word(st.OmegaMode)).Set("cueFit", SetModeWords.CueFit.Word(st.CueFit))
                .Set("cotwSegmentFrames", st.CotwSegmentFrames).Set("cotwSlackFrames", st.CotwSlackFrames)
                .Set("postureSmoothing", st.PostureSmoothing).Set("alignment", SetModeWords.Alignment.Word(st.Alignment))
                .Set("neutralSearch", SetModeWords.NeutralSearch.Word(st.NeutralSearch));
            // The first maximum (0) is left out, so sets extracted by it stay as they were written.
            if (st.OmegaTolerance != 0) settings.Set("omegaTolerance", st.OmegaTolerance);
            o.Set("settings", settings);
            return JsonWriter.Write(o, true);
        }

        /// <summary>Reads an SF set; <paramref name="sourceName"/> names the file in errors.</summary>
        /// <exception cref="JsonException">Malformed JSON, a missing or mistyped field, inconsistent sizes or a field out of its physical range (<see cref="SfSetValidation"/>; the message gives the JSON path).</exception>
        public static SecondaryFeatureSet Read(string text, string sourceName)
        {
            JsonValue o = JsonReader.Parse(text, sourceName);
            if (o.Kind != JsonKind.Object) throw o.CreateError("an SF set must be a JSON object");
            string format = o.Get("format").AsString();
            if (format != SecondaryFeatureSet.FormatName) throw o.Get("format").CreateError($"format is '{ErrorText.Cut(format)}', expected '{SecondaryFeatureSet.FormatName}'");
            int version = o.Get("version").AsInt();
            if (version < 1 || version > SecondaryFeatureSet.CurrentVersion)
                throw o.Get("version").CreateError($"version {version} is not supported (this build reads 1..{SecondaryFeatureSet.CurrentVersion})");
            var set = new SecondaryFeatureSet(version)
            {
                Source =
                {
                    FrameRate = o.Get("fps").AsDouble(),
                    FrameCount = o.Get("frames").AsInt(),
                },
                Temporal =
                {
                    Ratio = o.Get("temporal").AsDouble(),
                    LengthRatio = Optional(o, "temporalLength")?.AsDouble() ?? o.Get("temporal").AsDouble(),
                    RatioSource = Mode(Optional(o, "temporalSource"), "temporalSource", SetModeWords.Temporal, TemporalRatio.Length),
                },
                // Version 2 (compact gait sets): absent when the cycle form carries them; SfSetValidation refuses a set that needs them.
                Timeline =
                {
                    Movement = Optional(o, "movement")?.AsDoubleMatrix() ?? Array.Empty<double[]>(),
                    Posture = Optional(o, "posture")?.AsDoubleMatrix() ?? Array.Empty<double[]>(),
                    PostureAverage = o.Get("postureAverage").AsDoubleArray(),
                },
                Neutral =
                {
                    Name = o.Get("neutral").AsString(),
                    WarpPath = Optional(o, "warpPath")?.AsDoubleArray() ?? Array.Empty<double>(),
                    FrameCount = Optional(o, "neutralFrames")?.AsInt() ?? 0,
                    Signals = Optional(o, "neutralSignals")?.AsDoubleMatrix() ?? Array.Empty<double[]>(),
                },
            };
            // Read in the order of the file's fields, so a file with several problems reports the same one first.
            set.Source.StyleClip = Optional(o, "styleClip")?.AsString() ?? "";
            set.Source.NeutralClips = StringArray(Optional(o, "neutralClips"));
            set.Skeleton = ReadSkeleton(o.Get("skeleton"));
            set.Temporal.CycleRatio = OptionalNumber(o, "temporalCycle");
            set.Temporal.SpeedRatio = OptionalNumber(o, "speedRatio");
            var dofs = new List<DofFeature>();
            foreach (JsonValue d in o.Get("dofs").Items)
                dofs.Add(new DofFeature(d.Get("name").AsString(), d.Get("weight").AsDouble(), d.Get("omega").AsDouble()));
            set.Dofs = dofs.ToArray();
            var scores = new List<NeutralScore>();
            if (Optional(o, "similarity") is JsonValue sim)
                foreach (JsonValue s in sim.Items)
                    scores.Add(new NeutralScore(s.Get("neutral").AsString(), s.Get("score").AsDouble()));
            set.Neutral.Similarity = scores.ToArray();
            if (OptionalObject(o, "cycle") is JsonValue c)
                set.Cycle = new CycleForm
                {
                    StylePeriodSeconds = c.Get("stylePeriodSeconds").AsDouble(),
                    NeutralPeriodSeconds = c.Get("neutralPeriodSeconds").AsDouble(),
                    Cycles = c.Get("cycles").AsDouble(),
                    Movement = c.Get("movement").AsDoubleMatrix(),
                    Posture = c.Get("posture").AsDoubleMatrix(),
                };
            if (OptionalObject(o, "movementResidual") is JsonValue r)
                set.Residual = new MovementResidual { Dofs = IntArray(r.Get("dofs")), Values = r.Get("values").AsDoubleMatrix() };
            if (OptionalObject(o, "omegaCurves") is JsonValue w)
                set.Omega = new OmegaCurves(w.Get("omegaHz").AsDoubleArray(), w.Get("j").AsDoubleMatrix(), w.Get("jSeq").AsDoubleArray());
            if (OptionalObject(o, "settings") is JsonValue st)
            {
                ExtractionSettings s = set.Settings;
                s.OmegaMode = Mode(Optional(st, "omegaMode"), "omegaMode", SetModeWords.Omega, OmegaMode.PerDof);
                s.OmegaTolerance = Optional(st, "omegaTolerance")?.AsDouble() ?? 0;
                s.CueFit = Mode(Optional(st, "cueFit"), "cueFit", SetModeWords.CueFit, CueFit.LeastSquares);
                s.CotwSegmentFrames = Optional(st, "cotwSegmentFrames")?.AsInt() ?? 0;
                s.CotwSlackFrames = Optional(st, "cotwSlackFrames")?.AsInt() ?? 0;
                s.PostureSmoothing = Optional(st, "postureSmoothing")?.AsDouble() ?? 0.01;
                s.Alignment = Mode(Optional(st, "alignment"), "alignment", SetModeWords.Alignment, AlignmentMode.Phase);
                // Sets written before the screened search existed searched exhaustively.
                s.NeutralSearch = Mode(Optional(st, "neutralSearch"), "neutralSearch", SetModeWords.NeutralSearch, NeutralSearch.Exhaustive);
            }
            if (Optional(o, "travel") is JsonValue travel)
            {
                if (!Kinematics.TravelDirections.TryParse(travel.AsString(), out Kinematics.TravelDirection direction))
                    throw travel.CreateError($"travel '{ErrorText.Cut(travel.AsString())}' is not forward, backward, left, right or inPlace");
                set.Source.Travel = direction;
            }
            SfSetValidation.Check(set, o);
            return set;
        }

        /// <summary>Reads an SF set file.</summary>
        public static SecondaryFeatureSet ReadFile(string path) =>
            System.IO.Directory.Exists(path) ? throw new JsonException(path, 0, 0, null, "is a folder, not an SF set file") : Read(System.IO.File.ReadAllText(path), path);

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
            JsonValue channels = JsonValue.NewArray();
            foreach (string[] c in s.Channels) channels.Add(Strings(c));
            JsonValue parents = JsonValue.NewArray();
            foreach (int p in s.Parents) parents.Add(p);
            return JsonValue.NewObject()
                .Set("joints", Strings(s.Joints))
                .Set("parents", parents)
                .Set("channels", channels)
                .Set("offsets", s.Offsets)
                .Set("rotationMode", SetModeWords.Rotation.Word(s.RotationMode))
                .Set("motionRoot", s.MotionRoot)
                .Set("coordinateFrame", s.CoordinateFrame)
                .Set("reference", s.Reference);
        }

        // A mode written as its word (ModeWords); absent: the value files written before the field existed mean.
        static T Mode<T>(JsonValue? word, string field, ModeWords<T> words, T absent) where T : struct, Enum
        {
            if (word == null) return absent;
            string text = word.AsString();
            if (words.TryParse(text, StringComparison.Ordinal, out T value)) return value;
            string[] all = Array.ConvertAll(words.Words, w => "'" + w + "'");
            string choices = string.Join(", ", all, 0, all.Length - 1) + " or " + all[all.Length - 1];
            throw word.CreateError($"{field} '{ErrorText.Cut(text)}' is not {choices}");
        }

        static SkeletonDescription ReadSkeleton(JsonValue s)
        {
            var parents = new List<int>();
            foreach (JsonValue p in s.Get("parents").Items) parents.Add(p.AsInt());
            var channels = new List<string[]>();
            foreach (JsonValue c in s.Get("channels").Items) channels.Add(StringArray(c));
            var d = new SkeletonDescription
            {
                Joints = StringArray(s.Get("joints")),
                Parents = parents.ToArray(),
                Channels = channels.ToArray(),
                Offsets = s.Get("offsets").AsDoubleMatrix(),
                RotationMode = Mode(s.Get("rotationMode"), "rotationMode", SetModeWords.Rotation, RotationMode.LogMap),
                MotionRoot = s.Get("motionRoot").AsString(),
                Reference = s.Get("reference").AsDoubleMatrix(),
            };
            // Files written before the field existed: BVH channel names mean the BVH frame.
            d.CoordinateFrame = Optional(s, "coordinateFrame")?.AsString()
                ?? (Array.Exists(d.Channels, c => Array.Exists(c, n => n.EndsWith("rotation", StringComparison.Ordinal))) ? "bvh" : "");
            if (d.Parents.Length != d.Joints.Length || d.Channels.Length != d.Joints.Length || d.Offsets.Length != d.Joints.Length || d.Reference.Length != d.Joints.Length)
                throw s.CreateError($"joints, parents, channels, offsets and reference must all have {d.Joints.Length} entries");
            return d;
        }

        static JsonValue? Optional(JsonValue o, string key) => o.TryGet(key, out JsonValue? v) ? v : null;

        // A number that may be absent or null (a ratio that was not measured).
        static double? OptionalNumber(JsonValue o, string key) => Optional(o, key) is JsonValue v && v.Kind != JsonKind.Null ? v.AsDouble() : (double?)null;

        // An optional object: absent or null is absent; any other kind is refused with its path, never read as absent
        // ("cycle": [] would otherwise turn a phase-applied gait set into a CoTW one).
        static JsonValue? OptionalObject(JsonValue o, string key)
        {
            JsonValue? v = Optional(o, key);
            if (v == null || v.Kind == JsonKind.Null || v.Kind == JsonKind.Object) return v?.Kind == JsonKind.Object ? v : null;
            string found = v.Kind switch { JsonKind.Array => "an array", JsonKind.Number => "a number", JsonKind.String => "a string", _ => "a boolean" };
            throw v.CreateError($"{key} must be an object (or absent), found {found}");
        }

        static JsonValue Strings(string[] values)
        {
            JsonValue a = JsonValue.NewArray();
            foreach (string v in values) a.Add(v);
            return a;
        }

        static JsonValue Ints(int[] values)
        {
            JsonValue a = JsonValue.NewArray();
            foreach (int v in values) a.Add(v);
            return a;
        }

        static int[] IntArray(JsonValue a)
        {
            var list = new List<int>();
            foreach (JsonValue v in a.Items) list.Add(v.AsInt());
            return list.ToArray();
        }

        static string[] StringArray(JsonValue? a)
        {
            if (a == null) return Array.Empty<string>();
            var list = new List<string>();
            foreach (JsonValue v in a.Items) list.Add(v.AsString());
            return list.ToArray();
        }
    }
}

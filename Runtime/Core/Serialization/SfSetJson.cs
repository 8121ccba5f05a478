#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// The <c>.sfset</c> file: a versioned JSON form of <see cref="SecondaryFeatureSet"/>, read here (a player may load a
    /// set at run time, <c>StyleFeatureSet.FromJson</c>) and written offline (<c>MotionStyle.Authoring.Files.SfSetWriter</c>).
    /// Unknown fields are ignored, so newer files still read; a newer version than this code knows is refused with a
    /// clear message. Version 2 (a compact gait set) leaves out the per-frame data its cycle form carries
    /// (<see cref="CycleFormCarries"/>); files named ".sfset.json" by earlier versions read the same.
    /// </summary>
    public static class SfSetJson
    {
        /// <summary>The file extension SF sets are written with (one period: Unity's ScriptedImporter matches only the
        /// last extension before 6000.3). Files named ".sfset.json" by earlier versions read the same.</summary>
        public const string FileExtension = ".sfset";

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

        /// <summary>
        /// True when application reads <paramref name="set"/>'s cycle form, not its per-frame features: a cycle form
        /// not extracted by CoTW (the gait path of <c>StyleTable.Tabulate</c> and <c>BoundStyle</c>). Then per-frame
        /// movement, posture, warp path and neutral signals may be absent.
        /// </summary>
        public static bool CycleFormCarries(SecondaryFeatureSet set)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            // Null-safe: validation asks before it has checked the cycle form of a set built in code.
            return set.Cycle?.Movement != null && set.Cycle.Movement.Length > 0 && set.Settings.Alignment != AlignmentMode.Cotw;
        }
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// The one check of an SF set's fields against the ranges they can physically have: frame rates, ratios, angles,
    /// unit reference quaternions, warp paths inside the neutral and monotone where applying uses them, unique and
    /// writable names, a rotation mode the DOF names agree with, and sizes that match. Every number the player or
    /// translation multiplies, divides or allocates by is bounded here, so a hostile set is refused when it is read
    /// instead of allocating gigabytes, printing Infinity or writing NaN later.
    /// </summary>
    /// <remarks>
    /// <see cref="SfSetJson.Read"/> calls it on every file. Code that builds a set another way (the Unity
    /// <c>StyleFeatureSet</c> asset, its importer) calls <see cref="Check(SecondaryFeatureSet, string)"/> with the asset's
    /// path; the error then names the same JSON path the file would have. Fields this code does not know are not looked at.
    /// </remarks>
    public static class SfSetValidation
    {
        /// <summary>Analysis frame rates outside this range (Hz) are refused: below, a set of a few frames would stretch to gigabytes; above, nothing samples motion that fast.</summary>
        public const double MinFrameRate = MotionClip.MinFrameRate, MaxFrameRate = MotionClip.MaxFrameRate;
        /// <summary>Temporal and speed ratios outside [1 / this, this]: no style plays twenty times slower or faster than its neutral.</summary>
        public const double MaxSpeedRatio = 20;
        /// <summary>Length ratios (Eq. 14, informative only) outside [1 / this, this]: clip lengths, not styles, decide it.</summary>
        public const double MaxLengthRatio = 1000;
        /// <summary>Largest angle a rotation DOF's feature or signal may hold, degrees: unwrapped Euler channels of two clips can land a turn or two apart, never more.</summary>
        public const double MaxRotationDegrees = 1080;
        /// <summary>Largest value of any other DOF (a height or translation in cm, a normalised muscle), and of a skeleton offset: 100 m.</summary>
        public const double MaxLinear = 1e4;
        /// <summary>Largest DOF weight (gait presets use 0..2).</summary>
        public const double MaxWeight = 1000;
        /// <summary>Gait-cycle periods outside this range (seconds) are not steps.</summary>
        public const double MinPeriodSeconds = 0.05, MaxPeriodSeconds = 60;
        /// <summary>How far a reference quaternion's norm may be from 1 (sets are written with round-trip doubles).</summary>
        public const double UnitTolerance = 1e-6;
        /// <summary>Slack for scores and warp ends computed in floating point.</summary>
        const double Epsilon = 1e-6;

        /// <summary>
        /// Checks <paramref name="set"/>; throws <see cref="JsonException"/> naming <paramref name="sourceName"/>, the JSON path
        /// of the first field out of range (e.g. <c>$.dofs[3].omega</c>) and its allowed range. For sets built without a
        /// JSON document, e.g. the Unity asset: call it after filling the set, before using it.
        /// </summary>
        public static void Check(SecondaryFeatureSet set, string sourceName)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            new Checker(set, sourceName, null).Run();
        }

        /// <summary>Checks a set read from <paramref name="document"/>; errors carry the line and column of the offending value.</summary>
        public static void Check(SecondaryFeatureSet set, JsonValue document)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (document == null) throw new ArgumentNullException(nameof(document));
            new Checker(set, null, document).Run();
        }

        /// <summary>True for a DOF measuring an angle in degrees: a log-map component (".rx") or an Euler channel (".Zrotation").</summary>
        public static bool IsRotationDof(string name) => IsLogMapName(name) || IsEulerName(name);

        static bool IsLogMapName(string name) =>
            name.EndsWith(".rx", StringComparison.Ordinal) || name.EndsWith(".ry", StringComparison.Ordinal) || name.EndsWith(".rz", StringComparison.Ordinal);

        static bool IsEulerName(string name) => name.EndsWith("rotation", StringComparison.OrdinalIgnoreCase);

        static string N(double v) => NumberText.Format(v);

        sealed class Checker
        {
            readonly SecondaryFeatureSet _set;
            readonly string? _source;
            readonly JsonValue? _document;
            double[] _dofBound = Array.Empty<double>();

            public Checker(SecondaryFeatureSet set, string? source, JsonValue? document) { _set = set; _source = source; _document = document; }

            public void Run()
            {
                SecondaryFeatureSet s = _set;
                // Sets built in code (a Unity asset) may hold nulls where a file holds arrays: refuse them by name, never by NullReferenceException.
                if (s.Dofs == null || Array.IndexOf(s.Dofs, null) >= 0) throw Fail("a DOF is missing", "dofs");
                if (s.Skeleton == null) throw Fail("the skeleton is missing", "skeleton");
                if (s.Neutral.Similarity == null || Array.IndexOf(s.Neutral.Similarity, null) >= 0) throw Fail("a similarity entry is missing", "similarity");
                if (s.Neutral.WarpPath == null) throw Fail("the warp path is missing", "warpPath");
                if (s.Neutral.Signals == null) throw Fail("the neutral signals are missing", "neutralSignals");
                Range(s.Source.FrameRate, MinFrameRate, MaxFrameRate, "Hz", "fps");
                if (s.Source.FrameCount < 2 || s.Source.FrameCount > BvhReader.MaxFrames)
                    throw Fail($"frames is {s.Source.FrameCount}; it must be 2..{BvhReader.MaxFrames}", "frames");
                Range(s.Temporal.Ratio, 1 / MaxSpeedRatio, MaxSpeedRatio, "", "temporal");
                Range(s.Temporal.LengthRatio, 1 / MaxLengthRatio, MaxLengthRatio, "", "temporalLength");
                if (s.Temporal.CycleRatio.HasValue) Range(s.Temporal.CycleRatio.Value, 1 / MaxSpeedRatio, MaxSpeedRatio, "", "temporalCycle");
                if (s.Temporal.SpeedRatio.HasValue) Range(s.Temporal.SpeedRatio.Value, 1 / MaxSpeedRatio, MaxSpeedRatio, "", "speedRatio");
                CheckDofs();
                // A compact gait set (format version 2) leaves the per-frame features out: its cycle form is what applies.
                bool compact = SfSetWriteOptions.CycleFormCarries(s);
                if (!(compact && s.Timeline.Movement?.Length == 0)) Matrix(s.Timeline.Movement!, s.Source.FrameCount, true, "movement");
                if (!(compact && s.Timeline.Posture?.Length == 0)) Matrix(s.Timeline.Posture!, s.Source.FrameCount, true, "posture");
                Row(s.Timeline.PostureAverage, "postureAverage");
                for (int i = 0; i < s.Neutral.Similarity.Length; i++)
                    Range(s.Neutral.Similarity[i].Score, -1 - Epsilon, 1 + Epsilon, "", "similarity", i, "score");
                CheckNeutral();
                if (s.Cycle != null) CheckCycle(s.Cycle);
                if (s.Residual != null) CheckResidual(s.Residual);
                CheckSkeleton();
                CheckSettings();
                if (s.Omega != null) CheckOmegaCurves(s.Omega);
            }

            void CheckDofs()
            {
                DofFeature[] dofs = _set.Dofs;
                if (dofs.Length == 0) throw Fail("the set has no DOFs", "dofs");
                bool logMap = _set.Skeleton.RotationMode == RotationMode.LogMap;
                var names = new HashSet<string>(StringComparer.Ordinal);
                _dofBound = new double[dofs.Length];
                for (int d = 0; d < dofs.Length; d++)
                {
                    string name = dofs[d].Name ?? "";
                    if (name.Length == 0) throw Fail("a DOF needs a name", "dofs", d, "name");
                    if (!names.Add(name)) throw Fail($"DOF name '{ErrorText.Cut(name)}' appears twice", "dofs", d, "name");
                    if (logMap ? IsEulerName(name) : IsLogMapName(name))
                        throw Fail($"DOF '{ErrorText.Cut(name)}' is {(logMap ? "an Euler channel" : "a log-map component")} but skeleton.rotationMode is '{SetModeWords.Rotation.Word(_set.Skeleton.RotationMode)}'", "dofs", d, "name");
                    _dofBound[d] = IsRotationDof(name) ? MaxRotationDegrees : MaxLinear;
                    Range(dofs[d].Weight, 0, MaxWeight, "", "dofs", d, "weight");
                    // Cues at omega Hz over the clip: more than one per frame is no longer a spline through cues.
                    Range(dofs[d].Omega, 0, _set.Source.FrameRate, "Hz (at most fps)", "dofs", d, "omega");
                }
            }

            void CheckNeutral()
            {
                SecondaryFeatureSet s = _set;
                ChosenNeutral n = s.Neutral;
                if (n.FrameCount < 0 || n.FrameCount > BvhReader.MaxFrames)
                    throw Fail($"neutralFrames is {n.FrameCount}; it must be 0..{BvhReader.MaxFrames}", "neutralFrames");
                if (n.Signals.Length > 0) Matrix(n.Signals, n.FrameCount, false, "neutralSignals");
                // Without a cycle form, applying aligns a target to the stored neutral through the warp path: both must be there.
                bool warpUsed = s.Cycle == null || s.Settings.Alignment == AlignmentMode.Cotw;
                if (s.Cycle == null && n.Signals.Length < 2)
                    throw Fail("a set without a cycle form needs the neutral's signals (at least 2 frames) to be applied", "neutralSignals");
                // Every full set carries its warp (`apply --alignment cotw` uses it even on a gait set); a compact gait set none.
                double[] warp = n.WarpPath;
                if (warp.Length == 0 && SfSetWriteOptions.CycleFormCarries(s)) return;
                if (warp.Length != s.Source.FrameCount)
                    throw Fail($"expected {s.Source.FrameCount} entries (one per frame), found {warp.Length}", "warpPath");
                double last = Math.Max(0, n.FrameCount - 1);
                for (int f = 0; f < warp.Length; f++)
                {
                    Range(warp[f], -Epsilon, last + Epsilon, $"(a frame of the {n.FrameCount}-frame neutral)", "warpPath", f);
                    // Phase-aligned sets wrap back by a neutral cycle; a CoTW warp never runs backwards.
                    if (warpUsed && f > 0 && warp[f] < warp[f - 1])
                        throw Fail($"the warp path runs backwards ({N(warp[f - 1])} then {N(warp[f])}): it must not decrease", "warpPath", f);
                }
            }

            void CheckCycle(CycleForm c)
            {
                if (c.Movement == null) throw Fail("missing", "cycle", "movement");
                if (c.Samples < 4) throw Fail($"a cycle form needs at least 4 phase samples, found {c.Samples}", "cycle", "movement");
                Matrix(c.Movement, c.Samples, true, "cycle", "movement");
                Matrix(c.Posture, c.Samples, true, "cycle", "posture");
                Range(c.StylePeriodSeconds, MinPeriodSeconds, MaxPeriodSeconds, "s", "cycle", "stylePeriodSeconds");
                Range(c.NeutralPeriodSeconds, MinPeriodSeconds, MaxPeriodSeconds, "s", "cycle", "neutralPeriodSeconds");
                Range(c.Cycles, 0, BvhReader.MaxFrames, "", "cycle", "cycles");
            }

            // The residual plays only next to a cycle form (the gait path); its rows are the kept DOFs' values.
            void CheckResidual(MovementResidual r)
            {
                if (r.Dofs == null || r.Values == null || Array.IndexOf(r.Values, null) >= 0) throw Fail("dofs and values are both needed", "movementResidual");
                if (_set.Cycle == null) throw Fail("a movement residual needs a cycle form (it plays beside it)", "movementResidual");
                for (int k = 0; k < r.Dofs.Length; k++)
                    if (r.Dofs[k] < 0 || r.Dofs[k] >= _set.Dofs.Length || (k > 0 && r.Dofs[k] <= r.Dofs[k - 1]))
                        throw Fail($"DOF index {r.Dofs[k]} must lie in 0..{_set.Dofs.Length - 1} and increase", "movementResidual", "dofs", k);
                if (r.Values.Length < 2 || r.Values.Length > BvhReader.MaxFrames)
                    throw Fail($"{r.Values.Length} frames; a residual needs 2..{BvhReader.MaxFrames}", "movementResidual", "values");
                for (int f = 0; f < r.Values.Length; f++)
                {
                    if (r.Values[f].Length != r.Dofs.Length)
                        throw Fail($"row {f} has {r.Values[f].Length} values, expected {r.Dofs.Length} (one per kept DOF)", "movementResidual", "values", f);
                    for (int k = 0; k < r.Dofs.Length; k++)
                    {
                        double v = r.Values[f][k], bound = _dofBound[r.Dofs[k]];
                        if (!(Math.Abs(v) <= bound))
                            throw Fail($"{N(v)} for DOF '{ErrorText.Cut(_set.Dofs[r.Dofs[k]].Name)}' is outside -{N(bound)}..{N(bound)}", "movementResidual", "values", f, k);
                    }
                }
            }

            void CheckSkeleton()
            {
                SkeletonDescription k = _set.Skeleton;
                if (k.Joints == null || k.Parents == null || k.Channels == null || k.Offsets == null || k.Reference == null)
                    throw Fail("joints, parents, channels, offsets and reference are all needed", "skeleton");
                int n = k.Joints.Length;
                // Humanoid sets hold muscles, which need no skeleton; joint rotations do.
                if (n == 0 && Array.Exists(_set.Dofs, d => IsRotationDof(d.Name)))
                    throw Fail("the skeleton has no joints, but the DOFs are joint rotations", "skeleton", "joints");
                if (k.Parents.Length != n || k.Channels.Length != n || k.Reference.Length != n || (k.Offsets.Length != n && k.Offsets.Length != 0))
                    throw Fail($"joints, parents, channels, offsets and reference must all have {n} entries", "skeleton");
                var names = new HashSet<string>(StringComparer.Ordinal);
                for (int j = 0; j < n; j++)
                {
                    string name = k.Joints[j] ?? "";
                    if (name.Length == 0 || name != name.Trim() || name.IndexOfAny(BvhReader.UnwritableNameChars) >= 0)
                        throw Fail($"joint name '{ErrorText.Cut(name)}' is empty or holds surrounding spaces, braces or control characters", "skeleton", "joints", j);
                    if (!names.Add(name)) throw Fail($"joint name '{ErrorText.Cut(name)}' appears twice", "skeleton", "joints", j);
                    if (k.Parents[j] < -1 || k.Parents[j] >= j)
                        throw Fail($"parent {k.Parents[j]} of joint {j} must be -1 or an earlier joint (parents first)", "skeleton", "parents", j);
                    CheckChannels(k.Channels[j], j);
                    if (k.Offsets.Length > 0) Vector(k.Offsets[j], 3, MaxLinear, "skeleton", "offsets", j);
                    double[] q = k.Reference[j];
                    Vector(q, 4, 1 + UnitTolerance, "skeleton", "reference", j);
                    double norm = Math.Sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                    if (!(Math.Abs(norm - 1) <= UnitTolerance))
                        throw Fail($"reference rotation has norm {N(norm)}; it must be a unit quaternion", "skeleton", "reference", j);
                }
                if (k.MotionRoot != null && k.MotionRoot.Length > 0 && !names.Contains(k.MotionRoot))
                    throw Fail($"motion root '{ErrorText.Cut(k.MotionRoot)}' is not one of the skeleton's joints", "skeleton", "motionRoot");
            }

            void CheckChannels(string[] channels, int joint)
            {
                if (channels == null) throw Fail("missing", "skeleton", "channels", joint);
                if (channels.Length > 6) throw Fail($"{channels.Length} channels; a joint has at most 6", "skeleton", "channels", joint);
                for (int c = 0; c < channels.Length; c++)
                {
                    if (channels[c] == null) throw Fail("missing", "skeleton", "channels", joint, c);
                    if (!Enum.TryParse(channels[c], false, out ChannelKind kind) || !Enum.IsDefined(typeof(ChannelKind), kind) || kind.ToString() != channels[c])
                        throw Fail($"'{ErrorText.Cut(channels[c])}' is not a BVH channel (Xposition .. Zrotation)", "skeleton", "channels", joint, c);
                    for (int p = 0; p < c; p++)
                        if (channels[p] == channels[c]) throw Fail($"channel {channels[c]} is listed twice", "skeleton", "channels", joint, c);
                }
            }

            void CheckSettings()
            {
                ExtractionSettings st = _set.Settings;
                if (st.CotwSegmentFrames < 0 || st.CotwSegmentFrames > BvhReader.MaxFrames)
                    throw Fail($"cotwSegmentFrames is {st.CotwSegmentFrames}; it must be 0..{BvhReader.MaxFrames}", "settings", "cotwSegmentFrames");
                if (st.CotwSlackFrames < 0 || st.CotwSlackFrames > BvhReader.MaxFrames)
                    throw Fail($"cotwSlackFrames is {st.CotwSlackFrames}; it must be 0..{BvhReader.MaxFrames}", "settings", "cotwSlackFrames");
                if (!(st.PostureSmoothing > 0 && st.PostureSmoothing <= 1))
                    throw Fail($"postureSmoothing is {N(st.PostureSmoothing)}; Eq. 13's r lies in (0, 1]", "settings", "postureSmoothing");
                if (!(st.OmegaTolerance >= 0 && st.OmegaTolerance <= 1))
                    throw Fail($"omegaTolerance is {N(st.OmegaTolerance)}; a correlation difference lies in [0, 1]", "settings", "omegaTolerance");
            }

            void CheckOmegaCurves(OmegaCurves w)
            {
                if (w.OmegaHz == null || w.J == null || w.JSeq == null || Array.IndexOf(w.J, null) >= 0) throw Fail("omegaHz, j and jSeq are all needed", "omegaCurves");
                for (int i = 0; i < w.OmegaHz.Length; i++) Range(w.OmegaHz[i], 0, _set.Source.FrameRate, "Hz", "omegaCurves", "omegaHz", i);
                for (int d = 0; d < w.J.Length; d++)
                    for (int i = 0; i < w.J[d].Length; i++) Finite(w.J[d][i], "omegaCurves", "j", d, i);
                for (int i = 0; i < w.JSeq.Length; i++) Finite(w.JSeq[i], "omegaCurves", "jSeq", i);
            }

            /// <summary>rows x DOFs, every value finite and within its DOF's bound (features) or the linear bound (raw signals).</summary>
            void Matrix(double[][] m, int rows, bool features, string key, string? subKey = null)
            {
                object[] at = subKey == null ? new object[] { key } : new object[] { key, subKey };
                if (m == null) throw Fail("missing", at);
                if (m.Length != rows) throw Fail($"expected {rows} rows, found {m.Length}", at);
                int dofs = _set.Dofs.Length;
                for (int r = 0; r < m.Length; r++)
                {
                    if (m[r] == null) throw Fail("row missing", Append(at, r));
                    if (m[r].Length != dofs) throw Fail($"row {r} has {m[r].Length} values, expected {dofs} (one per DOF)", Append(at, r));
                    for (int d = 0; d < dofs; d++)
                    {
                        double v = m[r][d], bound = features ? _dofBound[d] : Math.Max(MaxRotationDegrees, MaxLinear);
                        if (!(Math.Abs(v) <= bound))
                            throw Fail($"{N(v)} for DOF '{ErrorText.Cut(_set.Dofs[d].Name)}' is outside -{N(bound)}..{N(bound)}", Append(Append(at, r), d));
                    }
                }
            }

            void Row(double[] values, string key)
            {
                if (values == null) throw Fail("missing", key);
                if (values.Length != _set.Dofs.Length) throw Fail($"expected {_set.Dofs.Length} values (one per DOF), found {values.Length}", key);
                for (int d = 0; d < values.Length; d++)
                    if (!(Math.Abs(values[d]) <= _dofBound[d]))
                        throw Fail($"{N(values[d])} for DOF '{ErrorText.Cut(_set.Dofs[d].Name)}' is outside -{N(_dofBound[d])}..{N(_dofBound[d])}", key, d);
            }

            void Vector(double[] v, int length, double bound, params object[] at)
            {
                if (v == null) throw Fail("missing", at);
                if (v.Length != length) throw Fail($"expected {length} numbers, found {v.Length}", at);
                for (int i = 0; i < v.Length; i++)
                    if (!(Math.Abs(v[i]) <= bound)) throw Fail($"{N(v[i])} is outside -{N(bound)}..{N(bound)}", Append(at, i));
            }

            void Range(double v, double min, double max, string unit, params object[] at)
            {
                if (!(v >= min && v <= max))
                    throw Fail($"{N(v)} is outside {N(min)}..{N(max)}{(unit.Length > 0 ? " " + unit : "")}", at);
            }

            void Finite(double v, params object[] at)
            {
                if (double.IsNaN(v) || double.IsInfinity(v)) throw Fail($"{N(v)} is not a finite number", at);
            }

            static object[] Append(object[] at, object next)
            {
                var longer = new object[at.Length + 1];
                Array.Copy(at, longer, at.Length);
                longer[at.Length] = next;
                return longer;
            }

            /// <summary>The error for the value at <paramref name="at"/> (keys and indices), located in the document when there is one.</summary>
            JsonException Fail(string problem, params object[] at)
            {
                var path = new StringBuilder("$");
                foreach (object step in at)
                    if (step is int i) path.Append('[').Append(i.ToString(CultureInfo.InvariantCulture)).Append(']');
                    else path.Append('.').Append((string)step);
                JsonValue? found = _document == null ? null : Locate(_document, at);
                if (found == null) return new JsonException(_source ?? "", 0, 0, path.ToString(), problem);
                JsonException located = found.CreateError(problem);
                return new JsonException(located.SourceName, located.Line, located.Column, path.ToString(), problem);
            }

            /// <summary>The deepest value along <paramref name="at"/> that the document has (defaults are not in it).</summary>
            static JsonValue? Locate(JsonValue document, object[] at)
            {
                JsonValue here = document;
                foreach (object step in at)
                {
                    JsonValue? next = null;
                    if (step is int i) { if (here.Kind == JsonKind.Array && i < here.Items.Count) next = here.Items[i]; }
                    else if (here.Kind == JsonKind.Object && here.TryGet((string)step, out JsonValue? v)) next = v;
                    if (next == null) break;
                    here = next;
                }
                return here;
            }
        }
    }
}

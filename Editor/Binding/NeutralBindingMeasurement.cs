using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Authoring.Sampling;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Measures a neutral clip into a <see cref="StyleNeutralBinding"/>: reads the clip once (curves need <c>AnimationUtility</c>, so this
    /// runs in the editor) and stores what the <see cref="StylePlayer"/> would otherwise have to assume at run time:
    /// the gait phase (humanoid foot IK goal heights, <see cref="HumanoidGait"/>), the foot contacts (the goals' height
    /// and speed, <see cref="GoalContacts"/>) and, for each non-cyclic SF set given, the CoTW alignment of the set to the
    /// clip (<see cref="ClipAlignment"/>). Thin: the measuring is Core's.
    /// </summary>
    public static class NeutralBindingMeasurement
    {
        /// <summary>The Project window's menu item (on selected AnimationClips; selected SF sets are aligned too).</summary>
        public const string MenuPath = "Assets/Motion Style/Measure Neutral Clip";
        /// <summary>Undo label of a measurement.</summary>
        public const string UndoName = "Measure Neutral Clip";
        /// <summary>Added to the clip's name to name the asset ("Walk Binding.asset").</summary>
        public const string NameSuffix = " Binding";
        /// <summary>Rate phase and contacts are sampled at, Hz (the analysis rate).</summary>
        public const double DefaultSampleRate = 60;

        const string LeftGoal = "LeftFootT", RightGoal = "RightFootT", BodyPosition = "RootT", BodyRotation = "RootQ";
        const double InPlaceSpeed = 0.1; // body units per second (about 10 cm/s): slower than this, the clip walks in place

        /// <summary>
        /// Measures <paramref name="clip"/> into <paramref name="binding"/> (in memory; not saved): phase and contacts at
        /// <paramref name="sampleRate"/>, and the alignment of every set of <paramref name="sets"/> that plays on the
        /// clip's time (cyclic sets play by gait phase and need none). Alignments already stored for other sets are
        /// recomputed too, so measuring again never leaves a stale one. What could not be measured is said in <paramref name="notes"/>.
        /// </summary>
        /// <exception cref="ArgumentException">The clip cannot be read, plays mirrored or with a cycle offset (<see cref="RejectPlaybackSettings"/>), or the rate is out of range.</exception>
        public static void Measure(StyleNeutralBinding binding, AnimationClip clip, IReadOnlyList<StyleFeatureSet> sets, double sampleRate, List<string> notes)
        {
            if (binding == null) throw new ArgumentNullException(nameof(binding));
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            notes ??= new List<string>();
            RejectPlaybackSettings(clip);
            var toAlign = new List<StyleFeatureSet>();
            if (sets != null)
                foreach (StyleFeatureSet s in sets)
                    if (s != null && !toAlign.Contains(s)) toAlign.Add(s);
            for (int i = 0; i < binding.AlignmentCount; i++)
            {
                StyleFeatureSet s = binding.GetAlignedSet(i);
                if (s != null && !toAlign.Contains(s)) toAlign.Add(s);
            }

            bool humanoid = ClipSampler.ResolveRig(clip, RigType.Auto) == RigType.Humanoid;
            double[] phase = null;
            FootContacts contacts = null;
            TravelDirection travel = TravelDirection.Forward;
            if (humanoid) MeasureHumanoid(clip, sampleRate, notes, out phase, out contacts, out travel);
            else notes.Add("Generic clip: phase and contacts are measured from humanoid foot IK goals only; the player uses the sets' reference contacts, or assumes them from the gait phase.");
            binding.SetClipData(clip, sampleRate, phase, contacts);
            binding.SetTravel(travel);

            binding.ClearAlignments();
            foreach (StyleFeatureSet set in toAlign)
            {
                try
                {
                    double[] frames = Alignment(set, clip, humanoid, notes);
                    if (frames != null) binding.SetAlignment(set, frames);
                }
                catch (Exception e) when (e is ArgumentException || e is InvalidOperationException)
                {
                    notes.Add($"'{set.name}' was not aligned: {e.Message}");
                }
            }
        }

        /// <summary>
        /// Measures <paramref name="clip"/> and saves the binding: <paramref name="existing"/> (an asset) is updated in place,
        /// keeping its references; otherwise a new asset "&lt;clip&gt; Binding.asset" (unique) is written in
        /// <paramref name="folder"/>, or next to the clip when null. Updating is undoable; a new asset is created through
        /// the AssetDatabase only (RegisterCreatedObjectUndo is for scene objects: undo would leave the file on disk).
        /// </summary>
        /// <exception cref="ArgumentException">The clip cannot be read, or the folder is not under Assets/.</exception>
        public static StyleNeutralBinding MeasureToAsset(AnimationClip clip, IReadOnlyList<StyleFeatureSet> sets, StyleNeutralBinding existing,
            string folder, List<string> notes)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (existing != null && AssetDatabase.Contains(existing))
            {
                Undo.RecordObject(existing, UndoName);
                Measure(existing, clip, sets, DefaultSampleRate, notes);
                EditorUtility.SetDirty(existing);
                return existing;
            }
            var created = ScriptableObject.CreateInstance<StyleNeutralBinding>();
            try
            {
                Measure(created, clip, sets, DefaultSampleRate, notes);
                string dir = StyleSetAssets.EnsureFolder(folder ?? FolderOf(clip));
                string path = AssetNaming.UniquePath(dir, clip.name + NameSuffix, ".asset", StyleSetAssets.ExistsInProject);
                AssetDatabase.CreateAsset(created, path);
            }
            catch
            {
                Object.DestroyImmediate(created);
                throw;
            }
            return created;
        }

        /// <summary>
        /// The binding is measured from the clip's raw curves, but an <c>AnimationClipPlayable</c> plays the clip with its
        /// import settings: Mirror swaps left and right (contacts), Cycle Offset shifts the phase. Rather than store a
        /// binding that disagrees with what plays, clips using either are refused, saying which and how to fix it.
        /// </summary>
        /// <exception cref="ArgumentException">The clip is mirrored or has a cycle offset.</exception>
        public static void RejectPlaybackSettings(AnimationClip clip)
        {
            AnimationClipSettings s = AnimationUtility.GetAnimationClipSettings(clip);
            var used = new List<string>();
            if (s.mirror) used.Add("Mirror");
            if (s.cycleOffset != 0f) used.Add("Cycle Offset " + s.cycleOffset.ToString("0.###", CultureInfo.InvariantCulture));
            if (used.Count > 0)
                throw new ArgumentException($"Clip '{clip.name}' plays with {string.Join(" and ", used)} (its import settings), but a neutral binding is measured " +
                    "from the raw curves, so its phase and foot contacts would not match what plays. Turn those settings off for the neutral clip " +
                    "(or measure a copy without them).", nameof(clip));
        }

        /// <summary>The first binding asset in the project measured from <paramref name="clip"/>, or null.</summary>
        public static StyleNeutralBinding FindExisting(AnimationClip clip)
        {
            if (clip == null) return null;
            foreach (string guid in AssetDatabase.FindAssets("t:" + nameof(StyleNeutralBinding)))
            {
                var binding = AssetDatabase.LoadAssetAtPath<StyleNeutralBinding>(AssetDatabase.GUIDToAssetPath(guid));
                if (binding != null && binding.Clip == clip) return binding;
            }
            return null;
        }

        /// <summary>The folder a clip's asset (or the model file holding it) is in; "Assets" when it is not under Assets/.</summary>
        public static string FolderOf(Object asset)
        {
            string path = asset != null ? AssetDatabase.GetAssetPath(asset) : null;
            string dir = string.IsNullOrEmpty(path) ? "" : (Path.GetDirectoryName(path) ?? "").Replace('\\', '/');
            return AssetNaming.IsUnderAssets(dir) ? dir : "Assets";
        }

        [MenuItem(MenuPath, false, 1100)]
        static void MeasureSelection()
        {
            AnimationClip[] clips = Selection.GetFiltered<AnimationClip>(SelectionMode.Assets);
            StyleFeatureSet[] sets = Selection.GetFiltered<StyleFeatureSet>(SelectionMode.Assets);
            Undo.IncrementCurrentGroup();
            int group = Undo.GetCurrentGroup();
            Undo.SetCurrentGroupName(UndoName);
            var measured = new List<Object>();
            foreach (AnimationClip clip in clips)
            {
                var notes = new List<string>();
                try
                {
                    StyleNeutralBinding binding = MeasureToAsset(clip, sets, FindExisting(clip), null, notes);
                    measured.Add(binding);
                    Debug.Log(Summary(binding, notes));
                }
                catch (ArgumentException e)
                {
                    Debug.LogError($"Motion Style: could not measure a binding from '{clip.name}': {e.Message}", clip);
                }
            }
            Undo.CollapseUndoOperations(group);
            if (measured.Count == 0) return;
            AssetDatabase.SaveAssets();
            Selection.objects = measured.ToArray();
        }

        [MenuItem(MenuPath, true)]
        static bool CanMeasureSelection() => Selection.GetFiltered<AnimationClip>(SelectionMode.Assets).Length > 0;

        /// <summary>One line saying what a measurement stored, then its notes.</summary>
        public static string Summary(StyleNeutralBinding binding, List<string> notes)
        {
            string text = $"Motion Style: '{AssetDatabase.GetAssetPath(binding)}' for clip '{binding.ClipName}': " +
                          (binding.HasPhase ? $"phase {binding.PhaseSampleCount} samples" : "no phase") + ", " +
                          (binding.HasContacts ? $"contacts {binding.ContactFrameCount} frames" : "no contacts") + ", " +
                          $"{binding.AlignmentCount} alignment(s).";
            if (notes != null && notes.Count > 0) text += "\n" + string.Join("\n", notes);
            return text;
        }

        // Phase from the goal heights, contacts from the goals in the clip's space (goals are stored relative to the body).
        static void MeasureHumanoid(AnimationClip clip, double rate, List<string> notes, out double[] phase, out FootContacts contacts, out TravelDirection travel)
        {
            phase = null;
            contacts = null;
            travel = TravelDirection.Forward;
            Dictionary<string, EditorCurveBinding> curves = AnimatorCurves(clip);
            double[] times = SamplingGrid.Times(clip.length, rate);
            Vec3[] left = Vector(clip, curves, LeftGoal, times), right = Vector(clip, curves, RightGoal, times);
            if (left == null || right == null)
            {
                notes.Add("No foot IK goal curves (LeftFootT, RightFootT): phase and contacts are not measured.");
                return;
            }
            var leftY = new double[times.Length];
            var rightY = new double[times.Length];
            for (int f = 0; f < times.Length; f++) { leftY[f] = left[f].Y; rightY[f] = right[f].Y; }
            GaitPhase gait = HumanoidGait.PhaseFromGoalHeights(leftY, rightY, rate);
            if (gait != null) phase = BindingSamples.PhaseAtEvenTimes(gait.Phase, clip.length, rate);
            else notes.Add("The feet show no alternating steps: not a gait, so no phase (the player assumes Cycles Per Play).");

            Vec3[] body = Vector(clip, curves, BodyPosition, times);
            Quat[] rotation = Rotation(clip, curves, BodyRotation, times);
            Vec3 net = body != null ? body[body.Length - 1] - body[0] : Vec3.Zero;
            bool moves = body != null && clip.length > 0 && Math.Sqrt(net.X * net.X + net.Z * net.Z) / clip.length > InPlaceSpeed;
            if (body != null && rotation != null) travel = Travel(Samples(body, rotation, clip.length), notes);
            if (!moves) notes.Add("The clip walks in place (no horizontal root motion): contacts are found by foot height alone.");
            contacts = GoalContacts.Detect(GoalContacts.ToWorld(left, body, rotation), GoalContacts.ToWorld(right, body, rotation), rate, null, moves);
            if (contacts.Left.ContactFrameCount == 0 || contacts.Right.ContactFrameCount == 0)
                notes.Add("A foot is never planted by the thresholds: check the clip's foot IK goals.");
        }

        /// <summary>
        /// Which way a humanoid <paramref name="clip"/> travels relative to its facing, from its body position and
        /// rotation curves sampled at <paramref name="rate"/>; forward when it has none. A direction other than forward is
        /// said in <paramref name="notes"/>.
        /// </summary>
        internal static TravelDirection MeasureTravel(AnimationClip clip, double rate, List<string> notes)
        {
            TravelSamples samples = TravelSamplesOf(clip, rate);
            return samples != null ? Travel(samples, notes) : TravelDirection.Forward;
        }

        /// <summary>
        /// The humanoid body's path and facing of <paramref name="clip"/> sampled at <paramref name="rate"/>, what the
        /// extraction measures a set's direction from (as it does this binding's); null without body curves.
        /// </summary>
        internal static TravelSamples TravelSamplesOf(AnimationClip clip, double rate)
        {
            Dictionary<string, EditorCurveBinding> curves = AnimatorCurves(clip);
            double[] times = SamplingGrid.Times(clip.length, rate);
            Vec3[] body = Vector(clip, curves, BodyPosition, times);
            Quat[] rotation = Rotation(clip, curves, BodyRotation, times);
            return body != null && rotation != null ? Samples(body, rotation, clip.length) : null;
        }

        // The body's travel in its own heading frame (TravelDirections, the core's one classifier). Unity is left-handed:
        // the humanoid body faces q(+Z) with its left at q(-X); body positions are in metres (human scale), the
        // classifier's threshold in cm.
        static TravelSamples Samples(Vec3[] body, Quat[] rotation, double seconds)
        {
            var path = new Vec3[body.Length];
            var facing = new Vec3[body.Length];
            var left = new Vec3[body.Length];
            for (int f = 0; f < body.Length; f++)
            {
                path[f] = body[f] * 100;
                facing[f] = rotation[f].Rotate(Vec3.UnitZ);
                left[f] = -rotation[f].Rotate(Vec3.UnitX);
            }
            return new TravelSamples(path, facing, left, seconds);
        }

        static TravelDirection Travel(TravelSamples samples, List<string> notes)
        {
            TravelDirection d = samples.Classify(out double angle);
            if (d != TravelDirection.Forward) notes.Add($"The clip travels {TravelDirections.Name(d)} ({angle:0} degrees from its facing).");
            return d;
        }

        // The clip's frame for each of the set's frames by CoTW (what the player's timeline path reads as it is), or null when the set plays by gait phase or cannot be aligned.
        static double[] Alignment(StyleFeatureSet set, AnimationClip clip, bool humanoid, List<string> notes)
        {
            SecondaryFeatureSet core = set.ToFeatureSet();
            if (StyleTable.PlaysByPhase(core))
            {
                notes.Add($"'{set.name}' is cyclic: it plays by gait phase and needs no alignment.");
                return null;
            }
            if (core.Neutral.Signals.Length < 2)
            {
                notes.Add($"'{set.name}' holds no neutral signals to align to: it is stretched over the clip.");
                return null;
            }
            DofMatrix dofs = SampleForSet(core, clip, humanoid);
            var index = new Dictionary<string, int>(StringComparer.Ordinal);
            for (int d = 0; d < dofs.DofCount; d++) index[dofs.Names[d]] = d;
            var signals = new double[core.DofCount][];
            int missing = 0;
            for (int d = 0; d < signals.Length; d++)
            {
                if (index.TryGetValue(core.Dofs[d].Name, out int k)) signals[d] = dofs.Signals[k];
                else { signals[d] = new double[dofs.FrameCount]; missing++; } // constant: weight 0 and correlation 0 in CoTW
            }
            if (missing == signals.Length) throw new ArgumentException("the clip shares no DOF with the set (another rig?).");
            if (missing > 0) notes.Add($"'{set.name}': {missing} of its DOFs are not in the clip and are left out of the alignment.");
            return ClipAlignment.TargetFramesOfStyleFrames(core, signals);
        }

        // The clip's DOFs at the set's rate, encoded as the set's were (generic bones from the set's references).
        static DofMatrix SampleForSet(SecondaryFeatureSet set, AnimationClip clip, bool humanoid)
        {
            if (humanoid) return ClipSampler.SampleHumanoid(clip, ClipSampler.HumanoidLayout(BodyPartWeights.Gait(), true), set.Source.FrameRate).Dofs;
            BoneRotationSet rotations = ClipSampler.SampleBoneRotations(clip, set.Source.FrameRate, true, null);
            Dictionary<string, Quat> references = GenericDofEncoding.FirstFrameRotations(rotations);
            foreach (var r in GenericDofEncoding.ReferencesOf(set.Skeleton)) references[r.Key] = r.Value;
            return GenericDofEncoding.Encode(rotations, references, BodyPartWeights.Gait());
        }

        static Dictionary<string, EditorCurveBinding> AnimatorCurves(AnimationClip clip)
        {
            var map = new Dictionary<string, EditorCurveBinding>(StringComparer.Ordinal);
            foreach (EditorCurveBinding b in AnimationUtility.GetCurveBindings(clip))
                if (b.type == typeof(Animator) && string.IsNullOrEmpty(b.path) && !map.ContainsKey(b.propertyName)) map.Add(b.propertyName, b);
            return map;
        }

        // "<name>.x/.y/.z" sampled at the times; null unless all three curves exist.
        static Vec3[] Vector(AnimationClip clip, Dictionary<string, EditorCurveBinding> curves, string name, double[] times)
        {
            double[][] c = Components(clip, curves, name, times, "x", "y", "z");
            return c != null ? GoalContacts.Path(c[0], c[1], c[2]) : null;
        }

        static Quat[] Rotation(AnimationClip clip, Dictionary<string, EditorCurveBinding> curves, string name, double[] times)
        {
            double[][] c = Components(clip, curves, name, times, "x", "y", "z", "w");
            if (c == null) return null;
            var q = new Quat[times.Length];
            for (int f = 0; f < q.Length; f++)
            {
                var r = new Quat(c[3][f], c[0][f], c[1][f], c[2][f]);
                q[f] = Quat.Dot(r, r) > 1e-12 ? r.Normalized() : Quat.Identity;
            }
            return q;
        }

        static double[][] Components(AnimationClip clip, Dictionary<string, EditorCurveBinding> curves, string name, double[] times, params string[] axes)
        {
            var result = new double[axes.Length][];
            for (int a = 0; a < axes.Length; a++)
            {
                string property = name + "." + axes[a];
                if (!curves.TryGetValue(property, out EditorCurveBinding binding)) return null;
                result[a] = new double[times.Length];
                ClipSampler.Evaluate(AnimationUtility.GetEditorCurve(clip, binding), times, result[a], clip, property);
            }
            return result;
        }
    }
}

using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Authoring.Sampling;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using UnityEditor;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Reads AnimationClips into DOF matrices at the analysis rate (thin: the naming, weighting and rotation encoding live
    /// in Core.Authoring). Humanoid clips through their muscle curves (the muscle list is <c>HumanTrait.MuscleName</c>,
    /// whose length is <c>HumanTrait.MuscleCount</c>) plus the root height "RootT.y"; generic clips through their bones'
    /// rotation curves ("m_LocalRotation.*" or "localEulerAnglesRaw.*") as rotation vectors relative to a reference.
    /// </summary>
    public static class ClipSampler
    {
        /// <summary>
        /// The rig a clip is read as: <paramref name="requested"/> unless Auto, then humanoid for humanoid motion (or a clip
        /// with muscle curves), generic otherwise.
        /// </summary>
        public static RigType ResolveRig(AnimationClip clip, RigType requested)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (requested != RigType.Auto) return requested;
            return clip.isHumanMotion || HasMuscleCurves(clip) ? RigType.Humanoid : RigType.Generic;
        }

        /// <summary>True when the clip animates at least one humanoid muscle (as opposed to root motion or Animator parameters only).</summary>
        public static bool HasMuscleCurves(AnimationClip clip)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            var muscles = new HashSet<string>(HumanTrait.MuscleName, StringComparer.Ordinal);
            foreach (EditorCurveBinding b in AnimationUtility.GetCurveBindings(clip))
                if (b.type == typeof(Animator) && string.IsNullOrEmpty(b.path) && muscles.Contains(HumanoidCurveNames.MuscleNameOf(b.propertyName)))
                    return true;
            return false;
        }

        /// <summary>The humanoid DOF layout for the running Unity's muscle list.</summary>
        public static DofSpec[] HumanoidLayout(BodyPartWeights weights, bool includeRootHeight)
        {
            string[] muscles = HumanTrait.MuscleName;
            if (muscles.Length != HumanTrait.MuscleCount)
                throw new InvalidOperationException($"HumanTrait lists {muscles.Length} muscle names for {HumanTrait.MuscleCount} muscles.");
            return HumanoidDofLayout.Create(muscles, weights, includeRootHeight);
        }

        /// <summary>A humanoid clip's muscles (and root height) at <paramref name="frameRate"/> Hz, weighted by body part.</summary>
        /// <exception cref="ArgumentException">The clip has no muscle curves, or its length is absurd.</exception>
        public static SampledClip SampleHumanoid(AnimationClip clip, DofSpec[] layout, double frameRate)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (layout == null) throw new ArgumentNullException(nameof(layout));
            var notes = new List<string>();
            Dictionary<string, EditorCurveBinding> byMuscle = AnimatorCurves(clip);
            double[] times = SamplingGrid.Times(clip.length, frameRate);
            var names = new string[layout.Length];
            var weights = new double[layout.Length];
            var signals = new double[layout.Length][];
            int found = 0;
            var missing = new List<string>();
            for (int d = 0; d < layout.Length; d++)
            {
                DofSpec spec = layout[d];
                names[d] = spec.Name;
                weights[d] = spec.Weight;
                signals[d] = new double[times.Length];
                string key = HumanoidCurveNames.MuscleNameOf(spec.Attribute);
                if (!byMuscle.TryGetValue(key, out EditorCurveBinding binding)) { missing.Add(spec.Name); continue; }
                if (spec.Name != HumanoidCurveNames.RootHeight) found++;
                Evaluate(AnimationUtility.GetEditorCurve(clip, binding), times, signals[d], clip, spec.Attribute);
            }
            if (found == 0)
                throw new ArgumentException($"Clip '{clip.name}' has no humanoid muscle curves: import it with an Avatar (Rig > Animation Type: Humanoid), or read it as generic.", nameof(clip));
            if (missing.Count > 0) notes.Add($"{missing.Count} muscle curve(s) missing, read as 0: {Shorten(missing)}.");

            GaitPhase phase = null;
            if (byMuscle.TryGetValue(HumanoidCurveNames.LeftFootHeight, out EditorCurveBinding left) &&
                byMuscle.TryGetValue(HumanoidCurveNames.RightFootHeight, out EditorCurveBinding right))
            {
                var l = new double[times.Length];
                var r = new double[times.Length];
                Evaluate(AnimationUtility.GetEditorCurve(clip, left), times, l, clip, HumanoidCurveNames.LeftFootHeight);
                Evaluate(AnimationUtility.GetEditorCurve(clip, right), times, r, clip, HumanoidCurveNames.RightFootHeight);
                phase = HumanoidGait.PhaseFromGoalHeights(l, r, frameRate);
            }
            else notes.Add("No foot IK goal curves: the gait phase is unknown, so the CoTW path is used.");
            return new SampledClip(clip, RigType.Humanoid, new DofMatrix(names, weights, frameRate, signals), phase, null, notes);
        }

        /// <summary>
        /// A generic clip's local bone rotations (complete rotation curves only) and its motion root's local height, at
        /// <paramref name="frameRate"/> Hz.
        /// </summary>
        /// <exception cref="ArgumentException">The clip has no complete bone rotation curves.</exception>
        public static BoneRotationSet SampleBoneRotations(AnimationClip clip, double frameRate, bool includeRootHeight, List<string> notes)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            EditorCurveBinding[] all = AnimationUtility.GetCurveBindings(clip);
            var curves = new List<TransformCurve>();
            var bindings = new Dictionary<string, EditorCurveBinding>(StringComparer.Ordinal);
            foreach (EditorCurveBinding b in all)
            {
                if (b.type != typeof(Transform)) continue;
                curves.Add(new TransformCurve(b.path, b.propertyName));
                bindings[Key(b.path, b.propertyName)] = b;
            }
            double[] times = SamplingGrid.Times(clip.length, frameRate);
            var paths = new List<string>();
            var rotations = new List<Quat[]>();
            var incomplete = new List<string>();
            var sample = new double[4][];
            for (int c = 0; c < 4; c++) sample[c] = new double[times.Length];
            foreach (BoneRotationCurves bone in RotationCurves.Group(curves))
            {
                if (!bone.IsComplete) { incomplete.Add(bone.Path.Length == 0 ? GenericBonePaths.RootLabel : bone.Path); continue; }
                for (int c = 0; c < bone.Properties.Length; c++)
                    Evaluate(AnimationUtility.GetEditorCurve(clip, bindings[Key(bone.Path, bone.Properties[c])]), times, sample[c], clip, bone.Path + "/" + bone.Properties[c]);
                var q = new Quat[times.Length];
                for (int f = 0; f < q.Length; f++)
                    q[f] = bone.Family == RotationFamily.Quaternion
                        ? new Quat(sample[3][f], sample[0][f], sample[1][f], sample[2][f]).Normalized()
                        : RotationCurves.EulerToQuat(sample[0][f], sample[1][f], sample[2][f]);
                paths.Add(bone.Path);
                rotations.Add(q);
            }
            if (incomplete.Count > 0) notes?.Add($"Bones with incomplete rotation curves left out: {Shorten(incomplete)}.");
            if (paths.Count == 0)
                throw new ArgumentException($"Clip '{clip.name}' has no complete bone rotation curves (m_LocalRotation.x/y/z/w or localEulerAnglesRaw.x/y/z).", nameof(clip));

            string heightPath = includeRootHeight ? RotationCurves.RootHeightPath(curves) : null;
            double[] height = null;
            if (heightPath != null)
            {
                foreach (EditorCurveBinding b in all)
                    if (b.type == typeof(Transform) && b.path == heightPath && RotationCurves.IsLocalHeight(b.propertyName))
                    {
                        height = new double[times.Length];
                        Evaluate(AnimationUtility.GetEditorCurve(clip, b), times, height, clip, b.path + "/" + b.propertyName);
                        break;
                    }
                if (height == null) heightPath = null;
            }
            return new BoneRotationSet(clip.name, frameRate, paths.ToArray(), rotations.ToArray(), heightPath, height);
        }

        /// <summary>A generic clip's DOFs: rotation vectors (degrees) from <paramref name="references"/> (or each bone's first frame).</summary>
        public static SampledClip SampleGeneric(AnimationClip clip, double frameRate, BodyPartWeights weights, bool includeRootHeight,
            IReadOnlyDictionary<string, Quat> references)
        {
            var notes = new List<string>();
            BoneRotationSet rotations = SampleBoneRotations(clip, frameRate, includeRootHeight, notes);
            DofMatrix dofs = GenericDofEncoding.Encode(rotations, references, weights);
            notes.Add("Generic rig: the gait phase is not measured, so the CoTW path is used.");
            return new SampledClip(clip, RigType.Generic, dofs, null, rotations, notes);
        }

        /// <summary>The curve bound to the Animator (muscles, root motion, IK goals), keyed by muscle name (finger attributes rewritten).</summary>
        static Dictionary<string, EditorCurveBinding> AnimatorCurves(AnimationClip clip)
        {
            var map = new Dictionary<string, EditorCurveBinding>(StringComparer.Ordinal);
            foreach (EditorCurveBinding b in AnimationUtility.GetCurveBindings(clip))
            {
                if (b.type != typeof(Animator) || !string.IsNullOrEmpty(b.path)) continue;
                string key = HumanoidCurveNames.MuscleNameOf(b.propertyName);
                if (!map.ContainsKey(key)) map.Add(key, b);
            }
            return map;
        }

        /// <summary>Samples a curve at <paramref name="times"/> (seconds) into <paramref name="into"/>; a null curve gives zeros.</summary>
        /// <exception cref="ArgumentException">The curve is not finite somewhere (the message names it and the time).</exception>
        internal static void Evaluate(AnimationCurve curve, double[] times, double[] into, AnimationClip clip, string what)
        {
            for (int f = 0; f < times.Length; f++)
            {
                double v = curve != null ? curve.Evaluate((float)times[f]) : 0;
                if (double.IsNaN(v) || double.IsInfinity(v))
                    throw new ArgumentException($"Curve '{what}' of clip '{clip.name}' is not finite at {times[f]:0.###} s.", nameof(curve));
                into[f] = v;
            }
        }

        static string Key(string path, string property) => path + "\u0001" + property;

        internal static string Shorten(List<string> names)
        {
            const int shown = 6;
            if (names.Count <= shown) return string.Join(", ", names);
            return string.Join(", ", names.GetRange(0, shown)) + $" and {names.Count - shown} more";
        }
    }
}

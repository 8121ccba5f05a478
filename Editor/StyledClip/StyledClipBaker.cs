using System;
using System.Collections.Generic;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using UnityEditor;
using UnityEngine;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Editor
{
    /// <summary>Settings of a styled-clip bake.</summary>
    public sealed class StyledClipSettings
    {
        /// <summary>Style weight w (0 the neutral, 1 as extracted).</summary>
        public double Weight { get; set; } = 1;
        /// <summary>Humanoid: keep the neutral's foot IK goals (retimed) so Foot IK pins the feet. On by default.</summary>
        public bool FootCorrection { get; set; } = true;
        /// <summary>DOF weights the neutral is sampled with (they only matter for CoTW alignment to the set's neutral).</summary>
        public BodyPartWeights Weights { get; set; } = BodyPartWeights.Gait();
    }

    /// <summary>What a styled-clip bake did.</summary>
    public sealed class StyledClipReport
    {
        /// <summary>How the features were mapped: <see cref="AlignmentMode.Phase"/> or <see cref="AlignmentMode.Cotw"/>.</summary>
        public AlignmentMode Alignment { get; internal set; } = AlignmentMode.Phase;
        /// <summary>Output duration over the neutral's.</summary>
        public double TimeScale { get; internal set; } = 1;
        /// <summary>What was carried over unstyled, and how feet are handled.</summary>
        public List<string> Notes { get; } = new List<string>();
    }

    /// <summary>
    /// "Bake styled clip": a new AnimationClip holding a neutral clip with an SF set applied, for users who do not want a
    /// runtime component. The clip is sampled into DOFs, styled by <c>DofTranslator</c> (the translation on DOF
    /// matrices: <c>StyleTranslator</c> needs a BVH skeleton, which Unity clips do not carry) and written back as curves;
    /// every other curve of the neutral (root motion, IK goals, float parameters) is retimed to match.
    /// </summary>
    public static class StyledClipBaker
    {
        /// <summary>Builds the styled clip in memory (not saved: see <see cref="BakeToAsset"/>).</summary>
        /// <exception cref="ArgumentException">The neutral is of another rig than the set, or cannot be read.</exception>
        public static AnimationClip Bake(SecondaryFeatureSet set, AnimationClip neutral, StyledClipSettings settings, StyledClipReport report)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (neutral == null) throw new ArgumentNullException(nameof(neutral));
            settings ??= new StyledClipSettings();
            report ??= new StyledClipReport();
            double rate = set.Source.FrameRate;
            bool humanoid = ClipSampler.ResolveRig(neutral, RigType.Auto) == RigType.Humanoid;
            var options = new DofTranslationOptions { Weight = settings.Weight };

            SampledClip sampled;
            Dictionary<string, Quat> references = null;
            if (humanoid)
                sampled = ClipSampler.SampleHumanoid(neutral, ClipSampler.HumanoidLayout(settings.Weights, true), rate);
            else
            {
                // Measure the neutral's bones from the references the set was measured from (its skeleton), so the
                // offsets add where they were taken; bones the set does not list use the neutral's first frame.
                var notes = new List<string>();
                BoneRotationSet rotations = ClipSampler.SampleBoneRotations(neutral, rate, true, notes);
                references = GenericDofEncoding.FirstFrameRotations(rotations);
                foreach (var r in GenericDofEncoding.ReferencesOf(set.Skeleton)) references[r.Key] = r.Value;
                sampled = new SampledClip(neutral, RigType.Generic, GenericDofEncoding.Encode(rotations, references, settings.Weights), null, rotations, notes);
            }
            // Humanoid clips carry the body's path and rotation (RootT, RootQ): the one direction rule keys what transfers.
            if (humanoid) options.TargetTravel = NeutralBindingMeasurement.MeasureTravel(neutral, rate, report.Notes);
            DofTranslationResult styled = DofTranslator.Apply(set, sampled.Dofs, sampled.Phase, options);
            report.Notes.AddRange(styled.Warnings);
            report.Alignment = styled.Alignment;
            report.TimeScale = styled.TimeScale;
            if (styled.UnstyledDofs.Length > 0) report.Notes.Add($"{styled.UnstyledDofs.Length} DOF(s) of the neutral have no features in the set and play unstyled.");

            // Pose-like curves follow the pose frames (the style's cadence); the ground covered (root motion's
            // horizontal position) follows the path frames (the style's speed), as the runtime's root-motion scale does.
            var sourceSeconds = new double[styled.TargetFrames.Length];
            var pathSeconds = new double[styled.PathFrames.Length];
            for (int i = 0; i < sourceSeconds.Length; i++) sourceSeconds[i] = Math.Min(styled.TargetFrames[i] / rate, neutral.length);
            for (int i = 0; i < pathSeconds.Length; i++) pathSeconds[i] = Math.Min(styled.PathFrames[i] / rate, neutral.length);
            var clip = new AnimationClip { frameRate = neutral.frameRate };
            var written = new HashSet<string>(StringComparer.Ordinal);
            DofMatrix output = styled.Output;

            if (humanoid)
            {
                DofSpec[] layout = ClipSampler.HumanoidLayout(settings.Weights, true);
                var attributeOf = new Dictionary<string, string>(StringComparer.Ordinal);
                foreach (DofSpec spec in layout) attributeOf[spec.Name] = spec.Attribute;
                for (int d = 0; d < output.DofCount; d++)
                {
                    string attribute = attributeOf.TryGetValue(output.Names[d], out string a) ? a : output.Names[d];
                    AnimationUtility.SetEditorCurve(clip, EditorCurveBinding.FloatCurve("", typeof(Animator), attribute), CurveWriting.FromSamples(output.Signals[d], rate));
                    written.Add(Key("", typeof(Animator), attribute));
                }
                if (settings.FootCorrection)
                    report.Notes.Add("Feet: the neutral's foot IK goals are kept (retimed); enable Foot IK on the Animator state to pin the feet where the neutral plants them.");
                else
                    report.Notes.Add("Feet: foot correction is off; the neutral's foot IK goals are left out.");
            }
            else
            {
                Dictionary<string, Quat[]> rotations = GenericDofEncoding.Decode(output, references, out var heights);
                string[] components = { "m_LocalRotation.x", "m_LocalRotation.y", "m_LocalRotation.z", "m_LocalRotation.w" };
                foreach (var bone in rotations)
                {
                    var values = new double[4][];
                    for (int c = 0; c < 4; c++) values[c] = new double[bone.Value.Length];
                    for (int f = 0; f < bone.Value.Length; f++)
                    {
                        Quat q = bone.Value[f];
                        if (f > 0 && Quat.Dot(q, bone.Value[f - 1]) < 0) bone.Value[f] = q = q.Negated(); // continuous signs for curve interpolation
                        values[0][f] = q.X; values[1][f] = q.Y; values[2][f] = q.Z; values[3][f] = q.W;
                    }
                    for (int c = 0; c < 4; c++)
                    {
                        AnimationUtility.SetEditorCurve(clip, EditorCurveBinding.FloatCurve(bone.Key, typeof(Transform), components[c]), CurveWriting.FromSamples(values[c], rate));
                        written.Add(Key(bone.Key, typeof(Transform), components[c]));
                    }
                    // The bone's Euler curves, if the neutral had them, are replaced by the quaternion curves.
                    foreach (string e in new[] { "localEulerAnglesRaw.x", "localEulerAnglesRaw.y", "localEulerAnglesRaw.z" }) written.Add(Key(bone.Key, typeof(Transform), e));
                }
                foreach (var h in heights)
                {
                    AnimationUtility.SetEditorCurve(clip, EditorCurveBinding.FloatCurve(h.Key, typeof(Transform), "m_LocalPosition.y"), CurveWriting.FromSamples(h.Value, rate));
                    written.Add(Key(h.Key, typeof(Transform), "m_LocalPosition.y"));
                }
                report.Notes.Add("Feet: foot correction needs a humanoid (or a BVH skeleton in the CLI); generic clips are baked without it.");
            }

            // Everything else the neutral animates, retimed: root motion, IK goals (humanoid, with foot correction), other properties.
            foreach (EditorCurveBinding b in AnimationUtility.GetCurveBindings(neutral))
            {
                if (written.Contains(Key(b.path, b.type, b.propertyName))) continue;
                if (humanoid && !settings.FootCorrection && IsFootGoal(b)) continue;
                AnimationCurve source = AnimationUtility.GetEditorCurve(neutral, b);
                if (source == null) continue;
                bool ground = b.type == typeof(Animator) && (b.propertyName == "RootT.x" || b.propertyName == "RootT.z");
                AnimationUtility.SetEditorCurve(clip, b, CurveWriting.Retimed(source, ground ? pathSeconds : sourceSeconds, rate));
            }

            AnimationClipSettings clipSettings = AnimationUtility.GetAnimationClipSettings(neutral);
            clipSettings.startTime = 0;
            clipSettings.stopTime = (float)((output.FrameCount - 1) / rate);
            AnimationUtility.SetAnimationClipSettings(clip, clipSettings);
            return clip;
        }

        /// <summary>
        /// Bakes and saves the clip as "&lt;neutral&gt; (&lt;style&gt;).anim" in <paramref name="folder"/> (a unique name). Created
        /// through the AssetDatabase only, not registered with Undo (RegisterCreatedObjectUndo is for scene objects).
        /// </summary>
        public static AnimationClip BakeToAsset(SecondaryFeatureSet set, string styleName, AnimationClip neutral, StyledClipSettings settings, string folder, StyledClipReport report)
        {
            AnimationClip clip = Bake(set, neutral, settings, report);
            string dir = StyleSetAssets.EnsureFolder(folder);
            string path = AssetNaming.BakedClipPath(dir, neutral.name, styleName, StyleSetAssets.ExistsInProject);
            AssetDatabase.CreateAsset(clip, path);
            return clip;
        }

        static bool IsFootGoal(EditorCurveBinding b) =>
            b.type == typeof(Animator) && (b.propertyName.StartsWith("LeftFoot", StringComparison.Ordinal) || b.propertyName.StartsWith("RightFoot", StringComparison.Ordinal))
            && HumanoidCurveNames.IsRootOrGoalCurve(b.propertyName);

        static string Key(string path, Type type, string property) => path + "\u0001" + (type != null ? type.FullName : "") + "\u0001" + property;
    }
}

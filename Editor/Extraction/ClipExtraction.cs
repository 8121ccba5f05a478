using System;
using System.Collections.Generic;
using System.Diagnostics;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Authoring.Sampling;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>An extraction of one stylistic clip: Core's result plus what the sampling noted.</summary>
    public sealed class ClipExtractionResult
    {
        internal ClipExtractionResult(SampledClip style, ExtractionResult result, List<string> notes, double elapsedMs)
        {
            Style = style; Result = result; Notes = notes; ElapsedMs = elapsedMs;
        }

        /// <summary>The sampled stylistic clip.</summary>
        public SampledClip Style { get; }
        /// <summary>Core's extraction result: the SF set, Y, Y_approx and N~ for previews.</summary>
        public ExtractionResult Result { get; }
        /// <summary>The SF set.</summary>
        public SecondaryFeatureSet Set => Result.Set;
        /// <summary>Dropped or constant DOFs and sampling notes.</summary>
        public List<string> Notes { get; }
        /// <summary>Sampling and extraction wall time, milliseconds.</summary>
        public double ElapsedMs { get; }
    }

    /// <summary>Extracts a stylistic clip against a <see cref="SampledNeutrals"/> (sampling here, the method in Core).</summary>
    public static class ClipExtraction
    {
        /// <summary>Samples <paramref name="style"/> and runs <c>FeatureExtractor.Extract</c> against the library's neutrals of the same rig.</summary>
        /// <exception cref="ArgumentException">The clip cannot be read, the library has no neutral of its rig, or the extraction rejects the clips (the message says why).</exception>
        public static ClipExtractionResult Extract(AnimationClip style, SampledNeutrals library)
        {
            if (style == null) throw new ArgumentNullException(nameof(style));
            if (library == null) throw new ArgumentNullException(nameof(library));
            var watch = Stopwatch.StartNew();
            ExtractorSettings settings = library.Settings;
            RigType rig = ClipSampler.ResolveRig(style, settings.Rig);
            IReadOnlyList<SampledClip> neutrals = library.Of(rig);
            if (neutrals.Count == 0)
                throw new ArgumentException($"The neutral library has no {(rig == RigType.Humanoid ? "humanoid" : "generic")} clip to compare '{style.name}' with.", nameof(library));

            SampledClip sampled = rig == RigType.Humanoid
                ? ClipSampler.SampleHumanoid(style, ClipSampler.HumanoidLayout(settings.Weights, settings.IncludeRootHeight), settings.AnalysisRateHz)
                : ClipSampler.SampleGeneric(style, settings.AnalysisRateHz, settings.Weights, settings.IncludeRootHeight, library.GenericReferencesOrNull);

            ExtractionInputs.CheckDuration(sampled.Dofs, style.name);
            var neutralDofs = new DofMatrix[neutrals.Count];
            var names = new string[neutrals.Count];
            var phases = new GaitPhase[neutrals.Count];
            for (int i = 0; i < neutrals.Count; i++)
            {
                neutralDofs[i] = neutrals[i].Dofs;
                names[i] = neutrals[i].Name;
                phases[i] = neutrals[i].Phase;
            }
            ExtractionInputs inputs = ExtractionInputs.Prepare(sampled.Dofs, neutralDofs);
            var notes = new List<string>(sampled.Notes);
            if (inputs.DroppedDofs.Length > 0) notes.Add($"DOFs some neutral lacks, left out: {ClipSampler.Shorten(new List<string>(inputs.DroppedDofs))}.");
            if (inputs.ConstantDofs.Length > 0) notes.Add($"{inputs.ConstantDofs.Length} DOF(s) constant in the style, weight 0.");

            // Ground speeds from the clips' root motion (Motion.averageSpeed, "Modules/Animation/ScriptBindings/
            // Motion.bindings.cs"): they give the set its speed ratio, so a set extracted here covers ground as the CLI's do.
            var neutralVelocities = new (double X, double Z)[neutrals.Count];
            for (int i = 0; i < neutrals.Count; i++) neutralVelocities[i] = (neutrals[i].Clip.averageSpeed.x, neutrals[i].Clip.averageSpeed.z);
            bool moving = GroundSpeeds.TryFromAverageVelocities((style.averageSpeed.x, style.averageSpeed.z), neutralVelocities,
                out double styleSpeed, out double[] neutralSpeeds);
            if (!moving) notes.Add("A clip has no root motion (walks in place): no speed ratio; a translated gait covers ground at its cadence.");
            ExtractionResult result = FeatureExtractor.Extract(inputs.Style, inputs.Neutrals, settings.ToExtractionOptions(), style.name, names, sampled.Phase, phases,
                moving ? styleSpeed : (double?)null, moving ? neutralSpeeds : null,
                rig == RigType.Humanoid ? NeutralBindingMeasurement.TravelSamplesOf(style, settings.AnalysisRateHz) : null);
            notes.AddRange(result.Warnings);
            if (rig == RigType.Generic)
                result.Set.Skeleton = GenericSkeleton(result.Set, sampled, library);
            watch.Stop();
            return new ClipExtractionResult(sampled, result, notes, watch.Elapsed.TotalMilliseconds);
        }

        // The bones of the set's rotation DOFs, parents first, with the references they were measured from.
        static SkeletonDescription GenericSkeleton(SecondaryFeatureSet set, SampledClip style, SampledNeutrals library)
        {
            var bones = new List<string>();
            string heightPath = null;
            foreach (DofFeature d in set.Dofs)
            {
                if (!GenericBonePaths.TryParseDofName(d.Name, out string path, out int component)) continue;
                if (component < 0) { heightPath = path; continue; }
                if (!bones.Contains(path)) bones.Add(path);
            }
            bones.Sort((a, b) =>
            {
                int c = GenericBonePaths.Depth(a).CompareTo(GenericBonePaths.Depth(b));
                return c != 0 ? c : string.CompareOrdinal(a, b);
            });
            var references = library.GenericReferencesOrNull ?? GenericDofEncoding.FirstFrameRotations(style.Rotations);
            return GenericDofEncoding.Describe(bones, references, heightPath);
        }
    }
}

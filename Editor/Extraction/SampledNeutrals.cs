using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Authoring.Sampling;
using MotionStyle.Core.Mathematics;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>
    /// The Unity neutral clips of one extraction run, sampled once into DOF matrices (per rig) and reused for every
    /// stylistic clip; the Unity side of what <c>MotionStyle.Authoring.Extraction.NeutralLibrary</c> is for BVH clips. It
    /// is not built on that type because what it holds differs in kind: an <c>AnimationClip</c> is sampled by the
    /// engine into DOFs (no skeleton for forward kinematics), while the core library prepares a BVH clip's gait phase and
    /// joint rotations from its skeleton. Extraction itself is Core's in both (<c>FeatureExtractor.Extract</c>). Generic neutrals share one reference
    /// per bone: the first generic neutral's first-frame rotation, which every generic clip of the run is measured from
    /// (unless the settings ask for each clip's own first frame).
    /// </summary>
    public sealed class SampledNeutrals
    {
        readonly List<SampledClip> _humanoid = new List<SampledClip>();
        readonly List<SampledClip> _generic = new List<SampledClip>();

        SampledNeutrals(ExtractorSettings settings) { Settings = settings; }

        /// <summary>The settings the clips were sampled with.</summary>
        public ExtractorSettings Settings { get; }
        /// <summary>Reference rotation per bone path for generic clips (empty for humanoid-only libraries, or when each clip uses its first frame).</summary>
        public Dictionary<string, Quat> GenericReferences { get; private set; } = new Dictionary<string, Quat>(StringComparer.Ordinal);
        /// <summary>The humanoid neutrals.</summary>
        public IReadOnlyList<SampledClip> Humanoid => _humanoid;
        /// <summary>The generic neutrals.</summary>
        public IReadOnlyList<SampledClip> Generic => _generic;
        /// <summary>Number of usable neutrals.</summary>
        public int Count => _humanoid.Count + _generic.Count;

        /// <summary>The neutrals of one rig.</summary>
        public IReadOnlyList<SampledClip> Of(RigType rig) => rig == RigType.Humanoid ? _humanoid : _generic;

        /// <summary>
        /// Samples <paramref name="clips"/>; a clip that cannot be read is reported in <paramref name="errors"/> and left out.
        /// <paramref name="progress"/> (may be null) gets the clip name and a fraction and returns true to cancel.
        /// </summary>
        /// <exception cref="OperationCanceledException">The user cancelled.</exception>
        public static SampledNeutrals Sample(IReadOnlyList<AnimationClip> clips, ExtractorSettings settings, List<string> errors, Func<string, float, bool> progress = null)
        {
            if (clips == null) throw new ArgumentNullException(nameof(clips));
            if (settings == null) throw new ArgumentNullException(nameof(settings));
            settings.Validate();
            var library = new SampledNeutrals(settings.Clone());
            DofSpec[] humanoid = null;
            var genericRotations = new List<(AnimationClip clip, BoneRotationSet rotations, List<string> notes)>();
            for (int i = 0; i < clips.Count; i++)
            {
                AnimationClip clip = clips[i];
                if (clip == null) continue;
                if (progress != null && progress("Reading neutral " + clip.name, clips.Count == 0 ? 0 : (float)i / clips.Count))
                    throw new OperationCanceledException();
                try
                {
                    if (ClipSampler.ResolveRig(clip, settings.Rig) == RigType.Humanoid)
                    {
                        humanoid ??= ClipSampler.HumanoidLayout(settings.Weights, settings.IncludeRootHeight);
                        SampledClip sampled = ClipSampler.SampleHumanoid(clip, humanoid, settings.AnalysisRateHz);
                        ExtractionInputs.CheckDuration(sampled.Dofs, clip.name);
                        library._humanoid.Add(sampled);
                    }
                    else
                    {
                        var notes = new List<string>();
                        BoneRotationSet rotations = ClipSampler.SampleBoneRotations(clip, settings.AnalysisRateHz, settings.IncludeRootHeight, notes);
                        Authoring.Extraction.FeatureExtractor.CheckDuration(clip.name, (rotations.FrameCount - 1) / settings.AnalysisRateHz, rotations.FrameCount, settings.AnalysisRateHz);
                        genericRotations.Add((clip, rotations, notes));
                    }
                }
                catch (Exception e) when (e is ArgumentException || e is Authoring.Extraction.MotionDataException)
                {
                    errors?.Add($"Neutral '{clip.name}' left out: {e.Message}");
                }
            }
            if (genericRotations.Count > 0 && settings.GenericReference == GenericReference.Neutral)
                library.GenericReferences = GenericDofEncoding.FirstFrameRotations(genericRotations[0].rotations);
            foreach (var g in genericRotations)
            {
                var dofs = GenericDofEncoding.Encode(g.rotations, library.GenericReferencesOrNull, settings.Weights);
                library._generic.Add(new SampledClip(g.clip, RigType.Generic, dofs, null, g.rotations, g.notes));
            }
            return library;
        }

        /// <summary>The references to encode generic clips with: null means each clip's own first frame.</summary>
        public IReadOnlyDictionary<string, Quat> GenericReferencesOrNull =>
            Settings.GenericReference == GenericReference.Neutral && GenericReferences.Count > 0 ? GenericReferences : null;
    }
}

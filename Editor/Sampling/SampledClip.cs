using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Core.Motion;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>An AnimationClip read into Core's DOF matrix at the analysis rate.</summary>
    public sealed class SampledClip
    {
        internal SampledClip(AnimationClip clip, RigType rig, DofMatrix dofs, GaitPhase phase, BoneRotationSet rotations, List<string> notes)
        {
            Clip = clip; Rig = rig; Dofs = dofs; Phase = phase; Rotations = rotations; Notes = notes;
        }

        /// <summary>The source clip.</summary>
        public AnimationClip Clip { get; }
        /// <summary>The clip's name.</summary>
        public string Name => Clip != null ? Clip.name : "";
        /// <summary>Humanoid or generic (never Auto).</summary>
        public RigType Rig { get; }
        /// <summary>The DOFs: muscles and root height (humanoid), or bone rotation vectors in degrees and the root height (generic).</summary>
        public DofMatrix Dofs { get; }
        /// <summary>Gait phase per frame of <see cref="Dofs"/> (humanoid clips with foot IK goals that walk), or null.</summary>
        public GaitPhase Phase { get; }
        /// <summary>Generic clips: the sampled local rotations the DOFs were encoded from; null for humanoid clips.</summary>
        public BoneRotationSet Rotations { get; }
        /// <summary>What was left out or assumed while reading the clip.</summary>
        public List<string> Notes { get; }
    }
}

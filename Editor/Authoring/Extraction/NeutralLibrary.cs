#nullable enable
using System;
using System.Collections.Generic;
using System.Threading;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// A neutral library prepared once for many extractions (a batch): the clips and what extraction needs of each that
    /// does not depend on the stylistic clip (its gait phase, found through forward kinematics, and each frame's joint
    /// rotations). The DOF encoding itself is not kept: its reference rotations are the mean over the style and the
    /// neutrals together, so the log-map from those kept rotations is redone per style. Parallel extractions share one.
    /// </summary>
    public sealed class NeutralLibrary
    {
        readonly MotionClip[] _clips;
        readonly GaitPhase?[] _gaits;
        readonly JointRotations?[] _rotations;

        /// <summary>Prepares <paramref name="clips"/>.</summary>
        /// <exception cref="ArgumentException">No clips.</exception>
        public NeutralLibrary(IReadOnlyList<MotionClip> clips)
        {
            if (clips == null || clips.Count == 0) throw new ArgumentException("At least one neutral clip is needed.", "neutrals");
            _clips = new MotionClip[clips.Count];
            _gaits = new GaitPhase?[clips.Count];
            _rotations = new JointRotations?[clips.Count];
            for (int i = 0; i < _clips.Length; i++)
            {
                _clips[i] = clips[i] ?? throw new ArgumentNullException(nameof(clips), $"Neutral {i} is null.");
                _gaits[i] = GaitAnalysis.TryPhase(_clips[i]);
            }
        }

        /// <summary>The neutral clips, in the order given.</summary>
        public IReadOnlyList<MotionClip> Clips => _clips;

        /// <summary>Number of neutrals.</summary>
        public int Count => _clips.Length;

        /// <summary>The gait phase of neutral <paramref name="index"/>, or null when it is not a gait.</summary>
        public GaitPhase? Gait(int index) => _gaits[index];

        /// <summary>
        /// Neutral <paramref name="index"/>'s joint rotations for <paramref name="layout"/>'s motion root: computed on first
        /// use and kept (a batch's layouts share the motion root; another root recomputes and keeps the newer).
        /// </summary>
        internal JointRotations Rotations(int index, DofLayout layout)
        {
            JointRotations? kept = Volatile.Read(ref _rotations[index]);
            if (kept != null && kept.Fit(_clips[index], layout)) return kept;
            // Parallel extractions may both compute it; they compute the same numbers, and either is kept.
            var made = new JointRotations(_clips[index], layout);
            Volatile.Write(ref _rotations[index], made);
            return made;
        }
    }
}

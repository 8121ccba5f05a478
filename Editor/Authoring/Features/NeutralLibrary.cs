#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Features
{
    /// <summary>
    /// A neutral library prepared once for many extractions (a batch): the clips and what extraction needs of each that
    /// does not depend on the stylistic clip (its gait phase, found through forward kinematics). The DOF encoding is not
    /// kept: its reference rotations are the mean over the style and the neutrals together, so it is redone per style.
    /// Immutable once built, so parallel extractions share one.
    /// </summary>
    public sealed class NeutralLibrary
    {
        readonly MotionClip[] _clips;
        readonly GaitPhase?[] _gaits;

        /// <summary>Prepares <paramref name="clips"/>.</summary>
        /// <exception cref="ArgumentException">No clips.</exception>
        public NeutralLibrary(IReadOnlyList<MotionClip> clips)
        {
            if (clips == null || clips.Count == 0) throw new ArgumentException("At least one neutral clip is needed.", "neutrals");
            _clips = new MotionClip[clips.Count];
            _gaits = new GaitPhase?[clips.Count];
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
    }
}

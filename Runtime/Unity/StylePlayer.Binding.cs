using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using UnityEngine;

namespace MotionStyle
{
    // The neutral-clip binding API of StylePlayer: what a player build cannot measure itself (it cannot read a clip's
    // curves), cached here from a StyleNeutralBinding asset or from code, and what the direction of travel leaves out. The
    // component itself is in StylePlayer.cs.
    public sealed partial class StylePlayer
    {
        /// <summary>
        /// Caches the neutral's gait phase, cycles, at evenly spaced normalised times k / (n - 1) (from
        /// <c>GaitPhase</c> on the sampled clip, once, e.g. in the editor); null returns to the assumed phase
        /// (<c>Cycles Per Play</c>).
        /// </summary>
        public void BindNeutralPhase(double[] phaseCycles)
        {
            if (phaseCycles != null) PhaseMap.FromSamples(phaseCycles, true); // throws on bad samples before storing them
            m_Binding.SetPhase(phaseCycles);
            Rebind();
        }

        /// <summary>Caches the neutral's measured foot contacts (per frame of the clip); null returns to the fallbacks.</summary>
        public void BindNeutralContacts(FootContacts contacts)
        {
            m_Binding.SetContacts(contacts);
            Rebind();
        }

        /// <summary>
        /// Caches a non-cyclic <paramref name="set"/>'s alignment to the neutral clip: the clip's (fractional) frame at the
        /// set's analysis rate for each frame of the set, as <c>ClipAlignment.TargetFramesOfStyleFrames</c> computes
        /// it by CoTW in the editor ("Measure Neutral Clip" does this; CoTW is extraction code and not in players).
        /// </summary>
        /// <exception cref="ArgumentException">The frames are empty or not finite.</exception>
        public void BindAlignment(StyleFeatureSet set, double[] clipFrameOfStyleFrame)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (clipFrameOfStyleFrame == null || clipFrameOfStyleFrame.Length == 0)
                throw new ArgumentException("The alignment holds no frames.", nameof(clipFrameOfStyleFrame));
            foreach (double f in clipFrameOfStyleFrame)
                if (double.IsNaN(f) || double.IsInfinity(f)) throw new ArgumentException("The alignment holds a frame that is not finite.", nameof(clipFrameOfStyleFrame));
            m_Binding.SetAlignment(set, clipFrameOfStyleFrame);
            Rebind();
        }

        /// <summary>Forgets every cached binding (phase, contacts, alignments).</summary>
        public void ClearBinding()
        {
            m_Binding.Clear();
            Rebind();
        }

        // The note of a direction the character turned to, once per direction: what of the sets it leaves out.
        void WarnAboutDirection(TravelDirection direction)
        {
            int bit = 1 << (int)direction;
            if ((m_WarnedDirections & bit) != 0) return;
            m_WarnedDirections |= bit;
            foreach (TravelDirection set in m_Binder.SetTravel)
            {
                string note = DirectionRule.Note(set, direction);
                if (note != null) { Debug.LogWarning($"StylePlayer: {note}.", this); return; }
            }
        }
    }
}

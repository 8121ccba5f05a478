using System;
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using UnityEngine;

namespace MotionStyle
{
    /// <summary>
    /// What a <see cref="StylePlayer"/> needs to know about its neutral clip, measured once in the editor (reading a
    /// clip's curves needs <c>AnimationUtility</c>, which a player build lacks) and read at <c>OnEnable</c>: the
    /// clip's gait phase, its foot contacts, and for each non-cyclic SF set the CoTW alignment of the set to the clip,
    /// so no CoTW ever runs at run time. Made by "Assets &gt; Motion Style &gt; Measure Neutral Clip".
    /// </summary>
    public sealed class StyleNeutralBinding : ScriptableObject
    {
        /// <summary>Layout version of the asset this code writes.</summary>
        public const int CurrentVersion = 2;

        [SerializeField, Tooltip("Asset layout version, for migrations (this package writes 2; 2 stores the alignment as the clip's frame per set frame).")]
        int m_Version = CurrentVersion;
        [SerializeField, Tooltip("The neutral clip this binding was measured from.")]
        AnimationClip m_Clip;
        [SerializeField, Tooltip("Name of the clip when measured (to say which clip a binding belongs to when the reference is lost).")]
        string m_ClipName = "";
        [SerializeField, Tooltip("Length of the clip when measured, seconds (a changed length means the binding is stale).")]
        double m_ClipLength;
        [SerializeField, Tooltip("Rate the clip was sampled at for phase and contacts, Hz.")]
        double m_SampleRate;
        [SerializeField, Tooltip("Gait phase, cycles (0 = left mid-swing), at evenly spaced normalised times k / (n - 1) of the clip. Empty: not a gait (the player assumes a phase).")]
        double[] m_PhaseCycles = Array.Empty<double>();
        [SerializeField, Tooltip("Left foot planted, per sampled frame (empty when contacts were not measured).")]
        bool[] m_LeftContact = Array.Empty<bool>();
        [SerializeField, Tooltip("Right foot planted, per sampled frame.")]
        bool[] m_RightContact = Array.Empty<bool>();
        [SerializeField, Tooltip("Frame rate of the contact flags, Hz.")]
        double m_ContactFrameRate;
        [SerializeField, Tooltip("Which way the clip travels relative to its facing (\"forward\", \"backward\", \"left\", \"right\", \"inPlace\"; empty: forward, bindings measured before the field).")]
        string m_Travel = "";
        [SerializeField, Tooltip("CoTW alignments of non-cyclic SF sets to this clip.")]
        List<StoredAlignment> m_Alignments = new List<StoredAlignment>();

        /// <summary>One SF set's alignment to the clip: the clip's fractional frame (at the set's rate) for each frame of the set.</summary>
        [Serializable]
        sealed class StoredAlignment
        {
            [SerializeField, Tooltip("The SF set aligned.")]
            internal StyleFeatureSet m_Set;
            [SerializeField, Tooltip("Frames of the set when aligned (a re-extracted set of another length needs a new measurement).")]
            internal int m_SetFrameCount;
            [SerializeField, Tooltip("The clip's fractional frame at the set's analysis rate for each frame of the set.")]
            internal double[] m_ClipFrames = Array.Empty<double>();
            // Version 1 stored the inverse (the set's frame per clip frame), which cannot carry a held stretch. It is
            // still read, so a binding measured before plays as it did (its map turned forward by the one inverse,
            // LinearInterpolation.FrameOf, as the version-1 player did) rather than stretched evenly; measuring again is exact.
            [SerializeField, HideInInspector]
            internal double[] m_StyleFrames = Array.Empty<double>();
        }

        /// <summary>Asset layout version.</summary>
        public int Version => m_Version;
        /// <summary>The neutral clip this binding was measured from.</summary>
        public AnimationClip Clip => m_Clip;
        /// <summary>Name of the clip when measured.</summary>
        public string ClipName => m_ClipName;
        /// <summary>Length of the clip when measured, seconds.</summary>
        public double ClipLength => m_ClipLength;
        /// <summary>Rate the clip was sampled at for phase and contacts, Hz.</summary>
        public double SampleRate => m_SampleRate;
        /// <summary>Whether the gait phase was measured (the clip is a gait).</summary>
        public bool HasPhase => m_PhaseCycles.Length >= 2;
        /// <summary>Which way the clip travels relative to its facing (what of each set transfers to it: <c>DirectionRule</c>).</summary>
        public TravelDirection Travel => TravelDirections.TryParse(m_Travel, out TravelDirection d) ? d : TravelDirection.Forward;
        /// <summary>Stores the clip's direction of travel (editor measurement).</summary>
        public void SetTravel(TravelDirection travel) => m_Travel = TravelDirections.Name(travel);
        /// <summary>Number of phase samples.</summary>
        public int PhaseSampleCount => m_PhaseCycles.Length;
        /// <summary>Whether foot contacts were measured.</summary>
        public bool HasContacts => m_LeftContact.Length >= 2 && m_LeftContact.Length == m_RightContact.Length && m_ContactFrameRate > 0;
        /// <summary>Number of contact frames.</summary>
        public int ContactFrameCount => m_LeftContact.Length;
        /// <summary>Number of SF sets with a stored alignment.</summary>
        public int AlignmentCount => m_Alignments.Count;

        /// <summary>Whether this binding was measured from <paramref name="clip"/> (same asset and length).</summary>
        public bool IsFor(AnimationClip clip) =>
            clip != null && m_Clip == clip && Math.Abs(clip.length - m_ClipLength) <= 1e-4 * Math.Max(1.0, m_ClipLength);

        /// <summary>The gait phase samples (a copy), or null when none were measured.</summary>
        public double[] GetPhaseCycles() => HasPhase ? (double[])m_PhaseCycles.Clone() : null;

        /// <summary>The foot contacts (fresh arrays), or null when none were measured.</summary>
        public FootContacts GetContacts() => HasContacts
            ? new FootContacts(new FootContactTrack((bool[])m_LeftContact.Clone()), new FootContactTrack((bool[])m_RightContact.Clone()), m_ContactFrameRate, 0, 0)
            : null;

        /// <summary>The SF set of alignment <paramref name="index"/>.</summary>
        public StyleFeatureSet GetAlignedSet(int index) => m_Alignments[index].m_Set;

        /// <summary>
        /// The stored alignment of <paramref name="set"/> (a copy: the clip's frame per set frame), false when none is
        /// stored, it was measured for a set of another length, or by version 1 (measure again).
        /// </summary>
        public bool TryGetAlignment(StyleFeatureSet set, out double[] clipFrames)
        {
            clipFrames = null;
            if (set == null) return false;
            foreach (StoredAlignment a in m_Alignments)
            {
                if (a == null || a.m_Set != set || a.m_SetFrameCount != set.FrameCount) continue;
                if (a.m_ClipFrames.Length >= 2)
                {
                    clipFrames = (double[])a.m_ClipFrames.Clone();
                    return true;
                }
                if (a.m_StyleFrames.Length >= 2)
                {
                    clipFrames = BindingMigration.ClipFramesOfVersion1(a.m_StyleFrames, a.m_SetFrameCount);
                    return true;
                }
            }
            return false;
        }

        /// <summary>True when an alignment is still in the version-1 form (plays as before; measuring again makes it exact).</summary>
        public bool NeedsRemeasure
        {
            get
            {
                foreach (StoredAlignment a in m_Alignments)
                    if (a != null && a.m_ClipFrames.Length < 2 && a.m_StyleFrames.Length >= 2) return true;
                return false;
            }
        }

        /// <summary>
        /// Replaces the clip data (editor measurement): the clip, the rate it was sampled at, its phase at normalised times
        /// k / (n - 1) (null: not a gait) and its contacts (null: not measured). Alignments are kept.
        /// </summary>
        /// <exception cref="ArgumentException">The phase holds a non-finite value, or the rate is not positive.</exception>
        public void SetClipData(AnimationClip clip, double sampleRate, double[] phaseCycles, FootContacts contacts)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (!(sampleRate > 0) || double.IsInfinity(sampleRate)) throw new ArgumentException($"The sample rate must be positive, got {sampleRate}.", nameof(sampleRate));
            if (phaseCycles != null)
                for (int k = 0; k < phaseCycles.Length; k++)
                    if (double.IsNaN(phaseCycles[k]) || double.IsInfinity(phaseCycles[k]))
                        throw new ArgumentException($"Phase sample {k} is {phaseCycles[k]}.", nameof(phaseCycles));
            m_Version = CurrentVersion;
            m_Clip = clip;
            m_ClipName = clip.name;
            m_ClipLength = clip.length;
            m_SampleRate = sampleRate;
            m_PhaseCycles = phaseCycles != null ? (double[])phaseCycles.Clone() : Array.Empty<double>();
            m_LeftContact = contacts != null ? (bool[])contacts.Left.InContact.Clone() : Array.Empty<bool>();
            m_RightContact = contacts != null ? (bool[])contacts.Right.InContact.Clone() : Array.Empty<bool>();
            m_ContactFrameRate = contacts?.FrameRate ?? 0;
        }

        /// <summary>Stores <paramref name="set"/>'s alignment (the clip's frame per set frame, from <c>ClipAlignment</c>); null removes it.</summary>
        public void SetAlignment(StyleFeatureSet set, double[] clipFrames)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            m_Alignments.RemoveAll(a => a == null || a.m_Set == set || a.m_Set == null);
            if (clipFrames != null)
                m_Alignments.Add(new StoredAlignment { m_Set = set, m_SetFrameCount = set.FrameCount, m_ClipFrames = (double[])clipFrames.Clone() });
        }

        /// <summary>Removes every alignment.</summary>
        public void ClearAlignments() => m_Alignments.Clear();

        /// <summary>Checks the asset: version, clip, rates, array sizes and finite values.</summary>
        /// <param name="message">Empty when valid; otherwise the first problem found.</param>
        public bool IsValid(out string message)
        {
            message = Check() ?? "";
            return message.Length == 0;
        }

        string Check()
        {
            if (m_Version < 1) return $"asset version {m_Version} is not valid";
            if (m_Version > CurrentVersion) return $"asset version {m_Version} is newer than this package reads (1..{CurrentVersion}); update Motion Style";
            if (m_Clip == null) return string.IsNullOrEmpty(m_ClipName) ? "no neutral clip was measured" : $"the neutral clip '{m_ClipName}' is missing";
            if (m_PhaseCycles.Length == 1) return "the phase holds 1 sample; at least 2 are needed";
            for (int k = 0; k < m_PhaseCycles.Length; k++)
                if (double.IsNaN(m_PhaseCycles[k]) || double.IsInfinity(m_PhaseCycles[k])) return $"phase sample {k} is not finite";
            if (m_LeftContact.Length != m_RightContact.Length)
                return $"{m_LeftContact.Length} left and {m_RightContact.Length} right contact flags; they must match";
            if (m_LeftContact.Length == 1) return "the contacts cover 1 frame; at least 2 are needed";
            if (m_LeftContact.Length > 0 && (!(m_ContactFrameRate > 0) || double.IsInfinity(m_ContactFrameRate)))
                return $"the contact frame rate is {m_ContactFrameRate} Hz; it must be positive";
            for (int i = 0; i < m_Alignments.Count; i++)
            {
                StoredAlignment a = m_Alignments[i];
                if (a == null || a.m_Set == null) return $"alignment {i} has no SF set";
                if (m_Version < 2) continue; // a version-1 alignment is not read (see StoredAlignment)
                if (a.m_ClipFrames.Length < 2) return $"the alignment of '{a.m_Set.name}' holds {a.m_ClipFrames.Length} frame(s); at least 2 are needed";
                for (int f = 0; f < a.m_ClipFrames.Length; f++)
                    if (double.IsNaN(a.m_ClipFrames[f]) || double.IsInfinity(a.m_ClipFrames[f])) return $"the alignment of '{a.m_Set.name}' is not finite at set frame {f}";
            }
            return null;
        }

        void OnEnable()
        {
            // Migration point: an older layout would be upgraded here, then stamped current.
            if (m_Version < CurrentVersion && m_Version >= 1) m_Version = CurrentVersion;
        }
    }
}

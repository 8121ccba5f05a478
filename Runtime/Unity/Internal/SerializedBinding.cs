using System;
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;
using UnityEngine;

namespace MotionStyle.Internal
{
    /// <summary>
    /// What binding the neutral clip computed once (gait phase, foot contacts, CoTW alignments of non-cyclic sets),
    /// cached on the component so it is never recomputed per frame, nor per play.
    /// </summary>
    [Serializable]
    sealed class SerializedBinding
    {
        [SerializeField, Tooltip("The neutral's gait phase at evenly spaced normalised times k / (n - 1), cycles (0 = left mid-swing). Empty: assumed from Cycles Per Play.")]
        double[] m_PhaseCycles = Array.Empty<double>();
        [SerializeField, Tooltip("Left foot in contact, per neutral frame (empty when not measured).")]
        bool[] m_LeftContact = Array.Empty<bool>();
        [SerializeField, Tooltip("Right foot in contact, per neutral frame.")]
        bool[] m_RightContact = Array.Empty<bool>();
        [SerializeField, Tooltip("Frame rate of the contact flags, Hz.")]
        double m_ContactFrameRate;
        [SerializeField, Tooltip("CoTW alignments of non-cyclic sets to this neutral.")]
        List<SerializedAlignment> m_Alignments = new List<SerializedAlignment>();

        public double[] PhaseCycles => m_PhaseCycles.Length >= 2 ? m_PhaseCycles : null;

        [SerializeField, Tooltip("Which way the neutral travels relative to its facing (forward when not measured).")]
        TravelDirection m_Travel = TravelDirection.Forward;

        public TravelDirection Travel { get => m_Travel; set => m_Travel = value; }

        public void SetPhase(double[] phaseCycles) => m_PhaseCycles = phaseCycles != null ? (double[])phaseCycles.Clone() : Array.Empty<double>();

        public void SetContacts(FootContacts contacts)
        {
            m_LeftContact = contacts != null ? (bool[])contacts.Left.InContact.Clone() : Array.Empty<bool>();
            m_RightContact = contacts != null ? (bool[])contacts.Right.InContact.Clone() : Array.Empty<bool>();
            m_ContactFrameRate = contacts?.FrameRate ?? 0;
        }

        public FootContacts Contacts() => m_LeftContact.Length >= 2 && m_LeftContact.Length == m_RightContact.Length && m_ContactFrameRate > 0
            ? new FootContacts(new FootContactTrack((bool[])m_LeftContact.Clone()), new FootContactTrack((bool[])m_RightContact.Clone()), m_ContactFrameRate, 0, 0)
            : null;

        public void SetAlignment(StyleFeatureSet set, double[] clipFrames)
        {
            m_Alignments.RemoveAll(a => a.Set == set || a.Set == null);
            if (clipFrames != null) m_Alignments.Add(new SerializedAlignment(set, clipFrames));
        }

        public double[] AlignmentOf(StyleFeatureSet set)
        {
            foreach (SerializedAlignment a in m_Alignments)
                if (a.Set == set) return a.ClipFrames;
            return null;
        }

        public void Clear()
        {
            SetPhase(null);
            SetContacts(null);
            m_Travel = TravelDirection.Forward;
            m_Alignments.Clear();
        }
    }

    /// <summary>One non-cyclic set's alignment to the bound neutral: its frame for each neutral frame.</summary>
    [Serializable]
    sealed class SerializedAlignment
    {
        [SerializeField, Tooltip("The SF set aligned.")]
        StyleFeatureSet m_Set;
        [SerializeField, Tooltip("The neutral clip's fractional frame (at the set's analysis rate) for each frame of the set.")]
        double[] m_ClipFrames = Array.Empty<double>();

        public SerializedAlignment() { }

        public SerializedAlignment(StyleFeatureSet set, double[] clipFrames)
        {
            m_Set = set;
            m_ClipFrames = (double[])clipFrames.Clone();
        }

        public StyleFeatureSet Set => m_Set;
        public double[] ClipFrames => m_ClipFrames.Length >= 2 ? m_ClipFrames : null;
    }
}

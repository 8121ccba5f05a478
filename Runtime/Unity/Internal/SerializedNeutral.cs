using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using UnityEngine;

namespace MotionStyle.Internal
{
    /// <summary>
    /// The reference neutral of an SF set: its name and score, the warp from the style onto it, its signals (what a
    /// different neutral is aligned to by CoTW at bind time) and, when measured, its foot contacts. The style clip's and
    /// the offered neutrals' names (Core's <see cref="SetSource"/>) are kept here too, as assets have always stored them.
    /// </summary>
    [Serializable]
    sealed class SerializedNeutral
    {
        [SerializeField, Tooltip("Name of the chosen neutral clip.")]
        string m_Name = "";
        [SerializeField, Tooltip("Name of the stylistic source clip.")]
        string m_StyleClip = "";
        [SerializeField, Tooltip("Every neutral clip offered to the extraction.")]
        string[] m_Clips = Array.Empty<string>();
        [SerializeField, Tooltip("Candidate neutrals' names, in the order of the scores.")]
        string[] m_ScoreNames = Array.Empty<string>();
        [SerializeField, Tooltip("Similarity G of each candidate after CoTW, -1..1.")]
        double[] m_Scores = Array.Empty<double>();
        [SerializeField, Tooltip("For every stylistic frame, the neutral's fractional frame aligned to it (analysis rate).")]
        double[] m_WarpPath = Array.Empty<double>();
        [SerializeField, Tooltip("Frames of the chosen neutral at the analysis rate.")]
        int m_FrameCount;
        [SerializeField, Tooltip("The neutral's DOFs, [frame * dofs + dof], in DOF units.")]
        double[] m_Signals = Array.Empty<double>();
        [SerializeField, Tooltip("Left foot in contact, per neutral frame at the analysis rate (empty when not measured).")]
        bool[] m_LeftContact = Array.Empty<bool>();
        [SerializeField, Tooltip("Right foot in contact, per neutral frame at the analysis rate (empty when not measured).")]
        bool[] m_RightContact = Array.Empty<bool>();
        [SerializeField, Tooltip("Floor level of the ankle joint the contacts were measured against, cm.")]
        double m_AnkleFloorCm;
        [SerializeField, Tooltip("Floor level of the toe joint the contacts were measured against, cm.")]
        double m_ToeFloorCm;

        public string Name => m_Name;
        public bool HasContacts => m_LeftContact.Length >= 2 && m_LeftContact.Length == m_RightContact.Length;

        public void From(SecondaryFeatureSet set)
        {
            int dofs = set.DofCount;
            m_Name = set.Neutral.Name ?? "";
            m_StyleClip = set.Source.StyleClip ?? "";
            m_Clips = (string[])set.Source.NeutralClips.Clone();
            m_ScoreNames = new string[set.Neutral.Similarity.Length];
            m_Scores = new double[set.Neutral.Similarity.Length];
            for (int i = 0; i < m_Scores.Length; i++)
            {
                m_ScoreNames[i] = set.Neutral.Similarity[i].Neutral;
                m_Scores[i] = set.Neutral.Similarity[i].Score;
            }
            m_WarpPath = (double[])set.Neutral.WarpPath.Clone();
            m_FrameCount = set.Neutral.FrameCount;
            m_Signals = FlatArrays.Flatten(set.Neutral.Signals, dofs);
        }

        public void To(SecondaryFeatureSet set)
        {
            int dofs = set.DofCount;
            set.Neutral.Name = m_Name;
            set.Source.StyleClip = m_StyleClip;
            set.Source.NeutralClips = (string[])m_Clips.Clone();
            var scores = new NeutralScore[m_Scores.Length];
            for (int i = 0; i < scores.Length; i++) scores[i] = new NeutralScore(m_ScoreNames[i], m_Scores[i]);
            set.Neutral.Similarity = scores;
            set.Neutral.WarpPath = (double[])m_WarpPath.Clone();
            set.Neutral.FrameCount = m_FrameCount;
            set.Neutral.Signals = FlatArrays.Unflatten(m_Signals, dofs == 0 ? 0 : m_Signals.Length / dofs, dofs);
        }

        public void SetContacts(FootContacts contacts)
        {
            if (contacts == null)
            {
                m_LeftContact = Array.Empty<bool>();
                m_RightContact = Array.Empty<bool>();
                m_AnkleFloorCm = m_ToeFloorCm = 0;
                return;
            }
            m_LeftContact = (bool[])contacts.Left.InContact.Clone();
            m_RightContact = (bool[])contacts.Right.InContact.Clone();
            m_AnkleFloorCm = contacts.AnkleFloorCm;
            m_ToeFloorCm = contacts.ToeFloorCm;
        }

        public FootContacts Contacts(double frameRate) => HasContacts && frameRate > 0
            ? new FootContacts(new FootContactTrack((bool[])m_LeftContact.Clone()), new FootContactTrack((bool[])m_RightContact.Clone()), frameRate, m_AnkleFloorCm, m_ToeFloorCm)
            : null;

        /// <summary>Null when consistent with the set's sizes, else what is wrong.</summary>
        public string Check(int dofs, int frames)
        {
            if (m_ScoreNames.Length != m_Scores.Length) return $"{m_ScoreNames.Length} neutral names for {m_Scores.Length} similarity scores";
            if (m_WarpPath.Length != 0 && m_WarpPath.Length != frames) return $"the warp path has {m_WarpPath.Length} entries for {frames} style frames";
            if (dofs > 0 && m_Signals.Length % dofs != 0) return $"the neutral signals hold {m_Signals.Length} values, not a whole number of frames of {dofs} DOFs";
            if (dofs > 0 && m_Signals.Length != 0 && m_Signals.Length / dofs != m_FrameCount)
                return $"the neutral signals hold {m_Signals.Length / dofs} frames, the neutral has {m_FrameCount}";
            if (m_LeftContact.Length != m_RightContact.Length) return $"left contacts cover {m_LeftContact.Length} frames, right {m_RightContact.Length}";
            int bad = AssetChecks.FirstNonFinite(m_Signals);
            if (bad >= 0) return $"neutral signal value {bad} is not finite";
            return null;
        }
    }
}

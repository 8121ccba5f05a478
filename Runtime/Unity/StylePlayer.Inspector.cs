using System;
using MotionStyle.Core.Playback;
using UnityEngine;

namespace MotionStyle
{
    // Inspector edits in Play mode: Unity writes the serialized fields directly (the setters that rebuild are bypassed),
    // so OnValidate only notes that something changed and the next Update hands the fields to Core's
    // StyleListReconciler (the Styles list and weights, faded as SetWeight fades) and PlayerSetup (the neutral clip, the
    // neutral binding and the legs, answered as their setters answer). The component itself is in StylePlayer.cs.
    public sealed partial class StylePlayer
    {
        readonly StyleListReconciler<StyleFeatureSet> m_Authored = new StyleListReconciler<StyleFeatureSet>();
        PlayerSetup m_PlayingSetup;
        bool m_InspectorEdited;

        // Called by Unity after an Inspector edit (and on load); deferred to Update, where rebuilding is safe.
        void OnValidate()
        {
            if (Application.isPlaying) m_InspectorEdited = true;
        }

        void Update()
        {
            if (m_InspectorEdited) ApplyInspectorEdits();
            Step(Time.deltaTime);
            if (m_Authored.RemoveSilent(m_Sets, m_Fader)) Rebind(); // a set taken off the list has faded out
        }

        // OnEnable: the serialized list is where a player starts (no fade); a blend kept over a disable/enable cycle stays,
        // and only later edits of the list apply to it.
        void StartAuthoredList()
        {
            ReadAuthored(out StyleFeatureSet[] sets, out double[] weights);
            if (m_Sets.Count == 0) m_Authored.Apply(sets, weights, m_Sets, m_Fader, s => Usable(s, true), 0);
            else m_Authored.Reset(sets, weights);
            m_PlayingSetup = CurrentSetup();
            m_InspectorEdited = false;
        }

        void ApplyInspectorEdits()
        {
            m_InspectorEdited = false;
            if (!isActiveAndEnabled) return;
            PlayerSetup edited = CurrentSetup();
            SetupChange change = m_PlayingSetup.ChangeTo(edited);
            if (change == SetupChange.Restart) { OnDisable(); OnEnable(); } // a new clip: a new graph (the NeutralClip setter's answer)
            if (!IsPlaying) return;
            m_PlayingSetup = edited;
            if (change == SetupChange.Rebind)
            {
                m_WarnedAboutNeutralBinding = false;
                ApplyNeutralBinding();
            }
            ReadAuthored(out StyleFeatureSet[] sets, out double[] weights);
            int added = m_Authored.Apply(sets, weights, m_Sets, m_Fader, s => Usable(s, true), StyleListReconciler<StyleFeatureSet>.EditFadeSeconds);
            if (added == 0 && change != SetupChange.Rebind) return;
            try { Rebind(); }
            catch (Exception e)
            {
                // The binder kept its previous arrays; the list must match them again (as Add does for SetWeight).
                StyleListReconciler<StyleFeatureSet>.Undo(m_Sets, m_Fader, added);
                Debug.LogWarning($"StylePlayer: the edited Styles list could not be bound: {e.Message}", this);
            }
        }

        void ReadAuthored(out StyleFeatureSet[] sets, out double[] weights)
        {
            sets = new StyleFeatureSet[m_Styles.Count];
            weights = new double[m_Styles.Count];
            for (int i = 0; i < sets.Length; i++)
            {
                StyleFeatureSet set = m_Styles[i]?.Set;
                sets[i] = set != null ? set : null; // Unity's null: a missing asset reads as none
                weights[i] = m_Styles[i]?.Weight ?? 0;
            }
        }

        PlayerSetup CurrentSetup() => new PlayerSetup(m_NeutralClip, m_NeutralBinding, new object[]
        {
            m_LeftLeg?.Upper, m_LeftLeg?.Lower, m_LeftLeg?.Foot, m_LeftLeg?.Toes,
            m_RightLeg?.Upper, m_RightLeg?.Lower, m_RightLeg?.Foot, m_RightLeg?.Toes,
        });
    }
}

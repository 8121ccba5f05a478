using System;
using MotionStyle.Core.Playback;
using MotionStyle.Internal;
using UnityEngine;
using UnityEngine.Playables;

namespace MotionStyle
{
    // StylePlayer's application model: which of Core's two paths the bound sets play (gaits by cadence and speed, the
    // clip advanced by the graph; one non-gait set on the style's timeline, the clip set to the model's target time each
    // frame), and how the clip is set. The component itself is in StylePlayer.cs.
    public sealed partial class StylePlayer
    {
        void BuildModel()
        {
            StyleApplication previous = m_Model;
            // Core decides which path and builds it (PlayerModel); the clock is kept across rebinds on the same path.
            m_Model = PlayerModel.Build(m_Binder.Timeline, m_Sets.Count > 0 ? m_Binder.Cadence : Array.Empty<double>(), m_Binder.Speed,
                m_Binder.Timeline ? m_Binding.AlignmentOf(m_Sets[0]) : null, m_Binder.TimelineFrames, m_Binder.TimelineRate,
                m_NeutralClip.length, m_Binding.PhaseCycles, m_PhaseAtStart, m_CyclesPerPlay);
            // A change of path must not teleport the character (Core's PathSwitch): into the gait path the clip keeps its time
            // and the clock is seeded from it; into the timeline path the clip jumps to the style's start and that one
            // evaluation's root motion is discarded (OnAnimatorMove). The old SetTime(0) twice was streamed anyway (IN-36756).
            if (previous != null && m_Graph.IsValid())
            {
                m_Clock = PathSwitch.Rebound(!previous.UsesPhase, m_Model, m_Clock, m_ClipPlayable.GetTime(), out bool discard);
                m_DiscardRootMotion |= discard;
            }
        }

        // Sets the clip playable's time, once: Unity computes the root motion an AnimationClipPlayable streams from its
        // previous local time to its current one, so a single SetTime a frame (speed 0) moves the character by the clip's
        // own root motion between the two target times, as the model's path does (PathFrame = the pose frame). Unity's
        // reference says only "Changes the current local time of the Playable"
        // (https://docs.unity3d.com/ScriptReference/Playables.PlayableExtensions.SetTime.html); the delta's behaviour is
        // what Animancer's maintainer describes (a single SetTime applies the root motion and the events between the old
        // and the new time, calling it twice is their way to skip them: github.com/KybernetikGames/animancer issues 107,
        // 120) and what Unity bug IN-36756 shows (even SetTime twice still moves the root). Clamped below the clip's end:
        // a looping clip wraps a time equal to its length to 0, which would jump back. Checked in Unity by
        // StylePlayerTimelineTests; see Documentation~/unity-verification.md.
        // With Timeline Clip set to Speed To Target (the fallback, one switch away), the clip is instead given the speed that
        // brings it to the target over the coming frame, so Unity advances it as any playing clip; a target behind it
        // (the timeline starting over) is set, and that jump's root motion discarded.
        void PlayClipAt(double seconds, float deltaSeconds)
        {
            double end = Math.Max(0, m_NeutralClip.length - ClipEndMarginSeconds);
            double target = seconds < 0 ? 0 : seconds > end ? end : seconds;
            if (m_TimelineClip == TimelineClipDrive.SpeedToTarget)
            {
                if (PathSwitch.TrySpeedTo(m_ClipPlayable.GetTime(), target, deltaSeconds, out double speed)) { m_ClipPlayable.SetSpeed(speed); return; }
                if (deltaSeconds <= 0) return; // a rebind's Step(0): the clip stays where it is until the next frame
                m_DiscardRootMotion = true;
            }
            m_ClipPlayable.SetSpeed(0);
            if (m_ClipPlayable.GetTime() != target) m_ClipPlayable.SetTime(target); // a rebind's Step(0) sets the same time: not twice (Unity may skip the frame's root motion)
        }

        // A tenth of a millisecond: below any frame, above the float rounding of a clip length.
        const double ClipEndMarginSeconds = 1e-4;
    }
}

using System;
using MotionStyle.Core.Playback;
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
            bool wasTimeline = m_Model != null && !m_Model.UsesPhase;
            double length = Math.Max(1e-6, m_NeutralClip.length);
            if (m_Binder.Timeline)
            {
                // One non-gait set: the model's timeline path, as `apply --runtime` binds it, from the baked alignment (or a
                // uniform stretch without one); the clip is then set to the model's target time each frame (Step).
                double rate = m_Binder.TimelineRate;
                m_Model = StyleApplication.ForTimelineOfClip(m_Binder.Cadence[0], m_Binding.AlignmentOf(m_Sets[0]), Math.Max(2, m_Binder.TimelineFrames),
                    Math.Max(2, (int)Math.Round(length * rate) + 1), rate);
            }
            else
            {
                // The clip playable loops the authored clip itself, so the model wraps it (GaitLoop.Loop); its "frames" are
                // the bound phase samples over one play. The clock is kept across rebinds: the gait runs on.
                double[] phase = m_Binding.PhaseCycles ?? new[] { (double)m_PhaseAtStart, m_PhaseAtStart + Math.Max(0.01, m_CyclesPerPlay) };
                m_Model = StyleApplication.ForGait(m_Sets.Count > 0 ? m_Binder.Cadence : new[] { 1.0 }, m_Sets.Count > 0 ? m_Binder.Speed : new double?[] { null },
                    GaitLoop.Loop(phase), (phase.Length - 1) / length);
            }
            // A change of path restarts the clock (the two paths' clocks mean different things) and the clip with it:
            // SetTime twice, so the jump is not streamed as root motion (Unity bug IN-36756: it may still be, once).
            if (wasTimeline != m_Binder.Timeline && m_Graph.IsValid())
            {
                m_Clock = default;
                m_ClipPlayable.SetTime(0);
                m_ClipPlayable.SetTime(0);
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
        void PlayClipAt(double seconds)
        {
            double end = Math.Max(0, m_NeutralClip.length - ClipEndMarginSeconds);
            m_ClipPlayable.SetSpeed(0);
            m_ClipPlayable.SetTime(seconds < 0 ? 0 : seconds > end ? end : seconds);
        }

        // A tenth of a millisecond: below any frame, above the float rounding of a clip length.
        const double ClipEndMarginSeconds = 1e-4;
    }
}

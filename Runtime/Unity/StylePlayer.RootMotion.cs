using MotionStyle.Internal;
using UnityEngine;

namespace MotionStyle
{
    // Root motion: StylePlayer applies the Animator's root motion itself (OnAnimatorMove), so it can scale it to the style's
    // ground speed on any rig (the documented Animator.deltaPosition; writing AnimationStream.velocity is ignored on
    // humanoids, IN-41394) and drop the one evaluation whose root motion is a jump of the clip, not travel (a switch into
    // the timeline path, Core's PathSwitch). The component itself is in StylePlayer.cs.
    public sealed partial class StylePlayer
    {
        [SerializeField, Tooltip("Animator Delta (documented, any rig): the player moves the transform by the Animator's root motion scaled to the style's speed. " +
                                 "Stream Velocity (generic rigs; Rigidbody characters): the style job scales the stream's velocity and Unity applies it.")]
        RootMotionPath m_RootMotion = RootMotionPath.AnimatorDelta;
        [SerializeField, Tooltip("Non-gait sets: Set Time Each Frame sets the clip to the style's target time; Speed To Target gives it the speed that reaches it (fallback).")]
        TimelineClipDrive m_TimelineClip = TimelineClipDrive.SetTimeEachFrame;
        bool m_DiscardRootMotion;

        internal RootMotionPath RootMotion { get => m_RootMotion; set => m_RootMotion = value; } // tests switch the fallback
        internal TimelineClipDrive TimelineClip { get => m_TimelineClip; set => m_TimelineClip = value; }

        // Defining OnAnimatorMove hands root motion to this component ("Handled by Script"): it applies it as Unity would,
        // scaled, and only when Apply Root Motion is on.
        void OnAnimatorMove()
        {
            if (m_Animator == null) return;
            bool discard = m_DiscardRootMotion;
            m_DiscardRootMotion = false;
            if (discard || !m_Animator.applyRootMotion) return;
            if (m_RootMotion == RootMotionPath.StreamVelocity || m_Binder == null)
            {
                m_Animator.ApplyBuiltinRootMotion();
                return;
            }
            float scale = m_Binder.Job.RootMotionScale > 0f ? m_Binder.Job.RootMotionScale : 1f;
            transform.position += m_Animator.deltaPosition * scale;
            transform.rotation *= m_Animator.deltaRotation;
        }
    }
}

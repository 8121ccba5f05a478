using MotionStyle.Core.Kinematics;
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
        [SerializeField, Tooltip("With foot IK on the Animator Delta path, the root motion also takes the stance feet's skate out of the character's travel " +
                                 "(the paper's root correction, as `motionstyle apply` does), one frame after the feet measured it. Off: the IK alone holds the feet.")]
        bool m_RemoveRootSkate = true;
        bool m_DiscardRootMotion;

        internal bool RemoveRootSkate { get => m_RemoveRootSkate; set => m_RemoveRootSkate = value; } // tests compare both

        internal RootMotionPath RootMotion { get => m_RootMotion; set => m_RootMotion = value; } // tests switch the fallback
        internal TimelineClipDrive TimelineClip { get => m_TimelineClip; set => m_TimelineClip = value; }

        // Defining OnAnimatorMove hands root motion to this component ("Handled by Script"): it applies it as Unity would,
        // scaled, and only when Apply Root Motion is on.
        void OnAnimatorMove()
        {
            if (m_Animator == null) return;
            bool discard = m_DiscardRootMotion;
            m_DiscardRootMotion = false;
            bool animatorDelta = !discard && m_Animator.applyRootMotion && m_RootMotion == RootMotionPath.AnimatorDelta && m_Binder != null;
            Vector3 skate = RootSkateStep(animatorDelta && m_RemoveRootSkate);
            if (discard || !m_Animator.applyRootMotion) return;
            if (!animatorDelta)
            {
                m_Animator.ApplyBuiltinRootMotion();
                return;
            }
            float scale = m_Binder.Job.RootMotionScale > 0f ? m_Binder.Job.RootMotionScale : 1f;
            transform.position += m_Animator.deltaPosition * scale + skate;
            transform.rotation *= m_Animator.deltaRotation;
        }

        // The root's extra step against the stance feet's skate, decided by Core (RootSkateCorrection) from what the job
        // measured on the poses before. Whenever this frame's root motion does not take it (the switch off, Apply Root Motion
        // off, the Stream Velocity path, a discarded evaluation) it is forgotten, so a correction never piles up unseen and
        // lands later as a jump.
        Vector3 RootSkateStep(bool take)
        {
            if (m_Binder == null) return Vector3.zero;
            Unity.Collections.NativeArray<RootSkateState> shared = m_Binder.RootSkate;
            if (!shared.IsCreated) return Vector3.zero;
            RootSkateState state = shared[0];
            Vector3 change = Vector3.zero;
            if (take) change = UnityConversions.ToUnity(RootSkateCorrection.Take(ref state, m_Binder.Job.DeltaSeconds));
            else RootSkateCorrection.Reset(ref state);
            shared[0] = state;
            return change;
        }
    }
}

namespace MotionStyle.Internal
{
    /// <summary>How StylePlayer applies root motion scaled to the style's ground speed.</summary>
    enum RootMotionPath
    {
        /// <summary>
        /// Documented: StylePlayer's <c>OnAnimatorMove</c> moves the transform by <c>Animator.deltaPosition</c> times the
        /// style's root-motion scale and turns it by <c>deltaRotation</c>. Works on humanoid and generic rigs.
        /// </summary>
        AnimatorDelta,
        /// <summary>
        /// The style job scales <c>AnimationStream.velocity</c> in <c>ProcessRootMotion</c> and Unity applies root motion as
        /// usual (<c>Animator.ApplyBuiltinRootMotion</c>, so Rigidbody characters move as Unity moves them). Generic rigs
        /// only: on humanoids Unity ignores the write (IN-41394, Won't Fix) and the character travels at the neutral's speed.
        /// </summary>
        StreamVelocity,
    }

    /// <summary>How StylePlayer moves the clip on the timeline path (one non-gait set).</summary>
    enum TimelineClipDrive
    {
        /// <summary>One <c>SetTime</c> a frame at speed 0 (Unity streams the root motion between the two times, as observed, not documented).</summary>
        SetTimeEachFrame,
        /// <summary>
        /// <c>SetSpeed</c> each frame so that Unity advances the clip to the target time itself (root motion streams as for
        /// any playing clip); a target behind the clip is set, that frame's root motion discarded.
        /// </summary>
        SpeedToTarget,
    }
}

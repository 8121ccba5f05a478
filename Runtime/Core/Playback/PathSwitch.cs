#nullable enable
namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// What a player does when a rebind moves it between the application model's two paths (gaits, the clip advanced at
    /// the style's cadence; one non-gait set, the clip set to the style's timeline each frame), so that no frame of the
    /// switch moves the root backwards or further than the clip's own travel in a frame:
    /// <list type="bullet">
    /// <item>into the gait path the clip keeps its time (no jump at all) and the gait clock is seeded from it, so the
    /// phase and contacts the job reads stay those of the pose the clip shows;</item>
    /// <item>into the timeline path the clip must jump to the style's start (the timeline begins there); that one
    /// evaluation's root motion is the jump, not travel, and is discarded.</item>
    /// </list>
    /// The old Unity player reset the clip with SetTime(0) twice on either switch; Unity streams even that jump as root
    /// motion (bug IN-36756, closed Won't Fix), so the character leapt back by the clip's travel since its start.
    /// </summary>
    internal static class PathSwitch
    {
        /// <summary>
        /// The clock after a rebind from a model on <paramref name="wasTimeline"/>'s path to <paramref name="model"/>,
        /// with the clip at local time <paramref name="clipSeconds"/>; <paramref name="discardRootMotion"/> says whether
        /// the next evaluation's root motion must be dropped (the clip will jump).
        /// </summary>
        public static StyleClock Rebound(bool wasTimeline, StyleApplication model, in StyleClock clock, double clipSeconds, out bool discardRootMotion)
        {
            bool timeline = !model.UsesPhase;
            discardRootMotion = false;
            if (timeline == wasTimeline) return clock; // the same path: the clock runs on
            if (timeline)
            {
                // The style's timeline starts over: the clip jumps to its first target time next frame.
                discardRootMotion = true;
                return new StyleClock { Seconds = clock.Seconds };
            }
            // The gait path at the clip's own time: the pose clock counts target frames of the clip (its phase samples),
            // so the clip's time in frames is where the gait stands.
            double frame = (clipSeconds > 0 ? clipSeconds : 0) * model.FrameRate;
            return new StyleClock { Seconds = clock.Seconds, PoseFrame = frame, PathFrame = frame, Progress = frame / (model.TargetFrames - 1) };
        }

        /// <summary>
        /// The timeline path's documented alternative to setting the clip's time each frame: the speed that takes the clip
        /// from <paramref name="nowSeconds"/> to <paramref name="targetSeconds"/> over the coming frame of
        /// <paramref name="deltaSeconds"/>, so Unity advances the clip itself and streams its root motion as for any
        /// playing clip. False when the target lies behind the clip (or no time passes): the clip must be set (a jump, whose
        /// root motion the player discards).
        /// </summary>
        public static bool TrySpeedTo(double nowSeconds, double targetSeconds, double deltaSeconds, out double speed)
        {
            speed = 0;
            double ahead = targetSeconds - nowSeconds;
            if (!(deltaSeconds > 0) || double.IsInfinity(deltaSeconds) || ahead < -JumpToleranceSeconds) return false;
            speed = ahead > 0 ? ahead / deltaSeconds : 0;
            return true;
        }

        // A target this far behind the clip is rounding, not a jump back.
        const double JumpToleranceSeconds = 1e-6;
    }
}

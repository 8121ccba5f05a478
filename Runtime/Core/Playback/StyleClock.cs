namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Where a styled playback is: the clocks <see cref="StyleApplication.Advance"/> moves by each frame's time step.
    /// Plain fields, so a player keeps it by value.
    /// </summary>
    public struct StyleClock
    {
        /// <summary>Output time since the start, seconds (what a per-frame term on the output's own time reads).</summary>
        public double Seconds;
        /// <summary>Gaits: the pose clock, target frames (analysis rate) since the start, unwrapped; advances at 1 / cadence.</summary>
        public double PoseFrame;
        /// <summary>Gaits: how far along the target's path the root is, target frames; advances at the speed ratio.</summary>
        public double PathFrame;
        /// <summary>Other actions: progress through the style's timeline, 0..1 (the CoTW path).</summary>
        public double Progress;
    }

    /// <summary>What the model says about one instant: the target frames to pose, the phase, the path and the timeline position.</summary>
    public struct StyleFrame
    {
        /// <summary>The target frames (analysis rate) that make the pose, and the gait phase.</summary>
        public PoseSample Pose;
        /// <summary>Target frame whose root path position and walking direction the root takes, clamped to the target.</summary>
        public double PathFrame;
        /// <summary>Progress through the style's timeline, 0..1 (the coordinate of timeline tables; gaits: the share of the path covered).</summary>
        public double Progress;
        /// <summary>Output time, seconds.</summary>
        public double Seconds;
        /// <summary>
        /// The target's own time the pose shows, seconds (<see cref="PoseSample.FrameA"/> over the model's rate): on the
        /// timeline path, where the style's timeline maps each instant to one target instant, the time a player sets its
        /// clip to each frame (the Unity player's <c>SetTime</c>), the same value <c>apply --runtime</c> poses.
        /// </summary>
        public double TargetSeconds;
    }
}

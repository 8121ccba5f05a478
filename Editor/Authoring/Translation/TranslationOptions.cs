using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>What sets the duration of a gait translation.</summary>
    public enum GaitDuration
    {
        /// <summary>The style's walking speed: the result covers the target's path at the style's speed (steps at the style's cadence).</summary>
        Speed,
        /// <summary>The cadence alone: the target retimed uniformly by the temporal feature, as for non-gaits.</summary>
        Cadence,
    }

    /// <summary>Settings of a style translation.</summary>
    public sealed class TranslationOptions
    {
        /// <summary>Style weight w of Eq. 1: 0 gives the neutral back, 1 the style as extracted, &gt; 1 exaggerates.</summary>
        public double Weight { get; set; } = 1;
        /// <summary>
        /// How features map onto the target: Auto uses the phase path when the set was extracted by phase (has a cycle form)
        /// and the target is a gait. Several sets blend by phase only: CoTW, or under Auto a set extracted by CoTW, is
        /// refused (ask for Phase to blend such a set's cycle form).
        /// </summary>
        public AlignmentMode Alignment { get; set; } = AlignmentMode.Auto;
        /// <summary>What sets a gait result's duration (needs the set's speed ratio; falls back to cadence without one).</summary>
        public GaitDuration GaitDuration { get; set; } = GaitDuration.Speed;
        /// <summary>Correct foot skate after translation (contacts from the target neutral).</summary>
        public bool FootCorrection { get; set; } = true;
        /// <summary>
        /// With foot correction, take the stance feet's skate out of the root's path too (the paper's correction, frame by
        /// frame as the player's root motion takes it: <c>RootSkateCorrection</c>), in <c>Apply</c> and <c>ApplyRuntime</c>
        /// alike. False leaves the root alone and plants the feet by the IK only.
        /// </summary>
        public bool RemoveRootSkate { get; set; } = true;
        /// <summary>Frame rate of the result, Hz; null keeps the target's rate.</summary>
        public double? OutputFrameRate { get; set; }
        /// <summary>Scale of the movement feature relative to posture (1 = as extracted).</summary>
        public double MovementScale { get; set; } = 1;

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first absurd setting.</summary>
        public void Validate()
        {
            CheckWeight(Weight);
            if (OutputFrameRate.HasValue) MotionClip.CheckFrameRate(OutputFrameRate.Value, nameof(OutputFrameRate));
            CheckMovementScale(MovementScale);
        }

        /// <summary>The style weight's range, for every way of applying a set (here and the editor's bake).</summary>
        internal static void CheckWeight(double weight)
        {
            if (double.IsNaN(weight) || weight < 0 || weight > 10)
                throw new ArgumentOutOfRangeException(nameof(Weight), weight, "The style weight must be in [0, 10].");
        }

        /// <summary>The movement scale's range, for every way of applying a set.</summary>
        internal static void CheckMovementScale(double movementScale)
        {
            if (double.IsNaN(movementScale) || movementScale < 0 || movementScale > 10)
                throw new ArgumentOutOfRangeException(nameof(MovementScale), movementScale, "The movement scale must be in [0, 10].");
        }
    }
}

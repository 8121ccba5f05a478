using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Feet
{
    /// <summary>Settings of <see cref="FootPlantCorrection"/>.</summary>
    public sealed class CorrectionOptions
    {
        /// <summary>Remove the stance feet's skate from the root's path first (the paper's correction).</summary>
        public bool CorrectRoot { get; set; } = true;
        /// <summary>Share of the skate taken out of the root, 0..1; IK removes what is left.</summary>
        public double RootCorrectionWeight { get; set; } = 1;
        /// <summary>
        /// 0 (the default) keeps the root offset accumulated from the skate for the rest of the clip, as the paper
        /// does. A positive time constant (seconds) lets it decay toward the original path, bounding how far the
        /// root drifts from its animation over a long clip; the IK then absorbs the difference at the feet.
        /// </summary>
        public double RootOffsetDecaySeconds { get; set; }
        /// <summary>Time over which the IK fades in before a contact starts, seconds (0.1 s is 3 frames at 30 fps).</summary>
        public double BlendInSeconds { get; set; } = ContactTable.DefaultBlendSeconds;
        /// <summary>Time over which the IK fades out after a contact ends, seconds: the lifted foot catches up with its animation.</summary>
        public double BlendOutSeconds { get; set; } = ContactTable.DefaultBlendSeconds;
        /// <summary>Soft IK zone as a fraction of leg length (<see cref="TwoBoneIkInput.SoftFraction"/>); 0 clamps hard.</summary>
        public double SoftFraction { get; set; } = 0.01;
        /// <summary>Knee pole bias toward the toes as a fraction of leg length (<see cref="FootPlantSettings.KneeForwardBiasFraction"/>).</summary>
        public double KneeForwardBiasFraction { get; set; } = 0.01;

        /// <summary>The defaults above.</summary>
        public static CorrectionOptions Default => new CorrectionOptions();

        /// <summary>Throws when a value is out of range.</summary>
        /// <exception cref="ArgumentException">Names the offending option.</exception>
        public void Validate()
        {
            InRange(RootCorrectionWeight, 0, 1, nameof(RootCorrectionWeight));
            InRange(RootOffsetDecaySeconds, 0, double.MaxValue, nameof(RootOffsetDecaySeconds));
            InRange(BlendInSeconds, 0, 10, nameof(BlendInSeconds));
            InRange(BlendOutSeconds, 0, 10, nameof(BlendOutSeconds));
            InRange(SoftFraction, 0, 0.5, nameof(SoftFraction));
            InRange(KneeForwardBiasFraction, 0, 1, nameof(KneeForwardBiasFraction));
        }

        static void InRange(double value, double min, double max, string name)
        {
            if (!(value >= min && value <= max))
                throw new ArgumentException($"{name} must be in {min}..{max}, got {value}.", name);
        }
    }
}

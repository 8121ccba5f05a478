#nullable enable
using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Authoring.Rigs
{
    /// <summary>Gait phase of a humanoid clip from its foot IK goal heights ("LeftFootT.y", "RightFootT.y").</summary>
    public static class HumanoidGait
    {
        /// <summary>Centimetres per humanoid unit: goal heights are in the humanoid's normalised units, about metres for an adult.</summary>
        public const double CentimetresPerUnit = RigScale.CentimetresPerUnityUnit;

        /// <summary>
        /// The phase from the two goal-height signals (humanoid units, one sample per frame at <paramref name="frameRate"/>),
        /// or null when the clip shows no alternating steps (see <see cref="GaitPhase.FromFootHeights"/>).
        /// </summary>
        /// <exception cref="ArgumentException">The signals differ in length.</exception>
        public static GaitPhase? PhaseFromGoalHeights(double[] leftFootY, double[] rightFootY, double frameRate)
        {
            if (leftFootY == null) throw new ArgumentNullException(nameof(leftFootY));
            if (rightFootY == null) throw new ArgumentNullException(nameof(rightFootY));
            if (leftFootY.Length != rightFootY.Length)
                throw new ArgumentException($"Foot goal heights have {leftFootY.Length} and {rightFootY.Length} samples.", nameof(rightFootY));
            var left = new double[leftFootY.Length];
            var right = new double[rightFootY.Length];
            for (int i = 0; i < left.Length; i++)
            {
                left[i] = leftFootY[i] * CentimetresPerUnit;
                right[i] = rightFootY[i] * CentimetresPerUnit;
            }
            return GaitPhase.FromFootHeights(left, right, frameRate);
        }
    }
}

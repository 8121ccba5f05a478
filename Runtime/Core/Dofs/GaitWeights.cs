using System;

namespace MotionStyle.Core.Dofs
{
    /// <summary>
    /// DOF weights for gaits, after the paper: thighs and shoulders 2, hands and feet 1, toes and fingers 0, others 1.
    /// BVH joints and Unity generic-rig bones share one name classifier, <see cref="BodyParts.OfBone"/>, and one preset,
    /// <see cref="BodyPartWeights.Gait"/>, so a rig's DOFs weigh the same whichever way it reaches the extractor.
    /// </summary>
    public static class GaitWeights
    {
        // The preset as an array indexed by BodyPart; read only.
        static readonly double[] Preset = BodyPartWeights.Gait().ToArray();

        /// <summary>Weight of every DOF of the joint named <paramref name="jointName"/>.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="jointName"/> is null.</exception>
        public static double ForJoint(string jointName) => Preset[(int)BodyParts.OfBone(jointName)];
    }
}

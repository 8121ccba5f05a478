namespace MotionStyle.Core.Dofs
{
    /// <summary>
    /// The body part a DOF belongs to: what DOF weight presets are keyed by. Humanoid muscles and generic-rig bones both
    /// map onto it (<see cref="BodyParts"/>).
    /// </summary>
    public enum BodyPart
    {
        /// <summary>Root height ("RootT.y" or the motion root's local height).</summary>
        Root,
        /// <summary>Hips, spine, chest and upper chest.</summary>
        Torso,
        /// <summary>Neck.</summary>
        Neck,
        /// <summary>Head.</summary>
        Head,
        /// <summary>Eyes and jaw.</summary>
        Face,
        /// <summary>Shoulder (clavicle).</summary>
        Shoulder,
        /// <summary>Upper arm: the shoulder joint's swing and twist ("Left Arm Down-Up").</summary>
        UpperArm,
        /// <summary>Forearm (elbow).</summary>
        Forearm,
        /// <summary>Hand (wrist).</summary>
        Hand,
        /// <summary>Thumb and fingers.</summary>
        Fingers,
        /// <summary>Thigh: the hip joint ("Left Upper Leg Front-Back").</summary>
        UpperLeg,
        /// <summary>Lower leg (knee).</summary>
        LowerLeg,
        /// <summary>Foot (ankle).</summary>
        Foot,
        /// <summary>Toes.</summary>
        Toes,
        /// <summary>Anything the name does not tell (props, tails, extra bones).</summary>
        Other,
    }
}

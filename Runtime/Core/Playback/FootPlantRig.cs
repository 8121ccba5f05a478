#nullable enable
namespace MotionStyle.Core.Playback
{
    /// <summary>Where a player's foot plant reads the legs from.</summary>
    internal enum LegSource
    {
        /// <summary>No legs: the feet are not planted.</summary>
        None,
        /// <summary>The leg joints (generic rigs: the ones set on the player; humanoids: the avatar's bone Transforms).</summary>
        Bones,
        /// <summary>
        /// Humanoids without bone Transforms ("Optimize Game Objects"): the IK foot goals alone. The toe pivot is lost (the
        /// toe is taken at the ankle) and the toe-down height comes from a leg as long as the avatar's human scale.
        /// </summary>
        HumanGoals,
    }

    /// <summary>
    /// Decides how a player plants the feet on a rig, and what it must say about it once: a humanoid whose bone
    /// Transforms were optimized away still has its IK goals, so its feet are planted from those instead of being
    /// silently left to slide.
    /// </summary>
    internal static class FootPlantRig
    {
        /// <summary>The leg source for a rig, and the one-line note to log (null: nothing to say).</summary>
        /// <param name="humanoid">The Animator is humanoid.</param>
        /// <param name="legBonesFound">Humanoids: the avatar's upper leg, lower leg and foot Transforms exist; generic rigs: the player's legs are complete.</param>
        /// <param name="hasContacts">The neutral's foot contacts are known (bound, from a set, or assumed from the gait phase).</param>
        /// <param name="note">The line to log once, or null.</param>
        public static LegSource Choose(bool humanoid, bool legBonesFound, bool hasContacts, out string? note)
        {
            note = null;
            if (!hasContacts) return LegSource.None;
            if (legBonesFound) return LegSource.Bones;
            if (!humanoid) return LegSource.None; // a generic rig without legs set: nothing to plant, as documented on the leg fields
            note = "this humanoid has no bone Transforms (Optimize Game Objects); the feet are planted from the IK goals alone, " +
                   "without the toe pivot (un-optimize the leg bones, or expose them, to keep it)";
            return LegSource.HumanGoals;
        }

        /// <summary>The leg length the toe-down height is scaled by when only the goals are known: the avatar's human scale (1 = Unity's default humanoid, a leg of about a metre), world units.</summary>
        public static double GoalsLegLength(double humanScale) => humanScale > 0 && !double.IsInfinity(humanScale) ? humanScale : 1;
    }
}

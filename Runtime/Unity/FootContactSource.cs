namespace MotionStyle
{
    /// <summary>Where <see cref="StylePlayer"/>'s foot contacts come from (<see cref="StylePlayer.ContactSource"/>).</summary>
    public enum FootContactSource
    {
        /// <summary>No contacts: no set is a gait and no neutral was bound, so the feet are not planted.</summary>
        None,
        /// <summary>The neutral clip's own contacts, baked into its <see cref="StyleNeutralBinding"/>.</summary>
        BoundNeutral,
        /// <summary>The contacts of the neutral the set was extracted against.</summary>
        ReferenceNeutral,
        /// <summary>No contacts were measured: stance assumed from the gait phase.</summary>
        AssumedFromGaitPhase,
    }
}

namespace MotionStyle.Core.Playback
{
    /// <summary>Where a player's foot contacts come from (<c>StylePlayer.ContactSource</c>; chosen by <see cref="FootContactChoice"/>).</summary>
    public enum FootContactSource
    {
        /// <summary>No contacts: no set is a gait and no neutral was bound, so the feet are not planted.</summary>
        None,
        /// <summary>The neutral clip's own contacts, measured into its neutral binding.</summary>
        BoundNeutral,
        /// <summary>The contacts of the neutral the set was extracted against.</summary>
        ReferenceNeutral,
        /// <summary>No contacts were measured: stance assumed from the gait phase.</summary>
        AssumedFromGaitPhase,
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Decides which foot contacts a player plants the feet by, and builds their weight table (<see cref="ContactTable"/>),
    /// at bind time: the neutral clip's own contacts from its binding first; else those a set kept of the neutral it was
    /// extracted against, when that neutral is the clip playing (another clip's stances would plant the feet at the
    /// wrong times); else, when a set plays by gait phase, stance assumed from the phase; else none (the feet are not
    /// planted). Where the legs are read from is <see cref="FootPlantRig"/>'s decision, which takes this one's answer.
    /// </summary>
    internal static class FootContactChoice
    {
        /// <summary>Ease time of the contact weights before and after each stance, seconds.</summary>
        public const double BlendSeconds = ContactTable.DefaultBlendSeconds;

        /// <summary>
        /// The first set whose kept neutral contacts are of <paramref name="clipName"/>, or -1: the one a player may
        /// take the contacts of when the clip has no binding.
        /// </summary>
        /// <param name="sets">Per set, in list order: the name of the neutral it was extracted against (null: none), whether it kept that neutral's contacts, and its frame rate (the contacts' rate; 0: unknown).</param>
        /// <param name="clipName">The neutral clip playing.</param>
        public static int ReferenceSet(IReadOnlyList<(string? NeutralName, bool HasContacts, double FrameRate)> sets, string? clipName)
        {
            if (sets == null) throw new ArgumentNullException(nameof(sets));
            for (int i = 0; i < sets.Count; i++)
                if (sets[i].HasContacts && sets[i].FrameRate > 0 && sets[i].NeutralName != null && sets[i].NeutralName == clipName)
                    return i;
            return -1;
        }

        /// <summary>The source of the contacts, and their weight table (null for <see cref="FootContactSource.None"/>).</summary>
        /// <param name="bound">The clip's contacts from its neutral binding, or null.</param>
        /// <param name="reference">The contacts of <see cref="ReferenceSet"/>'s set, or null.</param>
        /// <param name="anyPlaysByPhase">Some bound set plays a table on the gait phase (a cycle form).</param>
        /// <param name="looped">The clip loops (the table is periodic, its ramps wrap across the seam).</param>
        /// <param name="table">The two-channel weight table, or null.</param>
        /// <param name="slot">The table's slot (default when there is none).</param>
        /// <exception cref="ArgumentException">Contacts of fewer than 2 frames.</exception>
        public static FootContactSource Choose(FootContacts? bound, FootContacts? reference, bool anyPlaysByPhase, bool looped,
            out float[]? table, out StyleSlot slot)
        {
            slot = default;
            if (bound != null)
            {
                table = ContactTable.FromContacts(bound, BlendSeconds, looped, out slot);
                return FootContactSource.BoundNeutral;
            }
            if (reference != null)
            {
                table = ContactTable.FromContacts(reference, BlendSeconds, looped, out slot);
                return FootContactSource.ReferenceNeutral;
            }
            if (anyPlaysByPhase)
            {
                table = ContactTable.FromGaitPhase(CycleForm.DefaultSamples, ContactTable.DefaultStanceFraction, ContactTable.DefaultBlendCycles, out slot);
                return FootContactSource.AssumedFromGaitPhase;
            }
            table = null;
            return FootContactSource.None;
        }
    }
}

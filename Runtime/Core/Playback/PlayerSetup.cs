#nullable enable
using System;

namespace MotionStyle.Core.Playback
{
    /// <summary>What a change of a player's setup needs: nothing, the binding rebuilt in place, or the playback restarted.</summary>
    internal enum SetupChange
    {
        /// <summary>Nothing the playback uses changed.</summary>
        None,
        /// <summary>The binding (legs, neutral binding asset) changed: rebuild the job's data, the clip plays on.</summary>
        Rebind,
        /// <summary>The neutral clip changed: a new playback (graph) for the new clip.</summary>
        Restart,
    }

    /// <summary>
    /// The references a player's playback was built from (the neutral clip, the neutral binding asset, the generic legs'
    /// joints), kept so that an edit made behind the setters (the Unity Inspector writes serialized fields directly)
    /// can be told apart from no edit, and answered as the setters would answer it. Compared by reference.
    /// </summary>
    internal readonly struct PlayerSetup
    {
        readonly object?[] _legs;

        /// <summary>Records a setup; <paramref name="legJoints"/> is copied.</summary>
        public PlayerSetup(object? clip, object? binding, object?[] legJoints)
        {
            Clip = clip;
            Binding = binding;
            _legs = (object?[])(legJoints ?? throw new ArgumentNullException(nameof(legJoints))).Clone();
        }

        /// <summary>The neutral clip.</summary>
        public object? Clip { get; }
        /// <summary>The neutral binding asset.</summary>
        public object? Binding { get; }

        /// <summary>What going from this setup to <paramref name="edited"/> needs (the largest change wins).</summary>
        public SetupChange ChangeTo(in PlayerSetup edited)
        {
            if (!ReferenceEquals(Clip, edited.Clip)) return SetupChange.Restart;
            if (!ReferenceEquals(Binding, edited.Binding)) return SetupChange.Rebind;
            object?[] a = _legs ?? Array.Empty<object?>(), b = edited._legs ?? Array.Empty<object?>();
            if (a.Length != b.Length) return SetupChange.Rebind;
            for (int i = 0; i < a.Length; i++)
                if (!ReferenceEquals(a[i], b[i])) return SetupChange.Rebind;
            return SetupChange.None;
        }
    }
}

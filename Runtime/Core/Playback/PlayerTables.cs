#nullable enable
using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>One set's tables as a player binds it (<see cref="PlayerTables.Of"/>).</summary>
    internal readonly struct PlayerSetTables
    {
        public PlayerSetTables(StyleTable full, StyleTable postureOnly, ResidualTable? residual, string? directionNote)
        {
            Full = full; PostureOnly = postureOnly; Residual = residual; DirectionNote = directionNote;
        }

        /// <summary>The whole style (posture and movement) for the channels.</summary>
        public StyleTable Full { get; }
        /// <summary>Posture only, which <see cref="DirectionFollower"/> cross-fades to when the clip travels against the set's direction.</summary>
        public StyleTable PostureOnly { get; }
        /// <summary>The movement residual, played beside a cycle form only; null otherwise or when the direction rule drops it.</summary>
        public ResidualTable? Residual { get; }
        /// <summary>What the direction rule leaves out of a cycle form for the clip's direction (<see cref="DirectionRule.Note"/>), or null.</summary>
        public string? DirectionNote { get; }
        /// <summary>Whether the set plays on the gait phase (a cycle form), not on time.</summary>
        public bool PlaysByPhase => Full.Coordinate == TableCoordinate.GaitPhase;
    }

    /// <summary>
    /// Decides how a player lays out each bound set (what the Unity binder used to decide itself): whether the binding
    /// plays the model's timeline path, and each set's tables for the clip's channels. One set that does not play by
    /// phase (no cycle form, or extracted by CoTW) is on the timeline path: its table is the style's own open timeline,
    /// read at the model's progress, as <c>apply --runtime</c>'s <c>BoundStyle</c> tabulates it. Several timeline sets
    /// (which the model refuses to blend) keep clip-time tables through the measured alignment. A cycle form loops with
    /// the clip and brings its residual and the direction rule's note.
    /// </summary>
    internal static class PlayerTables
    {
        /// <summary>
        /// <paramref name="set"/> in the rig's frame: sets extracted from BVH are right-handed, and a generic rig (a BVH
        /// imported mirrored in X) gets them mirrored once, here; humanoid muscles have no handedness.
        /// </summary>
        public static SecondaryFeatureSet InRigFrame(SecondaryFeatureSet set, bool humanoid) =>
            !humanoid && FrameMirror.IsBvhFrame(set) ? FrameMirror.BvhToUnity(set) : set;

        /// <summary>Whether a binding of <paramref name="setCount"/> sets, the first <paramref name="first"/>, plays the model's timeline path.</summary>
        public static bool PlaysTimeline(int setCount, SecondaryFeatureSet first)
        {
            if (first == null) throw new ArgumentNullException(nameof(first));
            return setCount == 1 && !StyleTable.PlaysByPhase(first);
        }

        /// <summary>Tabulates <paramref name="set"/> for a player's channels.</summary>
        /// <param name="set">The set, in the rig's frame (mirrored already where the rig needs it).</param>
        /// <param name="timeline">The binding plays the timeline path (<see cref="PlaysTimeline"/>).</param>
        /// <param name="channelOfDof">For each DOF of the set, the channel it drives, or -1.</param>
        /// <param name="channels">The rig's channel count.</param>
        /// <param name="looped">The neutral clip loops.</param>
        /// <param name="clipFrameOfStyleFrame">The neutral binding's alignment of the set (the clip's frame per set frame), or null.</param>
        /// <param name="clipTravel">Which way the neutral clip travels (what of a cycle form transfers, <see cref="DirectionRule"/>).</param>
        /// <exception cref="ArgumentException">As <see cref="StyleTable.TabulateForDirections"/>.</exception>
        public static PlayerSetTables Of(SecondaryFeatureSet set, bool timeline, int[] channelOfDof, int channels, bool looped,
            double[]? clipFrameOfStyleFrame, TravelDirection clipTravel)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            StyleTable.TabulateForDirections(set, channelOfDof, channels, looped && !timeline,
                timeline ? null : PlayerModel.StyleFramesOfClipFrames(clipFrameOfStyleFrame), 1, out StyleTable full, out StyleTable postureOnly);
            bool byPhase = full.Coordinate == TableCoordinate.GaitPhase;
            // The residual plays beside a cycle form only (a timeline table already holds the whole movement), with the full table.
            ResidualTable? residual = byPhase ? ResidualTable.Tabulate(set, channelOfDof, 1, set.Source.Travel) : null;
            string? note = byPhase ? DirectionRule.Note(set.Source.Travel, clipTravel) : null;
            return new PlayerSetTables(full, postureOnly, residual, note);
        }
    }
}

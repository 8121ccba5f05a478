#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Options
{
    /// <summary>
    /// The words of every choice option, for the CLI (<c>--omega-mode sequence</c>) and the Unity batch
    /// (<c>-omegaMode sequence</c>) alike, and the one parser that maps a word to its value with one error message. The
    /// modes a set records use the words its <c>.sfset</c> file is written with (Core's table); words match in any case.
    /// </summary>
    public static class OptionChoices
    {
        // The modes only command lines choose (a set does not record them).
        static readonly ModeWords<CotwSlackMode> SlackMode = new(("boundary", CotwSlackMode.PerBoundary), ("cumulative", CotwSlackMode.Cumulative));
        static readonly ModeWords<GaitDuration> GaitDurationWords = new(("speed", GaitDuration.Speed), ("cadence", GaitDuration.Cadence));
        static readonly ModeWords<RigType> Rig = new(("auto", RigType.Auto), ("humanoid", RigType.Humanoid), ("generic", RigType.Generic));

        static readonly Dictionary<Type, object> Tables = new Dictionary<Type, object>
        {
            [typeof(RotationMode)] = SetModeWords.Rotation,
            [typeof(OmegaMode)] = SetModeWords.Omega,
            [typeof(CueFit)] = SetModeWords.CueFit,
            [typeof(NeutralSearch)] = SetModeWords.NeutralSearch,
            [typeof(AlignmentMode)] = SetModeWords.Alignment,
            [typeof(TemporalRatio)] = SetModeWords.Temporal,
            [typeof(CotwSlackMode)] = SlackMode,
            [typeof(GaitDuration)] = GaitDurationWords,
            [typeof(RigType)] = Rig,
        };

        /// <summary>The value of <typeparamref name="T"/> named <paramref name="word"/> (any case).</summary>
        /// <exception cref="ArgumentException">No value has that word; the message names <paramref name="option"/> and lists the words.</exception>
        public static T Parse<T>(string? word, string option) where T : struct, Enum
        {
            ModeWords<T> table = Table<T>();
            if (table.TryParse(word, StringComparison.OrdinalIgnoreCase, out T value)) return value;
            throw NotOneOf(option, word, table.Words);
        }

        /// <summary>The value named <paramref name="word"/> (any case) among <paramref name="choices"/>, for a choice
        /// only one command has (<c>--residual off</c>).</summary>
        /// <exception cref="ArgumentException">No choice has that name; the message names the option and lists the words.</exception>
        public static T Parse<T>(string? word, string option, params (string Word, T Value)[] choices)
        {
            foreach (var c in choices) if (string.Equals(c.Word, word, StringComparison.OrdinalIgnoreCase)) return c.Value;
            throw NotOneOf(option, word, Array.ConvertAll(choices, c => c.Word));
        }

        /// <summary>The word of <paramref name="value"/> (as a set file, a summary or a default shows it).</summary>
        public static string Word<T>(T value) where T : struct, Enum => Table<T>().Word(value);

        /// <summary>Every word of <typeparamref name="T"/>, for help text.</summary>
        public static string[] Words<T>() where T : struct, Enum => Table<T>().Words;

        static ModeWords<T> Table<T>() where T : struct, Enum =>
            Tables.TryGetValue(typeof(T), out object? table) ? (ModeWords<T>)table
                : throw new ArgumentException($"{typeof(T).Name} is not a choice option.", nameof(T));

        static ArgumentException NotOneOf(string option, string? word, string[] words) =>
            new ArgumentException($"{option} '{word}' is not one of: {string.Join(", ", words)}.");
    }
}

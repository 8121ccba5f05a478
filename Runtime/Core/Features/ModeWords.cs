#nullable enable
using System;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Core.Features
{
    /// <summary>
    /// The word each value of a mode enum is written as: in <c>.sfset</c> files (exactly, so files keep their bytes), in
    /// Unity assets (which keep strings, so assets saved before the enums existed keep their data) and on command lines
    /// (any case: <c>--omega-mode perdof</c>). One table per enum, so the three cannot drift apart.
    /// </summary>
    internal sealed class ModeWords<T> where T : struct, Enum
    {
        readonly (string Word, T Value)[] _choices;

        public ModeWords(params (string Word, T Value)[] choices) { _choices = choices; }

        /// <summary>Every word, in the table's order (the first is listed first in help and errors).</summary>
        public string[] Words => Array.ConvertAll(_choices, c => c.Word);

        /// <summary>The word of <paramref name="value"/>.</summary>
        /// <exception cref="ArgumentOutOfRangeException">The value is not one of the enum's (a cast integer).</exception>
        public string Word(T value)
        {
            foreach (var c in _choices)
                if (c.Value.Equals(value)) return c.Word;
            throw new ArgumentOutOfRangeException(nameof(value), value, $"{typeof(T).Name} has no value {value}.");
        }

        /// <summary>The value written as <paramref name="word"/>; files match exactly, command lines in any case.</summary>
        public bool TryParse(string? word, StringComparison comparison, out T value)
        {
            foreach (var c in _choices)
                if (string.Equals(c.Word, word, comparison)) { value = c.Value; return true; }
            value = default;
            return false;
        }

        /// <summary>The value written as <paramref name="word"/>, or <paramref name="fallback"/> for a word no table has
        /// (an asset edited by hand; the JSON reader refuses such words instead).</summary>
        public T ParseOr(string? word, T fallback) => TryParse(word, StringComparison.Ordinal, out T v) ? v : fallback;
    }

    /// <summary>The words of the modes a set records, of the DOF encoding and of the direction of travel.</summary>
    internal static class SetModeWords
    {
        public static readonly ModeWords<OmegaMode> Omega = new(("perDof", OmegaMode.PerDof), ("sequence", OmegaMode.Sequence));
        public static readonly ModeWords<CueFit> CueFit = new(("leastSquares", Features.CueFit.LeastSquares), ("interpolating", Features.CueFit.Interpolating));
        public static readonly ModeWords<NeutralSearch> NeutralSearch = new(("screened", Features.NeutralSearch.Screened), ("exhaustive", Features.NeutralSearch.Exhaustive));
        public static readonly ModeWords<AlignmentMode> Alignment = new(("auto", AlignmentMode.Auto), ("phase", AlignmentMode.Phase), ("cotw", AlignmentMode.Cotw));
        public static readonly ModeWords<TemporalRatio> Temporal = new(("cycle", TemporalRatio.Cycle), ("length", TemporalRatio.Length));
        public static readonly ModeWords<RotationMode> Rotation = new(("logMap", RotationMode.LogMap), ("euler", RotationMode.Euler));
        public static readonly ModeWords<TravelDirection> Travel = new(("forward", TravelDirection.Forward), ("backward", TravelDirection.Backward),
            ("left", TravelDirection.Left), ("right", TravelDirection.Right), ("inPlace", TravelDirection.InPlace));
    }
}

using System;
using System.Linq;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Features;
using MotionStyle.Authoring.Signal;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// The words of every choice option (<c>--alignment cotw</c>), once for all commands, and the one parser that maps a
/// word to its value, so extract, batch and evaluate accept the same words for the same setting.
/// </summary>
public static class OptionChoices
{
    /// <summary><c>--dof-mode</c>.</summary>
    public static readonly (string Name, RotationMode Value)[] DofMode = { ("logmap", RotationMode.LogMap), ("euler", RotationMode.Euler) };
    /// <summary><c>--omega-mode</c>.</summary>
    public static readonly (string Name, OmegaMode Value)[] OmegaMode = { ("perdof", Authoring.Features.OmegaMode.PerDof), ("sequence", Authoring.Features.OmegaMode.Sequence) };
    /// <summary><c>--cue-fit</c>.</summary>
    public static readonly (string Name, CueFit Value)[] CueFit = { ("leastsquares", Authoring.Signal.CueFit.LeastSquares), ("interpolating", Authoring.Signal.CueFit.Interpolating) };
    /// <summary><c>--alignment</c>.</summary>
    public static readonly (string Name, AlignmentMode Value)[] Alignment = { ("auto", AlignmentMode.Auto), ("phase", AlignmentMode.Phase), ("cotw", AlignmentMode.Cotw) };
    /// <summary><c>--cotw-slack-mode</c>.</summary>
    public static readonly (string Name, CotwSlackMode Value)[] SlackMode = { ("boundary", CotwSlackMode.PerBoundary), ("cumulative", CotwSlackMode.Cumulative) };
    /// <summary><c>--neutral-search</c>.</summary>
    public static readonly (string Name, NeutralSearch Value)[] NeutralSearch = { ("screened", Authoring.Alignment.NeutralSearch.Screened), ("exhaustive", Authoring.Alignment.NeutralSearch.Exhaustive) };
    /// <summary><c>--temporal</c>.</summary>
    public static readonly (string Name, TemporalRatio Value)[] Temporal = { ("cycle", TemporalRatio.Cycle), ("length", TemporalRatio.Length) };
    /// <summary><c>--gait-duration</c>.</summary>
    public static readonly (string Name, GaitDuration Value)[] GaitDuration = { ("speed", Authoring.Translation.GaitDuration.Speed), ("cadence", Authoring.Translation.GaitDuration.Cadence) };

    /// <summary>The value named <paramref name="value"/> (case-insensitive) among <paramref name="choices"/>.</summary>
    /// <exception cref="ArgumentException">No choice has that name; the message names the option and lists the words.</exception>
    public static T Parse<T>(string value, string option, params (string Name, T Value)[] choices)
    {
        foreach (var c in choices) if (string.Equals(c.Name, value, StringComparison.OrdinalIgnoreCase)) return c.Value;
        throw new ArgumentException($"{option} '{value}' is not one of: {string.Join(", ", choices.Select(c => c.Name))}.");
    }
}

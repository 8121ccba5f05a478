using System.Collections.Generic;
using System.Linq;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// What the commands' <c>--json</c> output is built with: Core's JSON DOM and writer, the one JSON stack of the package
/// (sets, batch summaries, evaluation reports and these summaries alike), so numbers are written the same exact way
/// everywhere.
/// </summary>
static class CliJson
{
    /// <summary>A number, or null where there is none (or it is not finite: JSON has no NaN).</summary>
    public static JsonValue NumberOrNull(double? value) =>
        value.HasValue && !double.IsNaN(value.Value) && !double.IsInfinity(value.Value) ? JsonValue.From(value.Value) : JsonValue.Null;

    /// <summary>A string, or null.</summary>
    public static JsonValue StringOrNull(string? value) => value == null ? JsonValue.Null : JsonValue.From(value);

    /// <summary>An array of strings.</summary>
    public static JsonValue Strings(IEnumerable<string> values) => JsonValue.Array(values.Select(JsonValue.From));

    /// <summary>The indented text of <paramref name="value"/>.</summary>
    public static string Text(JsonValue value) => JsonWriter.Write(value, true).TrimEnd('\n');
}

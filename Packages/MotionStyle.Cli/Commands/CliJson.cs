using System.Collections.Generic;
using System.Linq;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Reports;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// What the commands' <c>--json</c> output is built with: Core's JSON DOM and writer, the one JSON stack of the package
/// (sets, batch summaries, evaluation reports and these summaries alike), so numbers are written the same exact way
/// everywhere. Optional values: <see cref="JsonValues"/> (Authoring's, shared with the batch summary).
/// </summary>
static class CliJson
{
    /// <summary>An array of strings.</summary>
    public static JsonValue Strings(IEnumerable<string> values) => JsonBuild.Array(values.Select(JsonBuild.From));

    /// <summary>The indented text of <paramref name="value"/>.</summary>
    public static string Text(JsonValue value) => JsonWriter.Write(value, true).TrimEnd('\n');
}

#nullable enable
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Reports
{
    /// <summary>The optional values of a report in Core's JSON DOM (the batch summary's and the CLI's --json alike).</summary>
    internal static class JsonValues
    {
        /// <summary>A number, or null where there is none or it is not finite (JSON has no NaN).</summary>
        public static JsonValue NumberOrNull(double? d) =>
            d.HasValue && !double.IsNaN(d.Value) && !double.IsInfinity(d.Value) ? JsonBuild.From(d.Value) : JsonBuild.Null;

        /// <summary>A string, or null.</summary>
        public static JsonValue StringOrNull(string? s) => s == null ? JsonBuild.Null : JsonBuild.From(s);
    }
}

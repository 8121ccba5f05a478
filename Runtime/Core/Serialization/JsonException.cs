#nullable enable
using System;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// Malformed JSON, or a well-formed document whose shape is not what the reader expected. The message names
    /// the source, the 1-based line and column (when known), the JSON path (when known) and what was wrong, e.g.
    /// <c>walk.sfset.json:12:9: $.dofs[3].omega: expected a number but found a string "x"</c>.
    /// </summary>
    public sealed class JsonException : FormatException
    {
        /// <summary>Creates the exception from its parts; the message is composed from them.</summary>
        public JsonException(string? sourceName, int line, int column, string? jsonPath, string problem, Exception? inner = null)
            : base(Format(sourceName, line, column, jsonPath, problem), inner)
        {
            SourceName = sourceName;
            Line = line;
            Column = column;
            JsonPath = jsonPath;
            Problem = problem;
        }

        /// <summary>The file (or source name) that was parsed, or null for a document built in code.</summary>
        public string? SourceName { get; }
        /// <summary>1-based line, or 0 when the problem is not tied to a place in a source text.</summary>
        public int Line { get; }
        /// <summary>1-based column in UTF-16 code units (a tab counts as one), or 0 when unknown.</summary>
        public int Column { get; }
        /// <summary>The path of the offending value, e.g. <c>$.dofs[3].omega</c>, or null when unknown (most syntax errors).</summary>
        public string? JsonPath { get; }
        /// <summary>What was wrong, without the location.</summary>
        public string Problem { get; }

        static string Format(string? source, int line, int column, string? path, string problem)
        {
            string where = string.IsNullOrEmpty(source) ? "" : source!;
            if (line > 0) where += (where.Length > 0 ? ":" : "") + line + ":" + column;
            if (!string.IsNullOrEmpty(path)) where += (where.Length > 0 ? ": " : "") + path;
            return where.Length > 0 ? where + ": " + problem : problem;
        }
    }
}

using System;
using System.Collections.Generic;
using System.Text;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Files
{
    /// <summary>
    /// Writes a <see cref="JsonValue"/> as JSON text that <see cref="JsonReader"/> reads back to the same values:
    /// every double round-trips exactly (the shortest form, <see cref="NumberText"/>; -0 is written as 0), strings are
    /// escaped (control characters as <c>\u00XX</c>), object members keep their order.
    /// </summary>
    public static class JsonWriter
    {
        /// <summary>
        /// The JSON text of <paramref name="value"/>. Compact, or <paramref name="indented"/>: two spaces per level,
        /// arrays of numbers on one line (so a matrix is one row per line), <c>\n</c> line ends and a final
        /// newline, as a text file should have.
        /// </summary>
        /// <exception cref="InvalidOperationException">Nesting deeper than <see cref="JsonValue.MaxDepth"/> (or a value that contains itself).</exception>
        public static string Write(JsonValue value, bool indented)
        {
            var sb = new StringBuilder();
            WriteTo(sb, value, indented);
            return sb.ToString();
        }

        /// <summary>Appends the JSON text of <paramref name="value"/> to <paramref name="sb"/>; see <see cref="Write"/>.</summary>
        public static void WriteTo(StringBuilder sb, JsonValue value, bool indented)
        {
            if (sb == null) throw new ArgumentNullException(nameof(sb));
            if (value == null) throw new ArgumentNullException(nameof(value));
            WriteValue(sb, value, indented, 0);
            if (indented) sb.Append('\n');
        }

        static void WriteValue(StringBuilder sb, JsonValue value, bool indented, int depth)
        {
            switch (value.Kind)
            {
                case JsonKind.Null: sb.Append("null"); return;
                case JsonKind.Bool: sb.Append(value.RawNumber != 0 ? "true" : "false"); return;
                case JsonKind.Number: AppendNumber(sb, value.RawNumber); return;
                case JsonKind.String: JsonValue.AppendQuoted(sb, (string)value.RawPayload!); return;
                case JsonKind.Array:
                    if (value.RawPayload is JsonValue.NumberArray packed) WriteNumbers(sb, packed.Values, indented, packed.Single);
                    else WriteArray(sb, (List<JsonValue>)value.RawPayload!, indented, depth + 1);
                    return;
                default: WriteObject(sb, ((JsonValue.Members)value.RawPayload!).List, indented, depth + 1); return;
            }
        }

        static void WriteArray(StringBuilder sb, List<JsonValue> items, bool indented, int depth)
        {
            CheckDepth(depth);
            if (items.Count == 0) { sb.Append("[]"); return; }
            bool allNumbers = true;
            for (int i = 0; i < items.Count && allNumbers; i++) allNumbers = items[i].Kind == JsonKind.Number;
            sb.Append('[');
            if (!indented || allNumbers)
            {
                string separator = indented ? ", " : ",";
                for (int i = 0; i < items.Count; i++)
                {
                    if (i > 0) sb.Append(separator);
                    WriteValue(sb, items[i], indented, depth);
                }
            }
            else
            {
                for (int i = 0; i < items.Count; i++)
                {
                    sb.Append(i > 0 ? ",\n" : "\n");
                    Indent(sb, depth);
                    WriteValue(sb, items[i], true, depth);
                }
                sb.Append('\n');
                Indent(sb, depth - 1);
            }
            sb.Append(']');
        }

        static void WriteNumbers(StringBuilder sb, double[] values, bool indented, bool single)
        {
            sb.Append('[');
            for (int i = 0; i < values.Length; i++)
            {
                if (i > 0) sb.Append(indented ? ", " : ",");
                if (single) AppendSingle(sb, values[i]);
                else AppendNumber(sb, values[i]);
            }
            sb.Append(']');
        }

        static void WriteObject(StringBuilder sb, List<KeyValuePair<string, JsonValue>> members, bool indented, int depth)
        {
            CheckDepth(depth);
            if (members.Count == 0) { sb.Append("{}"); return; }
            sb.Append('{');
            for (int i = 0; i < members.Count; i++)
            {
                if (indented)
                {
                    sb.Append(i > 0 ? ",\n" : "\n");
                    Indent(sb, depth);
                }
                else if (i > 0) sb.Append(',');
                JsonValue.AppendQuoted(sb, members[i].Key);
                sb.Append(indented ? ": " : ":");
                WriteValue(sb, members[i].Value, indented, depth);
            }
            if (indented)
            {
                sb.Append('\n');
                Indent(sb, depth - 1);
            }
            sb.Append('}');
        }

        static void CheckDepth(int depth)
        {
            if (depth > JsonValue.MaxDepth)
                throw new InvalidOperationException($"Cannot write JSON nested deeper than {JsonValue.MaxDepth} levels (does a value contain itself?).");
        }

        static void Indent(StringBuilder sb, int depth) => sb.Append(' ', 2 * depth);

        /// <summary>
        /// Appends the shortest text that parses back to exactly <paramref name="d"/> (<see cref="NumberText"/>: the same
        /// text on every runtime, CoreCLR's "R" layout; -0 as 0).
        /// </summary>
        internal static void AppendNumber(StringBuilder sb, double d)
        {
            if (d == 0) { sb.Append('0'); return; }
            if (double.IsNaN(d) || double.IsInfinity(d))
                throw new InvalidOperationException("JSON has no NaN or Infinity."); // unreachable: JsonBuild.From rejects them
            NumberText.Append(sb, d);
        }

        /// <summary>
        /// Appends the shortest text that parses back to the float nearest <paramref name="d"/> (<see cref="NumberText"/>
        /// of <c>(float)d</c>). A double beyond float range is written as a double.
        /// Read back as a double, the text casts to the same float: the precision the player's float tables carry.
        /// </summary>
        internal static void AppendSingle(StringBuilder sb, double d)
        {
            float f = (float)d;
            if (float.IsInfinity(f)) { AppendNumber(sb, d); return; }
            if (f == 0) { sb.Append('0'); return; }
            NumberText.Append(sb, f);
        }
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using System.Diagnostics.CodeAnalysis;
using System.Globalization;
using System.Text;
using System.Threading;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// One node of a JSON document: null, bool, number (a finite double), string, array or object (members kept in
    /// insertion order). Every accessor checks the kind and throws <see cref="JsonException"/> naming what was
    /// expected, what was found, and where: the source, line and column for parsed values, and always the JSON path
    /// (e.g. <c>$.dofs[3].omega</c>).
    /// </summary>
    /// <remarks>
    /// A node remembers its parent and its key or index, so its path is computed only when an error needs it. A node
    /// built in code takes its place from the first container it is added to; adding the same node to a second
    /// container is allowed (it is written twice) but its path stays the first one.
    /// <para>An array holding only numbers (parsed, or built from doubles) is stored packed, as a <c>double[]</c>:
    /// <see cref="AsDoubleArray"/> is then a copy and the writer never sees per-item nodes. The item nodes are
    /// created, once, the first time <see cref="Items"/> or <see cref="Add(JsonValue)"/> needs them.</para>
    /// <para>A document that is only read may be shared between threads; one that is being changed may not.</para>
    /// </remarks>
    public sealed partial class JsonValue
    {
        /// <summary>Deepest nesting of arrays and objects that the reader accepts and the writer produces.</summary>
        public const int MaxDepth = 256;

        const int LinearLookupLimit = 8;

        readonly double _number;      // Number; Bool as 1 or 0
        object? _payload;             // string (String), List<JsonValue> or NumberArray (Array), Members (Object)
        JsonValue? _parent;
        string? _key;                 // key in the parent object
        int _index = -1;              // index in the parent array
        string? _source;              // parsed values: source name, line and column of the first character
        int _line, _column;

        JsonValue(JsonKind kind, double number, object? payload)
        {
            Kind = kind;
            _number = number;
            _payload = payload;
        }

        /// <summary>The kind of value this is.</summary>
        public JsonKind Kind { get; }

        // ---------------------------------------------------------------- accessors

        /// <summary>The number. Throws <see cref="JsonException"/> unless this is a number.</summary>
        public double AsDouble()
        {
            if (Kind != JsonKind.Number) throw WrongKind("a number");
            return _number;
        }

        /// <summary>The number as an int; throws <see cref="JsonException"/> unless it is a whole number in int range.</summary>
        public int AsInt()
        {
            if (Kind != JsonKind.Number) throw WrongKind("an integer");
            double d = _number;
            if (d != Math.Floor(d) || d < int.MinValue || d > int.MaxValue) throw WrongKind("an integer");
            return (int)d;
        }

        /// <summary>The string. Throws <see cref="JsonException"/> unless this is a string.</summary>
        public string AsString()
        {
            if (Kind != JsonKind.String) throw WrongKind("a string");
            return (string)_payload!;
        }

        /// <summary>The bool. Throws <see cref="JsonException"/> unless this is <c>true</c> or <c>false</c>.</summary>
        public bool AsBool()
        {
            if (Kind != JsonKind.Bool) throw WrongKind("true or false");
            return _number != 0;
        }

        /// <summary>The items of this array, in order. Throws <see cref="JsonException"/> unless this is an array.</summary>
        public IReadOnlyList<JsonValue> Items => ArrayList(null);

        /// <summary>The members of this object, in file (insertion) order. Throws <see cref="JsonException"/> unless this is an object.</summary>
        public IReadOnlyList<KeyValuePair<string, JsonValue>> Properties => ObjectMembers(null).List;

        /// <summary>
        /// Looks up member <paramref name="key"/> of this object; false when it is absent. Throws
        /// <see cref="JsonException"/> unless this is an object. Members nobody asks for are simply ignored.
        /// </summary>
        public bool TryGet(string key, [NotNullWhen(true)] out JsonValue? value)
        {
            if (key == null) throw new ArgumentNullException(nameof(key));
            var members = ObjectMembers(null);
            int i = members.IndexOf(key);
            value = i >= 0 ? members.List[i].Value : null;
            return value != null;
        }

        /// <summary>Member <paramref name="key"/> of this object; throws <see cref="JsonException"/> naming the key and this object's path when absent.</summary>
        public JsonValue Get(string key)
        {
            if (TryGet(key, out var value)) return value;
            throw CreateError($"missing required key '{key}'");
        }

        /// <summary>This array of numbers as a new <c>double[]</c>; the error for a non-number names that item's path.</summary>
        public double[] AsDoubleArray()
        {
            if (Kind == JsonKind.Array && _payload is NumberArray packed)
            {
                var copy = new double[packed.Values.Length];
                System.Array.Copy(packed.Values, copy, copy.Length);
                return copy;
            }
            var list = ArrayList(null, "an array of numbers");
            var result = new double[list.Count];
            for (int i = 0; i < result.Length; i++)
            {
                var item = list[i];
                if (item.Kind != JsonKind.Number) throw item.WrongKind("a number");
                result[i] = item._number;
            }
            return result;
        }

        /// <summary>
        /// This array of arrays of numbers as a new <c>double[][]</c> (one array per row). Throws
        /// <see cref="JsonException"/> unless every row is an array of numbers and all rows have the same length.
        /// </summary>
        public double[][] AsDoubleMatrix()
        {
            var list = ArrayList(null, "an array of rows (arrays of numbers)");
            var rows = new double[list.Count][];
            for (int r = 0; r < rows.Length; r++)
            {
                var row = list[r];
                if (row.Kind != JsonKind.Array) throw row.WrongKind("a row (an array of numbers)");
                rows[r] = row.AsDoubleArray();
                if (r > 0 && rows[r].Length != rows[0].Length)
                    throw row.CreateError($"expected {rows[0].Length} numbers like the first row but found {rows[r].Length}: the matrix must be rectangular");
            }
            return rows;
        }

        // ---------------------------------------------------------------- location

        /// <summary>The JSON path of this value from its root, e.g. <c>$.dofs[3].omega</c>; <c>$</c> for a root.</summary>
        public string Path
        {
            get
            {
                if (_parent == null) return "$";
                var chain = new List<JsonValue>();
                for (var v = this; v._parent != null; v = v._parent) chain.Add(v);
                var sb = new StringBuilder("$");
                for (int i = chain.Count - 1; i >= 0; i--)
                {
                    var v = chain[i];
                    if (v._key == null) sb.Append('[').Append(v._index.ToString(CultureInfo.InvariantCulture)).Append(']');
                    else if (IsIdentifier(v._key)) sb.Append('.').Append(v._key);
                    else { sb.Append('['); AppendQuoted(sb, ErrorText.Cut(v._key)); sb.Append(']'); } // a 1 MB key must not make a 1 MB message
                }
                return sb.ToString();
            }
        }

        /// <summary>
        /// An exception about this value, located like the accessors' own errors (source, line, column, path).
        /// For consumers' checks, e.g. <c>throw v.CreateError("omega must be positive")</c>.
        /// </summary>
        public JsonException CreateError(string problem) =>
            new JsonException(_source, _line, _column, Path, problem);

        JsonException WrongKind(string expected) => CreateError($"expected {expected} but found {Describe()}");

        string Describe()
        {
            switch (Kind)
            {
                case JsonKind.Null: return "null";
                case JsonKind.Bool: return _number != 0 ? "true" : "false";
                case JsonKind.Number: return "the number " + NumberText.Format(_number);
                case JsonKind.String:
                    string s = (string)_payload!;
                    var sb = new StringBuilder("a string ");
                    AppendQuoted(sb, s.Length <= 40 ? s : s.Substring(0, 40) + "...");
                    return sb.ToString();
                case JsonKind.Array:
                    int n = _payload is NumberArray p ? p.Values.Length : ((List<JsonValue>)_payload!).Count;
                    return n == 1 ? "an array of 1 item" : $"an array of {n} items";
                default: return "an object";
            }
        }

        List<JsonValue> ArrayList(string? operation, string expected = "an array")
        {
            if (Kind == JsonKind.Array) return _payload as List<JsonValue> ?? Unpack((NumberArray)_payload!);
            throw operation == null ? WrongKind(expected) : CreateError($"cannot {operation}: this is {Describe()}, not an array");
        }

        List<JsonValue> Unpack(NumberArray packed)
        {
            var values = packed.Values;
            var positions = packed.Positions;
            var list = new List<JsonValue>(values.Length);
            for (int i = 0; i < values.Length; i++)
            {
                list.Add(new JsonValue(JsonKind.Number, values[i], null)
                {
                    _parent = this, _index = i, _source = _source,
                    _line = positions == null ? 0 : positions[2 * i], _column = positions == null ? 0 : positions[2 * i + 1],
                });
            }
            // Readers on several threads agree on one list.
            return (List<JsonValue>)(Interlocked.CompareExchange(ref _payload, list, packed) == packed ? list : _payload!);
        }

        Members ObjectMembers(string? operation)
        {
            if (Kind == JsonKind.Object) return (Members)_payload!;
            throw operation == null ? WrongKind("an object") : CreateError($"cannot {operation}: this is {Describe()}, not an object");
        }

        // Raw access for the reader and writer (same assembly; no kind checks).
        internal double RawNumber => _number;
        internal object? RawPayload => _payload;

        static bool IsFinite(double d) => !double.IsNaN(d) && !double.IsInfinity(d);

        static bool IsIdentifier(string key)
        {
            if (key.Length == 0) return false;
            for (int i = 0; i < key.Length; i++)
            {
                char c = key[i];
                bool ok = c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (i > 0 && c >= '0' && c <= '9');
                if (!ok) return false;
            }
            return true;
        }

        /// <summary>The packed items of an array of numbers, with the line and column of each when parsed.</summary>
        internal sealed class NumberArray
        {
            public readonly double[] Values;
            public readonly int[]? Positions; // line, column of item i at [2i], [2i + 1]
            public bool Single;               // written at float32 precision

            public NumberArray(double[] values, int[]? positions)
            {
                Values = values;
                Positions = positions;
            }
        }

        /// <summary>Object members in order, with a lookup index built only once the object grows past a few keys.</summary>
        internal sealed class Members
        {
            public readonly List<KeyValuePair<string, JsonValue>> List = new List<KeyValuePair<string, JsonValue>>();
            Dictionary<string, int>? _index;

            public int IndexOf(string key)
            {
                if (_index != null) return _index.TryGetValue(key, out int i) ? i : -1;
                var list = List;
                for (int i = 0; i < list.Count; i++)
                    if (string.Equals(list[i].Key, key, StringComparison.Ordinal)) return i;
                return -1;
            }

            public void Set(string key, JsonValue value)
            {
                int i = IndexOf(key);
                if (i >= 0) { List[i] = new KeyValuePair<string, JsonValue>(key, value); return; }
                Append(key, value);
            }

            /// <summary>Adds a key known to be absent.</summary>
            public void Append(string key, JsonValue value)
            {
                List.Add(new KeyValuePair<string, JsonValue>(key, value));
                if (_index != null) _index.Add(key, List.Count - 1);
                else if (List.Count > LinearLookupLimit)
                {
                    _index = new Dictionary<string, int>(List.Count * 2, StringComparer.Ordinal);
                    for (int j = 0; j < List.Count; j++) _index.Add(List[j].Key, j);
                }
            }
        }

        /// <summary>Appends <paramref name="s"/> as a quoted JSON string literal.</summary>
        internal static void AppendQuoted(StringBuilder sb, string s)
        {
            sb.Append('"');
            int run = 0;
            for (int i = 0; i < s.Length; i++)
            {
                char c = s[i];
                if (c >= ' ' && c != '"' && c != '\\' && !char.IsSurrogate(c)) continue;
                if (char.IsHighSurrogate(c) && i + 1 < s.Length && char.IsLowSurrogate(s[i + 1])) { i++; continue; }
                sb.Append(s, run, i - run);
                run = i + 1;
                switch (c)
                {
                    case '"': sb.Append("\\\""); break;
                    case '\\': sb.Append("\\\\"); break;
                    case '\b': sb.Append("\\b"); break;
                    case '\f': sb.Append("\\f"); break;
                    case '\n': sb.Append("\\n"); break;
                    case '\r': sb.Append("\\r"); break;
                    case '\t': sb.Append("\\t"); break;
                    default: // other control characters, and lone surrogates (which UTF-8 could not encode)
                        sb.Append("\\u").Append(((int)c).ToString("X4", CultureInfo.InvariantCulture));
                        break;
                }
            }
            sb.Append(s, run, s.Length - run);
            sb.Append('"');
        }
    }
}

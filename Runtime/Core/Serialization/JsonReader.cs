#nullable enable
using System;
using System.Collections.Generic;
using System.IO;
using System.Text;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// Strict RFC 8259 JSON parser: no comments, no trailing commas, no single quotes, no NaN/Infinity, no leading
    /// zeros, no duplicate keys, at most <see cref="JsonValue.MaxDepth"/> levels of nesting. Every problem throws
    /// <see cref="JsonException"/> with the source name, 1-based line and column, and what was wrong.
    /// </summary>
    /// <remarks>
    /// A hand-written cursor over the string: no regex, no per-character allocation; strings without escapes are
    /// one <c>Substring</c>, numbers are parsed straight from a span of the text.
    /// </remarks>
    public static partial class JsonReader
    {
        /// <summary>Reads and parses a JSON file (UTF-8, a BOM is allowed); errors name the path.</summary>
        public static JsonValue ReadFile(string path)
        {
            if (path == null) throw new ArgumentNullException(nameof(path));
            string text;
            try { text = File.ReadAllText(path); }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new JsonException(path, 0, 0, null, "cannot read the file: " + e.Message, e);
            }
            return Parse(text, path);
        }

        /// <summary>Parses one JSON value from <paramref name="text"/>; <paramref name="sourceName"/> appears in error messages.</summary>
        public static JsonValue Parse(string text, string sourceName)
        {
            if (text == null) throw new ArgumentNullException(nameof(text));
            if (sourceName == null) throw new ArgumentNullException(nameof(sourceName));
            return new Parser(text, sourceName).ParseDocument();
        }

        sealed partial class Parser
        {
            readonly string _text;
            readonly string _source;
            int _pos, _line = 1, _lineStart;
            StringBuilder? _scratch;
            double[] _numbers = System.Array.Empty<double>();
            int[] _positions = System.Array.Empty<int>();

            public Parser(string text, string source)
            {
                _text = text;
                _source = source;
            }

            public JsonValue ParseDocument()
            {
                if (_text.Length > 0 && _text[0] == '\uFEFF') _pos = _lineStart = 1; // a BOM may be ignored (RFC 8259 §8.1)
                SkipWhitespace();
                var root = ParseValue(null, null, -1, 0);
                SkipWhitespace();
                if (_pos < _text.Length)
                    throw Error(_pos, $"unexpected {DescribeChar(_pos)} after the JSON value");
                return root;
            }

            JsonValue ParseValue(JsonValue? parent, string? key, int index, int depth)
            {
                if (_pos >= _text.Length) throw Error(_pos, "unexpected end of input: expected a value");
                int start = _pos, line = _line, column = start - _lineStart + 1;
                char c = _text[start];
                switch (c)
                {
                    case '{': return ParseObject(parent, key, index, depth + 1);
                    case '[': return ParseArray(parent, key, index, depth + 1);
                    case '"':
                        string s = ParseString();
                        return JsonValue.Parsed(JsonKind.String, 0, s, parent, key, index, _source, line, column);
                    case 't':
                        if (Matches("true")) return Literal(JsonKind.Bool, 1, 4);
                        break;
                    case 'f':
                        if (Matches("false")) return Literal(JsonKind.Bool, 0, 5);
                        break;
                    case 'n':
                        if (Matches("null")) return Literal(JsonKind.Null, 0, 4);
                        break;
                    default:
                        if (c == '-' || (c >= '0' && c <= '9'))
                        {
                            double d = ParseNumber();
                            return JsonValue.Parsed(JsonKind.Number, d, null, parent, key, index, _source, line, column);
                        }
                        break;
                }
                throw UnexpectedAtValue(start);

                JsonValue Literal(JsonKind kind, double number, int length)
                {
                    _pos += length;
                    return JsonValue.Parsed(kind, number, null, parent, key, index, _source, line, column);
                }
            }

            JsonValue ParseArray(JsonValue? parent, string? key, int index, int depth)
            {
                int start = _pos;
                if (depth > JsonValue.MaxDepth)
                    throw Error(start, $"nesting deeper than {JsonValue.MaxDepth} levels");
                var node = JsonValue.Parsed(JsonKind.Array, 0, null, parent, key, index, _source, _line, start - _lineStart + 1);
                _pos++;
                SkipWhitespace();
                if (_pos < _text.Length && _text[_pos] == ']')
                {
                    _pos++;
                    node.SetArrayPayload(new List<JsonValue>());
                    return node;
                }
                // While every item is a number, collect them packed in the scratch buffers (never in use by an outer
                // array: that one went to a list before parsing this nested value); switch to nodes at the first non-number.
                List<JsonValue>? list = null;
                int count = 0;
                while (true)
                {
                    char c = _pos < _text.Length ? _text[_pos] : '\0';
                    if (list == null && (c == '-' || IsDigit(c)))
                    {
                        int line = _line, column = _pos - _lineStart + 1;
                        double d = ParseNumber();
                        if (count == _numbers.Length) GrowScratch();
                        _numbers[count] = d;
                        _positions[2 * count] = line;
                        _positions[2 * count + 1] = column;
                    }
                    else
                    {
                        if (list == null)
                        {
                            list = new List<JsonValue>(Math.Max(4, 2 * count));
                            for (int i = 0; i < count; i++)
                            {
                                list.Add(JsonValue.Parsed(JsonKind.Number, _numbers[i], null, node, null, i,
                                    _source, _positions[2 * i], _positions[2 * i + 1]));
                            }
                            node.SetArrayPayload(list);
                        }
                        list.Add(ParseValue(node, null, count, depth));
                    }
                    count++;
                    SkipWhitespace();
                    if (_pos >= _text.Length)
                        throw Error(_pos, "unexpected end of input: expected ',' or ']' after array element");
                    c = _text[_pos];
                    if (c == ']')
                    {
                        _pos++;
                        if (list == null)
                        {
                            var values = new double[count];
                            System.Array.Copy(_numbers, values, count);
                            var positions = new int[2 * count];
                            System.Array.Copy(_positions, positions, 2 * count);
                            node.SetArrayPayload(new JsonValue.NumberArray(values, positions));
                        }
                        return node;
                    }
                    if (c != ',') throw Error(_pos, "expected ',' or ']' after array element");
                    int commaLine = _line, commaColumn = _pos - _lineStart + 1;
                    _pos++;
                    SkipWhitespace();
                    if (_pos < _text.Length && _text[_pos] == ']')
                        throw new JsonException(_source, commaLine, commaColumn, null, "trailing comma before ']': expected another array element");
                }
            }

            void GrowScratch()
            {
                int size = Math.Max(64, 2 * _numbers.Length);
                System.Array.Resize(ref _numbers, size);
                System.Array.Resize(ref _positions, 2 * size);
            }

            JsonValue ParseObject(JsonValue? parent, string? key, int index, int depth)
            {
                int start = _pos;
                if (depth > JsonValue.MaxDepth)
                    throw Error(start, $"nesting deeper than {JsonValue.MaxDepth} levels");
                var payload = JsonValue.NewObjectPayload();
                var members = (JsonValue.Members)payload;
                var node = JsonValue.Parsed(JsonKind.Object, 0, payload, parent, key, index, _source, _line, start - _lineStart + 1);
                _pos++;
                SkipWhitespace();
                if (_pos < _text.Length && _text[_pos] == '}') { _pos++; return node; }
                while (true)
                {
                    if (_pos >= _text.Length)
                        throw Error(_pos, "unexpected end of input: expected a key in double quotes");
                    if (_text[_pos] != '"')
                        throw Error(_pos, $"expected a key in double quotes but found {DescribeChar(_pos)}");
                    int keyLine = _line, keyColumn = _pos - _lineStart + 1;
                    string name = ParseString();
                    if (members.IndexOf(name) >= 0)
                        throw new JsonException(_source, keyLine, keyColumn, node.Path, $"duplicate key '{ErrorText.Cut(name)}'");
                    SkipWhitespace();
                    if (_pos >= _text.Length)
                        throw Error(_pos, $"unexpected end of input: expected ':' after key '{ErrorText.Cut(name)}'");
                    if (_text[_pos] != ':')
                        throw Error(_pos, $"expected ':' after key '{ErrorText.Cut(name)}' but found {DescribeChar(_pos)}");
                    _pos++;
                    SkipWhitespace();
                    members.Append(name, ParseValue(node, name, -1, depth));
                    SkipWhitespace();
                    if (_pos >= _text.Length)
                        throw Error(_pos, "unexpected end of input: expected ',' or '}' after object member");
                    char c = _text[_pos];
                    if (c == '}') { _pos++; return node; }
                    if (c != ',') throw Error(_pos, "expected ',' or '}' after object member");
                    int commaLine = _line, commaColumn = _pos - _lineStart + 1;
                    _pos++;
                    SkipWhitespace();
                    if (_pos < _text.Length && _text[_pos] == '}')
                        throw new JsonException(_source, commaLine, commaColumn, null, "trailing comma before '}': expected another key");
                }
            }


            void SkipWhitespace()
            {
                string text = _text;
                int i = _pos, n = text.Length;
                while (i < n)
                {
                    char c = text[i];
                    if (c == ' ' || c == '\t') i++;
                    else if (c == '\n') { i++; _line++; _lineStart = i; }
                    else if (c == '\r')
                    {
                        i++;
                        if (i < n && text[i] == '\n') i++;
                        _line++;
                        _lineStart = i;
                    }
                    else break;
                }
                _pos = i;
            }

            bool Matches(string literal) => string.CompareOrdinal(_text, _pos, literal, 0, literal.Length) == 0;

            JsonException UnexpectedAtValue(int at)
            {
                char c = _text[at];
                if (IsLetter(c))
                {
                    int end = at;
                    while (end < _text.Length && end - at < 32 && IsLetter(_text[end])) end++;
                    string word = _text.Substring(at, end - at);
                    if (word == "NaN" || word == "Infinity")
                        return Error(at, $"'{ErrorText.Cut(word)}' is not valid JSON: JSON has no NaN or Infinity");
                    return Error(at, $"unexpected '{ErrorText.Cut(word)}': expected a value (true, false and null are lowercase; strings need double quotes)");
                }
                switch (c)
                {
                    case '\'': return Error(at, "unexpected \"'\": strings must use double quotes");
                    case '/': return Error(at, "unexpected '/': comments are not allowed in JSON");
                    case '+': return Error(at, "unexpected '+': numbers must not start with '+'");
                    case '.': return Error(at, "unexpected '.': numbers must start with a digit");
                    case ']':
                    case '}':
                    case ',':
                    case ':': return Error(at, $"expected a value but found '{c}'");
                    default: return Error(at, $"expected a value but found {DescribeChar(at)}");
                }
            }

            string DescribeChar(int at) => at >= _text.Length ? "the end of input" : $"'{Printable(_text[at])}'";

            /// <summary>Error at <paramref name="at"/>, which must lie on the current line (as every caller's does).</summary>
            JsonException Error(int at, string problem) =>
                new JsonException(_source, _line, at - _lineStart + 1, null, problem);

            static string Printable(char c) =>
                c < ' ' || c == '\u007f' || char.IsSurrogate(c) || char.IsWhiteSpace(c) ? $"U+{(int)c:X4}" : c.ToString();

            static bool IsDigit(char c) => (uint)(c - '0') <= 9;

            static bool IsLetter(char c) => (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');

            static int HexValue(char c)
            {
                if (c >= '0' && c <= '9') return c - '0';
                if (c >= 'a' && c <= 'f') return c - 'a' + 10;
                if (c >= 'A' && c <= 'F') return c - 'A' + 10;
                return -1;
            }
        }
    }
}

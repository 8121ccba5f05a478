#nullable enable
using System;
using System.Text;

namespace MotionStyle.Core.Serialization
{
    // The parser's scalar tokens: strings (escapes, surrogates) and numbers (RFC 8259 grammar, finite doubles).
    public static partial class JsonReader
    {
        sealed partial class Parser
        {
            /// <summary>Parses the string whose opening quote is at the cursor; leaves the cursor after the closing quote.</summary>
            string ParseString()
            {
                string text = _text;
                int open = _pos, start = open + 1, i = start, n = text.Length;
                while (i < n)
                {
                    char c = text[i];
                    if (c == '"') { _pos = i + 1; return text.Substring(start, i - start); }
                    if (c == '\\' || c < ' ') break;
                    i++;
                }
                var sb = _scratch ??= new StringBuilder();
                sb.Clear();
                sb.Append(text, start, i - start);
                while (true)
                {
                    if (i >= n) throw Error(open, "unterminated string");
                    char c = text[i];
                    if (c == '"') { _pos = i + 1; return sb.ToString(); }
                    if (c < ' ')
                    {
                        throw Error(i, $"unescaped control character U+{(int)c:X4} in string (a missing closing quote?)");
                    }
                    if (c != '\\')
                    {
                        int run = i;
                        while (i < n && (c = text[i]) != '"' && c != '\\' && c >= ' ') i++;
                        sb.Append(text, run, i - run);
                        continue;
                    }
                    if (i + 1 >= n) throw Error(open, "unterminated string");
                    char e = text[i + 1];
                    switch (e)
                    {
                        case '"': sb.Append('"'); break;
                        case '\\': sb.Append('\\'); break;
                        case '/': sb.Append('/'); break;
                        case 'b': sb.Append('\b'); break;
                        case 'f': sb.Append('\f'); break;
                        case 'n': sb.Append('\n'); break;
                        case 'r': sb.Append('\r'); break;
                        case 't': sb.Append('\t'); break;
                        case 'u':
                            int code = 0;
                            for (int k = 0; k < 4; k++)
                            {
                                int h = i + 2 + k < n ? HexValue(text[i + 2 + k]) : -1;
                                if (h < 0) throw Error(i, "invalid \\u escape: expected four hex digits after \\u");
                                code = (code << 4) | h;
                            }
                            // UTF-16 in, UTF-16 out: a surrogate pair is two escapes appended in turn.
                            sb.Append((char)code);
                            i += 4;
                            break;
                        default:
                            throw Error(i, $"invalid escape '\\{Printable(e)}' in string");
                    }
                    i += 2;
                }
            }

            /// <summary>Parses an RFC 8259 number at the cursor: <c>-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?</c>.</summary>
            double ParseNumber()
            {
                string text = _text;
                int start = _pos, i = start, n = text.Length;
                if (text[i] == '-')
                {
                    i++;
                    if (i >= n || !IsDigit(text[i]))
                    {
                        if (string.CompareOrdinal(text, i, "Infinity", 0, 8) == 0)
                            throw Error(start, "'-Infinity' is not valid JSON: JSON has no NaN or Infinity");
                        throw Error(i, "expected a digit after '-'");
                    }
                }
                if (text[i] == '0')
                {
                    i++;
                    if (i < n && IsDigit(text[i])) throw Error(start, "leading zeros are not allowed in numbers");
                }
                else
                {
                    while (i < n && IsDigit(text[i])) i++;
                }
                if (i < n && text[i] == '.')
                {
                    i++;
                    if (i >= n || !IsDigit(text[i])) throw Error(i, "expected a digit after the decimal point");
                    while (i < n && IsDigit(text[i])) i++;
                }
                if (i < n && (text[i] == 'e' || text[i] == 'E'))
                {
                    i++;
                    if (i < n && (text[i] == '+' || text[i] == '-')) i++;
                    if (i >= n || !IsDigit(text[i])) throw Error(i, "expected a digit in the exponent");
                    while (i < n && IsDigit(text[i])) i++;
                }
                _pos = i;
                var span = text.AsSpan(start, i - start);
                NumberText.TryParse(span, out double value); // the grammar was checked above
                if (double.IsInfinity(value))
                    throw Error(start, $"number {ErrorText.Cut(span.ToString())} is too large for a double");
                return value;
            }
        }
    }
}

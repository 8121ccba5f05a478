#nullable enable
using System;
using System.Text;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// Number text that is exact and the same on every runtime, for every writer and reader of the package's files
    /// (.sfset JSON, BVH). Writing gives the shortest text that reads back to the same bits, laid out as CoreCLR's "R"
    /// (.NET Core 3.0 and later) lays it out ("0.1", "1E+15", "1.5E-05", "-0"), so files written in the Unity Editor
    /// (Mono) are byte for byte the CLI's; reading is correctly rounded and keeps the sign of -0. Neither asks the
    /// runtime's double.Parse or ToString: Mono's "R" is not the shortest (and 1 value in ~44,000 does not round-trip)
    /// and its double.Parse is not correctly rounded.
    /// </summary>
    static class NumberText
    {
        /// <summary>The shortest round-trip text of <paramref name="d"/>; NaN and infinities as the invariant culture names them.</summary>
        public static string Format(double d)
        {
            var sb = new StringBuilder(24);
            Append(sb, d);
            return sb.ToString();
        }

        /// <summary>The shortest round-trip text of <paramref name="f"/>.</summary>
        public static string Format(float f)
        {
            var sb = new StringBuilder(16);
            Append(sb, f);
            return sb.ToString();
        }

        /// <summary>Appends the shortest text that reads back to exactly <paramref name="d"/>.</summary>
        public static void Append(StringBuilder sb, double d)
        {
            long bits = BitConverter.DoubleToInt64Bits(d);
            ulong mantissa = (ulong)bits & 0xFFFFFFFFFFFFFUL;
            int exponent = (int)((bits >> 52) & 0x7FF);
            AppendBinary(sb, bits < 0, mantissa, exponent, 52, 1023, 0x7FF, 17);
        }

        /// <summary>Appends the shortest text that reads back (as a float) to exactly <paramref name="f"/>.</summary>
        public static void Append(StringBuilder sb, float f)
        {
            int bits = BitConverter.SingleToInt32Bits(f);
            ulong mantissa = (ulong)(bits & 0x7FFFFF);
            int exponent = (bits >> 23) & 0xFF;
            AppendBinary(sb, bits < 0, mantissa, exponent, 23, 127, 0xFF, 9);
        }

        static void AppendBinary(StringBuilder sb, bool negative, ulong mantissa, int exponent, int mantissaBits, int bias, int special, int plainDigits)
        {
            if (exponent == special)
            {
                sb.Append(mantissa != 0 ? "NaN" : negative ? "-Infinity" : "Infinity");
                return;
            }
            if (negative) sb.Append('-');
            if (mantissa == 0 && exponent == 0) { sb.Append('0'); return; }
            ShortestDigits.Find(mantissa, exponent, mantissaBits, bias, out ulong output, out int exponent10);
            Span<char> digits = stackalloc char[20];
            int count = 0;
            for (ulong v = output; v > 0; v /= 10) digits[count++] = (char)('0' + (int)(v % 10));
            digits.Slice(0, count).Reverse();
            AppendLaidOut(sb, digits.Slice(0, count), exponent10 + count, Math.Max(count, plainDigits));
        }

        /// <summary>
        /// CoreCLR's "G" layout of 0.d₁d₂…·10^scale: plain while the point falls within <paramref name="maxDigits"/>
        /// places and no further than three zeros after it, else d₁.d₂…E±XX (two exponent digits at least).
        /// </summary>
        static void AppendLaidOut(StringBuilder sb, ReadOnlySpan<char> digits, int scale, int maxDigits)
        {
            if (scale > maxDigits || scale < -3)
            {
                sb.Append(digits[0]);
                if (digits.Length > 1) sb.Append('.').Append(digits.Slice(1));
                int e = scale - 1;
                sb.Append(e < 0 ? "E-" : "E+");
                if (e < 0) e = -e;
                if (e >= 100) sb.Append((char)('0' + e / 100));
                sb.Append((char)('0' + e / 10 % 10)).Append((char)('0' + e % 10));
                return;
            }
            if (scale <= 0)
            {
                sb.Append("0.").Append('0', -scale).Append(digits);
                return;
            }
            if (scale >= digits.Length)
            {
                sb.Append(digits).Append('0', scale - digits.Length);
                return;
            }
            sb.Append(digits.Slice(0, scale)).Append('.').Append(digits.Slice(scale));
        }

        /// <summary>
        /// Reads a decimal number: an optional sign, digits with an optional point (at least one digit), an optional
        /// exponent (e or E, optional sign, digits). The nearest double, ties to even; beyond the double range ±∞
        /// (the caller decides what that means); "-0" is -0. False for any other text.
        /// </summary>
        public static bool TryParse(ReadOnlySpan<char> text, out double value)
        {
            value = 0;
            int i = 0, n = text.Length;
            bool negative = false;
            if (i < n && (text[i] == '+' || text[i] == '-')) { negative = text[i] == '-'; i++; }
            int start = i;
            ulong w = 0;
            int significant = 0, exponent10 = 0, digitCount = 0;
            bool truncated = false, point = false;
            for (; i < n; i++)
            {
                char c = text[i];
                if (c >= '0' && c <= '9')
                {
                    digitCount++;
                    if (significant == 0 && c == '0') { if (point) exponent10--; continue; }
                    if (significant < 19)
                    {
                        w = w * 10 + (ulong)(c - '0');
                        significant++;
                        if (point) exponent10--;
                    }
                    else
                    {
                        truncated |= c != '0';
                        if (!point) exponent10++;
                    }
                }
                else if (c == '.' && !point) point = true;
                else break;
            }
            if (digitCount == 0) return false;
            if (i < n)
            {
                if (text[i] != 'e' && text[i] != 'E') return false;
                i++;
                int sign = 1;
                if (i < n && (text[i] == '+' || text[i] == '-')) { sign = text[i] == '-' ? -1 : 1; i++; }
                if (i >= n) return false;
                int e = 0;
                for (; i < n; i++)
                {
                    char c = text[i];
                    if (c < '0' || c > '9') return false;
                    e = Math.Min(e * 10 + (c - '0'), 100000); // beyond this only ±∞ or 0
                }
                exponent10 += sign * e;
            }
            value = DecimalToDouble.Convert(w, exponent10, negative, truncated, text.Slice(start));
            return true;
        }
    }
}

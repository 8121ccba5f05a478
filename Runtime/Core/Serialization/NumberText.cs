#nullable enable
using System;
using System.Globalization;
using System.Numerics;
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

        static readonly ulong[] PowersOfTen = { 1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000, 10000000000,
            100000000000, 1000000000000, 10000000000000, 100000000000000, 1000000000000000 };

        /// <summary>
        /// Appends <paramref name="d"/> with exactly <paramref name="decimals"/> (0 to 15) digits after the point, as
        /// CoreCLR's "F" writes it: the exact binary value rounded once, ties to the even digit, the sign kept when the
        /// digits are all zero ("-0.000000"). Mono's "F" rounds a 17-digit approximation and drops that sign.
        /// </summary>
        public static void AppendFixed(StringBuilder sb, double d, int decimals)
        {
            if (decimals < 0 || decimals >= PowersOfTen.Length) throw new ArgumentOutOfRangeException(nameof(decimals));
            long bits = BitConverter.DoubleToInt64Bits(d);
            int exponent = (int)((bits >> 52) & 0x7FF);
            ulong mantissa = (ulong)bits & 0xFFFFFFFFFFFFFUL;
            if (exponent == 0x7FF)
            {
                sb.Append(mantissa != 0 ? "NaN" : bits < 0 ? "-Infinity" : "Infinity");
                return;
            }
            if (bits < 0) sb.Append('-');
            ulong m = exponent == 0 ? mantissa : mantissa | (1UL << 52);
            int shift = exponent == 0 ? 1074 : 1075 - exponent; // |d| = m / 2^shift
            // m·10^decimals < 2^103; its quotient by 2^shift, rounded, is the digits when it fits 64 bits.
            ulong high = WideMath.MultiplyHigh(m, PowersOfTen[decimals], out ulong low);
            string digits;
            if (shift > 0 && shift < 128 && (shift >= 64 ? true : high >> shift == 0))
            {
                ulong n = shift >= 64 ? high >> (shift - 64) : (high << (64 - shift)) | (low >> shift);
                int k = shift - 1; // the round bit, and below it the sticky bits
                ulong roundBit = k >= 64 ? (high >> (k - 64)) & 1 : (low >> k) & 1;
                bool sticky = k >= 64 ? low != 0 || (high & ((1UL << (k - 64)) - 1)) != 0 : (low & ((1UL << k) - 1)) != 0;
                if (roundBit != 0 && (sticky || (n & 1) != 0)) n++;
                digits = n.ToString(CultureInfo.InvariantCulture);
            }
            else if (shift >= 128) digits = "0"; // under half a unit of the last place: 2^-128 and less, times 10^15
            else digits = FixedDigitsExactly(m, shift, decimals);
            if (decimals == 0) { sb.Append(digits); return; }
            if (digits.Length <= decimals) digits = new string('0', decimals + 1 - digits.Length) + digits;
            sb.Append(digits, 0, digits.Length - decimals).Append('.').Append(digits, digits.Length - decimals, decimals);
        }

        // The rare case of |d|·10^decimals at 2^64 or more: the same rounding in BigInteger.
        static string FixedDigitsExactly(ulong m, int shift, int decimals)
        {
            BigInteger p = new BigInteger(m) * new BigInteger(PowersOfTen[decimals]);
            if (shift <= 0) return (p << -shift).ToString(CultureInfo.InvariantCulture);
            BigInteger n = p >> shift, remainder = p - (n << shift), half = BigInteger.One << (shift - 1);
            int c = remainder.CompareTo(half);
            if (c > 0 || c == 0 && !n.IsEven) n += 1;
            return n.ToString(CultureInfo.InvariantCulture);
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
            ulong w = 0; // the first 19 significant digits
            int significant = 0, exponent10 = 0;
            bool truncated = false;
            // Two loops, the integer digits and the fraction's, so that the common case costs what BVH's "-12.345678" needs.
            for (; i < n; i++)
            {
                uint c = (uint)(text[i] - '0');
                if (c > 9) break;
                if (significant < 19)
                {
                    if (w == 0 && c == 0) continue; // a leading zero
                    w = w * 10 + c;
                    significant++;
                }
                else
                {
                    truncated |= c != 0;
                    exponent10++;
                }
            }
            int digits = i - start;
            if (i < n && text[i] == '.')
            {
                int fraction = ++i;
                for (; i < n; i++)
                {
                    uint c = (uint)(text[i] - '0');
                    if (c > 9) break;
                    if (significant < 19)
                    {
                        exponent10--;
                        if (w == 0 && c == 0) continue; // a leading zero: only moves the point
                        w = w * 10 + c;
                        significant++;
                    }
                    else truncated |= c != 0;
                }
                digits += i - fraction;
            }
            if (digits == 0) return false;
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
            if (!truncated && w <= 1UL << 53 && exponent10 >= -22 && exponent10 <= 0)
            {
                double v = w / DecimalToDouble.ExactPowers[-exponent10]; // Clinger's fast path, inline for BVH's numbers
                value = negative ? -v : v;
                return true;
            }
            value = DecimalToDouble.Convert(w, exponent10, negative, truncated, text.Slice(start));
            return true;
        }
    }
}

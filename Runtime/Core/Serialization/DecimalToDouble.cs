#nullable enable
using System;
using System.Numerics;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// The double nearest a decimal (ties to even), the same on every runtime: Mono's double.Parse is not correctly
    /// rounded (1 ulp off on 47 of 155,702 numbers of a shipped set) and reads "-0" as +0. Three steps, each exact:
    /// Clinger's fast path (at most 2^53 as digits, |exponent| up to 22: one IEEE multiplication or division);
    /// Eisel and Lemire's 128-bit multiplication (as in Go's strconv and fast_float), which gives up only where the
    /// product cannot decide; and, for those and for more than 19 significant digits that stay ambiguous, the quotient
    /// in System.Numerics.BigInteger, rounded by its remainder.
    /// </summary>
    static class DecimalToDouble
    {
        const int MinExponent10 = -348, MaxExponent10 = 347;
        static readonly ulong[] PowersOfTen128 = BuildPowersOfTen();

        // 10^0 .. 10^22: every one exactly a double.
        internal static readonly double[] ExactPowers =
        {
            1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
        };

        /// <summary>
        /// The value of <paramref name="w"/>·10^<paramref name="exponent10"/>, where w holds the first 19 significant
        /// digits and <paramref name="truncated"/> says nonzero digits followed; <paramref name="digits"/> gives them all
        /// for the rare exact fallback.
        /// </summary>
        public static double Convert(ulong w, int exponent10, bool negative, bool truncated, ReadOnlySpan<char> digits)
        {
            double v;
            if (w == 0) v = 0;
            else if (!truncated && w <= 1UL << 53 && exponent10 >= -22 && exponent10 <= 22)
                v = exponent10 >= 0 ? w * ExactPowers[exponent10] : w / ExactPowers[-exponent10];
            else if (!(TryEiselLemire(w, exponent10, out v) && (!truncated || TryEiselLemire(w + 1, exponent10, out double above) && above == v)))
                v = FromAllDigits(digits);
            return negative ? -v : v;
        }

        /// <summary>
        /// The exact route alone, for text <see cref="NumberText.TryParse"/> accepts: the reference the fast paths are
        /// tested against on runtimes whose double.Parse is not correctly rounded.
        /// </summary>
        internal static double Exact(ReadOnlySpan<char> text)
        {
            bool negative = text.Length > 0 && text[0] == '-';
            double v = FromAllDigits(text.Length > 0 && (text[0] == '-' || text[0] == '+') ? text.Slice(1) : text);
            return negative ? -v : v;
        }

        static bool TryEiselLemire(ulong w, int exponent10, out double value)
        {
            value = 0;
            if (exponent10 < MinExponent10 || exponent10 > MaxExponent10) return false;
            int clz = LeadingZeros(w);
            w <<= clz;
            long exponent2 = ((217706L * exponent10) >> 16) + 64 + 1023 - clz;
            int index = 2 * (exponent10 - MinExponent10);
            ulong xHigh = WideMath.MultiplyHigh(w, PowersOfTen128[index + 1], out ulong xLow);
            if ((xHigh & 0x1FF) == 0x1FF && xLow + w < w)
            {
                // The truncated power may have hidden a carry: include its low word.
                ulong yHigh = WideMath.MultiplyHigh(w, PowersOfTen128[index], out ulong yLow);
                ulong mergedHigh = xHigh, mergedLow = xLow + yHigh;
                if (mergedLow < xLow) mergedHigh++;
                if ((mergedHigh & 0x1FF) == 0x1FF && mergedLow + 1 == 0 && yLow + w < w) return false;
                xHigh = mergedHigh;
                xLow = mergedLow;
            }
            ulong msb = xHigh >> 63;
            ulong mantissa = xHigh >> (int)(msb + 9);
            exponent2 -= (long)(1 ^ msb);
            if (xLow == 0 && (xHigh & 0x1FF) == 0 && (mantissa & 3) == 1) return false; // perhaps exactly halfway
            mantissa += mantissa & 1;
            mantissa >>= 1;
            if (mantissa >> 53 > 0)
            {
                mantissa >>= 1;
                exponent2++;
            }
            if (exponent2 <= 0 || exponent2 >= 0x7FF) return false; // subnormal or infinite: the exact path decides
            value = BitConverter.Int64BitsToDouble((exponent2 << 52) | (long)(mantissa & 0x000FFFFFFFFFFFFFUL));
            return true;
        }

        static int LeadingZeros(ulong w)
        {
            int n = 0;
            if (w >> 32 == 0) { n += 32; w <<= 32; }
            if (w >> 48 == 0) { n += 16; w <<= 16; }
            if (w >> 56 == 0) { n += 8; w <<= 8; }
            if (w >> 60 == 0) { n += 4; w <<= 4; }
            if (w >> 62 == 0) { n += 2; w <<= 2; }
            if (w >> 63 == 0) n++;
            return n;
        }

        // More digits than this cannot change the rounding (no halfway point between doubles has more than 767
        // significant digits), provided a dropped nonzero digit is kept as one more nonzero digit.
        const int MaxExactDigits = 780;

        /// <summary>
        /// The exact route: <paramref name="text"/> is the number's text without its sign (digits, an optional point,
        /// an optional exponent), already checked by the caller.
        /// </summary>
        static double FromAllDigits(ReadOnlySpan<char> text)
        {
            var digits = new char[Math.Min(text.Length, MaxExactDigits) + 1];
            int count = 0, exponent10 = 0, i = 0;
            bool point = false, sticky = false;
            for (; i < text.Length && text[i] != 'e' && text[i] != 'E'; i++)
            {
                char c = text[i];
                if (c == '.') { point = true; continue; }
                if (count == 0 && c == '0') { if (point) exponent10--; continue; }
                if (count < MaxExactDigits) { digits[count++] = c; if (point) exponent10--; }
                else { sticky |= c != '0'; if (!point) exponent10++; }
            }
            if (count == 0) return 0;
            if (sticky) { digits[count++] = '1'; exponent10--; }
            exponent10 += ReadExponent(text.Slice(i));
            int magnitude = exponent10 + count; // the value lies in [10^(magnitude-1), 10^magnitude)
            if (magnitude > 310) return double.PositiveInfinity;
            if (magnitude < -330) return 0;
            BigInteger n = BigInteger.Parse(new string(digits, 0, count), System.Globalization.CultureInfo.InvariantCulture);
            return exponent10 >= 0 ? RoundQuotient(n * BigInteger.Pow(10, exponent10), BigInteger.One) : RoundQuotient(n, BigInteger.Pow(10, -exponent10));
        }

        static int ReadExponent(ReadOnlySpan<char> text)
        {
            if (text.Length == 0) return 0;
            int i = 1, sign = 1, e = 0;
            if (text[i] == '+' || text[i] == '-') { sign = text[i] == '-' ? -1 : 1; i++; }
            for (; i < text.Length; i++) e = Math.Min(e * 10 + (text[i] - '0'), 100000); // beyond this only ±∞ or 0
            return sign * e;
        }

        /// <summary>The double nearest num/den (both positive), ties to even, subnormals and overflow included.</summary>
        static double RoundQuotient(BigInteger num, BigInteger den)
        {
            // Scale so that the quotient has 54 bits: 53 for the mantissa and one to round with.
            int shift = WideMath.BitLength(num) - WideMath.BitLength(den) - 54;
            BigInteger q, r;
            while (true)
            {
                if (shift < -1075) shift = -1075; // the round bit sits below 2^-1074, the smallest subnormal
                q = BigInteger.DivRem(shift >= 0 ? num : num << -shift, shift >= 0 ? den << shift : den, out r);
                if (q >= BigInteger.One << 54) { shift++; continue; }
                if (q < BigInteger.One << 53 && shift > -1075) { shift--; continue; }
                break;
            }
            ulong quotient = (ulong)q;
            ulong mantissa = quotient >> 1;
            if ((quotient & 1) != 0 && (!r.IsZero || (mantissa & 1) != 0)) mantissa++;
            int exponent2 = shift + 1; // value = mantissa · 2^exponent2
            if (mantissa == 1UL << 53) { mantissa >>= 1; exponent2++; }
            if (mantissa < 1UL << 52) return BitConverter.Int64BitsToDouble((long)mantissa); // subnormal (exponent2 is -1074)
            long biased = exponent2 + 52 + 1023;
            if (biased >= 0x7FF) return double.PositiveInfinity;
            return BitConverter.Int64BitsToDouble((biased << 52) | (long)(mantissa & 0x000FFFFFFFFFFFFFUL));
        }

        // The top 128 bits of 10^q (rounded down) for q in [-348, 347], the Eisel-Lemire multipliers.
        static ulong[] BuildPowersOfTen()
        {
            var table = new ulong[2 * (MaxExponent10 - MinExponent10 + 1)];
            for (int q = MinExponent10; q <= MaxExponent10; q++)
            {
                BigInteger value;
                if (q >= 0)
                {
                    value = BigInteger.Pow(10, q);
                    int bits = WideMath.BitLength(value);
                    value = bits > 128 ? value >> (bits - 128) : value << (128 - bits);
                }
                else
                {
                    BigInteger divisor = BigInteger.Pow(10, -q);
                    value = (BigInteger.One << (WideMath.BitLength(divisor) + 127)) / divisor;
                }
                WideMath.Split128(value, table, q - MinExponent10);
            }
            return table;
        }
    }
}

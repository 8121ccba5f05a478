#nullable enable
using System.Numerics;

namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// The shortest decimal that reads back to a given double or float, and of those the nearest (ties to the even
    /// digit): Ulf Adams' Ryū (PLDI 2018, the reference C code under Apache 2.0 / Boost 1.0), in integer arithmetic only,
    /// so the digits are the same on every runtime. CoreCLR's "R" (.NET Core 3.0 and later) chooses the same digits;
    /// Mono's and the .NET Framework's do not (15 digits, then 17, unverified). Floats run through the double tables
    /// with float's mantissa width: Ryū's 125-bit multipliers are exact for every mantissa below 2^55 at every binary
    /// exponent doubles have, which includes float's. The tables are built once from System.Numerics.BigInteger.
    /// </summary>
    static class ShortestDigits
    {
        const int Pow5InvBitCount = 125, Pow5BitCount = 125;
        static readonly ulong[] Pow5InvSplit = BuildInverse(342), Pow5Split = BuildPowers(326);

        /// <summary>
        /// The digits <paramref name="output"/> and the exponent <paramref name="exponent10"/> of the shortest decimal
        /// output·10^exponent10 in the rounding interval of the positive finite value with the given IEEE fields.
        /// </summary>
        public static void Find(ulong ieeeMantissa, int ieeeExponent, int mantissaBits, int bias, out ulong output, out int exponent10)
        {
            int e2;
            ulong m2;
            if (ieeeExponent == 0)
            {
                e2 = 1 - bias - mantissaBits - 2; // two extra bits for the bounds
                m2 = ieeeMantissa;
            }
            else
            {
                e2 = ieeeExponent - bias - mantissaBits - 2;
                m2 = (1UL << mantissaBits) | ieeeMantissa;
            }
            bool acceptBounds = (m2 & 1) == 0;
            ulong mv = 4 * m2;
            uint mmShift = ieeeMantissa != 0 || ieeeExponent <= 1 ? 1u : 0u; // the gap below is half as wide at a power of two
            ulong vr, vp, vm;
            int e10;
            bool vmIsTrailingZeros = false, vrIsTrailingZeros = false;
            if (e2 >= 0)
            {
                int q = Log10Pow2(e2) - (e2 > 3 ? 1 : 0);
                e10 = q;
                int k = Pow5InvBitCount + Pow5Bits(q) - 1;
                int i = -e2 + q + k;
                vr = MulShift(4 * m2, Pow5InvSplit, q, i);
                vp = MulShift(4 * m2 + 2, Pow5InvSplit, q, i);
                vm = MulShift(4 * m2 - 1 - mmShift, Pow5InvSplit, q, i);
                if (q <= 21)
                {
                    // At most one of mp, mv and mm is a multiple of 5.
                    if (mv % 5 == 0) vrIsTrailingZeros = MultipleOfPowerOf5(mv, q);
                    else if (acceptBounds) vmIsTrailingZeros = MultipleOfPowerOf5(mv - 1 - mmShift, q);
                    else if (MultipleOfPowerOf5(mv + 2, q)) vp--;
                }
            }
            else
            {
                int q = Log10Pow5(-e2) - (-e2 > 1 ? 1 : 0);
                e10 = q + e2;
                int i = -e2 - q;
                int k = Pow5Bits(i) - Pow5BitCount;
                int j = q - k;
                vr = MulShift(4 * m2, Pow5Split, i, j);
                vp = MulShift(4 * m2 + 2, Pow5Split, i, j);
                vm = MulShift(4 * m2 - 1 - mmShift, Pow5Split, i, j);
                if (q <= 1)
                {
                    // mv = 4·m2 has at least two trailing zero bits; mm has one iff mmShift is 1; mp always one.
                    vrIsTrailingZeros = true;
                    if (acceptBounds) vmIsTrailingZeros = mmShift == 1;
                    else vp--;
                }
                else if (q < 63)
                {
                    vrIsTrailingZeros = (mv & ((1UL << q) - 1)) == 0;
                }
            }

            int removed = 0;
            int lastRemovedDigit = 0;
            if (vmIsTrailingZeros || vrIsTrailingZeros)
            {
                // The general case (under 1 % of values): exact trailing-zero bookkeeping.
                while (vp / 10 > vm / 10)
                {
                    vmIsTrailingZeros &= vm % 10 == 0;
                    vrIsTrailingZeros &= lastRemovedDigit == 0;
                    lastRemovedDigit = (int)(vr % 10);
                    vr /= 10; vp /= 10; vm /= 10;
                    removed++;
                }
                if (vmIsTrailingZeros)
                {
                    while (vm % 10 == 0)
                    {
                        vrIsTrailingZeros &= lastRemovedDigit == 0;
                        lastRemovedDigit = (int)(vr % 10);
                        vr /= 10; vp /= 10; vm /= 10;
                        removed++;
                    }
                }
                if (vrIsTrailingZeros && lastRemovedDigit == 5 && vr % 2 == 0) lastRemovedDigit = 4; // exactly ...50..0: to even
                output = vr + ((vr == vm && (!acceptBounds || !vmIsTrailingZeros)) || lastRemovedDigit >= 5 ? 1UL : 0UL);
            }
            else
            {
                bool roundUp = false;
                while (vp / 10 > vm / 10)
                {
                    roundUp = vr % 10 >= 5;
                    vr /= 10; vp /= 10; vm /= 10;
                    removed++;
                }
                output = vr + (vr == vm || roundUp ? 1UL : 0UL);
            }
            exponent10 = e10 + removed;
        }

        // ceil(log2(5^e)) for e >= 1, and 1 for e = 0 (valid for 0 <= e <= 3528).
        static int Pow5Bits(int e) => (int)(((uint)e * 1217359) >> 19) + 1;

        // floor(log10(2^e)) and floor(log10(5^e)), valid for 0 <= e <= 1650 and 0 <= e <= 2620.
        static int Log10Pow2(int e) => (int)(((uint)e * 78913) >> 18);

        static int Log10Pow5(int e) => (int)(((uint)e * 732923) >> 20);

        static bool MultipleOfPowerOf5(ulong value, int p)
        {
            int count = 0;
            while (value > 0 && value % 5 == 0) { value /= 5; count++; }
            return count >= p;
        }

        /// <summary>(m · table[index]) >> shift for a 128-bit table entry; the shift is between 64 and 128.</summary>
        static ulong MulShift(ulong m, ulong[] table, int index, int shift)
        {
            ulong low = table[2 * index], high = table[2 * index + 1];
            ulong high0 = WideMath.MultiplyHigh(m, low, out _);
            ulong high1 = WideMath.MultiplyHigh(m, high, out ulong low1);
            ulong sum = high0 + low1;
            if (sum < high0) high1++;
            int dist = shift - 64;
            return (high1 << (64 - dist)) | (sum >> dist);
        }

        // floor(2^(bits(5^q) - 1 + 125) / 5^q) + 1 for each q: the multipliers for non-negative binary exponents.
        static ulong[] BuildInverse(int count)
        {
            var table = new ulong[2 * count];
            BigInteger pow = BigInteger.One;
            for (int q = 0; q < count; q++, pow *= 5)
            {
                BigInteger inverse = (BigInteger.One << (Pow5Bits(q) - 1 + Pow5InvBitCount)) / pow + 1;
                WideMath.Split128(inverse, table, q);
            }
            return table;
        }

        // The top 125 bits of 5^i for each i: the multipliers for negative binary exponents.
        static ulong[] BuildPowers(int count)
        {
            var table = new ulong[2 * count];
            BigInteger pow = BigInteger.One;
            for (int i = 0; i < count; i++, pow *= 5)
            {
                int shift = Pow5Bits(i) - Pow5BitCount;
                WideMath.Split128(shift >= 0 ? pow >> shift : pow << -shift, table, i);
            }
            return table;
        }
    }
}

#nullable enable
using System.Numerics;

namespace MotionStyle.Core.Serialization
{
    /// <summary>The 128-bit integer steps of the exact number text (netstandard2.1 has no Math.BigMul for 64 bits).</summary>
    static class WideMath
    {
        /// <summary>The high 64 bits of a·b; the low 64 in <paramref name="low"/>.</summary>
        public static ulong MultiplyHigh(ulong a, ulong b, out ulong low)
        {
            ulong aLow = (uint)a, aHigh = a >> 32, bLow = (uint)b, bHigh = b >> 32;
            ulong p0 = aLow * bLow, p1 = aLow * bHigh, p2 = aHigh * bLow, p3 = aHigh * bHigh;
            ulong middle = (p0 >> 32) + (uint)p1 + (uint)p2;
            low = (middle << 32) | (uint)p0;
            return p3 + (p1 >> 32) + (p2 >> 32) + (middle >> 32);
        }

        /// <summary>Stores a value below 2^128 as two 64-bit words (low first) at <c>table[2·index]</c>.</summary>
        public static void Split128(BigInteger value, ulong[] table, int index)
        {
            BigInteger mask = ulong.MaxValue;
            table[2 * index] = (ulong)(value & mask);
            table[2 * index + 1] = (ulong)((value >> 64) & mask);
        }

        /// <summary>The number of bits of a positive integer (BigInteger.GetBitLength is newer than netstandard2.1).</summary>
        public static int BitLength(BigInteger value)
        {
            byte[] bytes = value.ToByteArray(); // little-endian two's complement: a top 0 byte only carries the sign
            int top = bytes.Length - 1;
            while (top > 0 && bytes[top] == 0) top--;
            int bits = top * 8, b = bytes[top];
            while (b != 0) { bits++; b >>= 1; }
            return bits;
        }
    }
}

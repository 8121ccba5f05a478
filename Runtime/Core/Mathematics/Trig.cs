#nullable enable
using System;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Mathematics
{
    /// <summary>
    /// Sine, cosine and arc tangent for the per-frame playback paths, in plain double additions and multiplications:
    /// fdlibm's (FreeBSD msun) range reduction by pi/2 and minimax kernels, error under 1 ulp (<c>TrigTests</c> measure
    /// it against <see cref="Math"/>). Two reasons over <see cref="Math.Sin"/>: Mono's JIT (Unity's Editor and Mono
    /// players) emits x87 <c>fsin</c>/<c>fcos</c> and calls out for <c>atan2</c> (30-80 ns each, 5-10x these), and
    /// the results are the same bits on every runtime (Mono, CoreCLR, IL2CPP's C++ compilers without FMA contraction),
    /// where <see cref="Math"/> follows each platform's C library.
    /// </summary>
    /// <remarks>
    /// Extraction keeps <see cref="Math"/> (shipped sets stay byte-identical); only playback and <c>apply</c> use these.
    /// Arguments beyond |x| = 2^19 pi/2 (no rotation angle comes near) and non-finite ones go to <see cref="Math"/>.
    /// </remarks>
    internal static class Trig
    {
        // Round-to-nearest by adding and subtracting 1.5 * 2^52 (no Math.Round call).
        const double ToInt = 6755399441055744.0;
        const double InvPio2 = 6.36619772367581382433e-01;
        const double Pio2_1 = 1.57079632673412561417e+00, Pio2_1t = 6.07710050650619224932e-11;
        const double Pio2_2 = 6.07710050630396597660e-11, Pio2_2t = 2.02226624879595063154e-21;
        const double Pio2_3 = 2.02226624871116645580e-21, Pio2_3t = 8.47842766036889956997e-32;
        const double PiOver4 = 0.785398163397448279, MediumLimit = 823550.0; // ~2^19 * pi/2: the medium reduction's range

        /// <summary>Sine and cosine of <paramref name="x"/> (radians) from one range reduction.</summary>
        public static void SinCos(double x, out double sin, out double cos)
        {
            // |x| <= pi/4 (a foot's or bone's turn, nearly always) in this small method, without |x| as a local: Mono's
            // JIT (Unity's) keeps a double local in memory once a method branches, and zeroes every local on entry.
            if (x <= PiOver4 && x >= -PiOver4)
            {
                const double Tiny = 7.450580596923828e-9; // 2^-27: sin x = x, cos x = 1 to the last bit
                if (x < Tiny && x > -Tiny) { sin = x; cos = 1; return; }
                sin = KernelSinNoTail(x);
                cos = KernelCos(x * x, 0);
                return;
            }
            SinCosReduced(x, out sin, out cos);
        }

        // SinCos beyond pi/4 (and NaN): reduced by multiples of pi/2 first.
        static void SinCosReduced(double x, out double sin, out double cos)
        {
            double ax = x < 0 ? -x : x;
            if (!(ax < MediumLimit)) { sin = Math.Sin(x); cos = Math.Cos(x); return; } // also NaN and infinities
            int n = Reduce(x, out double y0, out double y1);
            double s = KernelSinWithTail(y0, y1), c = KernelCos(y0 * y0, y0 * y1);
            switch (n & 3)
            {
                case 0: sin = s; cos = c; break;
                case 1: sin = c; cos = -s; break;
                case 2: sin = -s; cos = -c; break;
                default: sin = -c; cos = s; break;
            }
        }

        /// <summary>Sine of <paramref name="x"/> (radians).</summary>
        public static double Sin(double x)
        {
            SinCos(x, out double sin, out _);
            return sin;
        }

        /// <summary>Cosine of <paramref name="x"/> (radians).</summary>
        public static double Cos(double x)
        {
            SinCos(x, out _, out double cos);
            return cos;
        }

        // x = n pi/2 + (y0 + y1), |y0 + y1| <= ~pi/4: fdlibm's __ieee754_rem_pio2 for medium arguments (Cody-Waite,
        // pi/2 in three 33-bit parts, a second and third round only when the first cancels many bits).
        static int Reduce(double x, out double y0, out double y1)
        {
            double fn = x * InvPio2 + ToInt - ToInt;
            int n = (int)fn;
            double r = x - fn * Pio2_1, w = fn * Pio2_1t;
            int j = Exponent(x);
            y0 = r - w;
            if (j - Exponent(y0) > 16)
            {
                double t = r;
                w = fn * Pio2_2;
                r = t - w;
                w = fn * Pio2_2t - ((t - r) - w);
                y0 = r - w;
                if (j - Exponent(y0) > 49)
                {
                    t = r;
                    w = fn * Pio2_3;
                    r = t - w;
                    w = fn * Pio2_3t - ((t - r) - w);
                    y0 = r - w;
                }
            }
            y1 = (r - y0) - w;
            return n;
        }

        static int Exponent(double x) => (int)(BitConverter.DoubleToInt64Bits(x) >> 52) & 0x7ff;

        const double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03, S3 = -1.98412698298579493134e-04;
        const double S4 = 2.75573137070700676789e-06, S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;

        // fdlibm __kernel_sin (FreeBSD's form) on [-pi/4, pi/4], without a tail (iy = 0) and with x's tail y.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double KernelSinNoTail(double x)
        {
            double z = x * x, r = SinTail(z), v = z * x;
            return x + v * (S1 + z * r);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double KernelSinWithTail(double x, double y)
        {
            double z = x * x, r = SinTail(z), v = z * x;
            return x - ((z * (0.5 * y - v * r) - y) - v * S1);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double SinTail(double z)
        {
            double w = z * z;
            return S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
        }

        // The *OfSquare functions below serve RotationOffset, one bone after another on one dependency chain: their
        // polynomials are evaluated in Estrin's form (pairs, then pairs of pairs in z^2, z^4), about half the depth of
        // Horner's, which they match to an ulp or two (RotationOffsetTests bound the composition).

        /// <summary>sin(x) / x from z = x^2 &lt;= (pi/4)^2, no square root: __kernel_sin's polynomial (1 at 0).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static double SinOverXOfSquare(double z)
        {
            double z2 = z * z;
            return 1 + z * ((S1 + S2 * z) + z2 * (S3 + S4 * z) + z2 * z2 * (S5 + S6 * z));
        }

        /// <summary>cos(x) from z = x^2 &lt;= (pi/4)^2, no square root: __kernel_cos without a tail.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static double CosOfSquare(double z)
        {
            double z2 = z * z;
            double r = z * ((C1 + C2 * z) + z2 * C3) + z2 * z2 * ((C4 + C5 * z) + z2 * C6);
            double hz = 0.5 * z, w = 1 - hz;
            return w + (((1 - w) - hz) + z * r);
        }

        const double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03, C3 = 2.48015872894767294178e-05;
        const double C4 = -2.75573143513906633035e-07, C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;

        // fdlibm __kernel_cos (FreeBSD's 2008 form) on [-pi/4, pi/4], from z = x^2 and x * y (x's tail y).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double KernelCos(double z, double xy)
        {
            double w = z * z;
            double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
            double hz = 0.5 * z;
            w = 1 - hz;
            return w + (((1 - w) - hz) + (z * r - xy));
        }

        /// <summary>The angle of (<paramref name="x"/>, <paramref name="y"/>), radians in [-pi, pi], as <see cref="Math.Atan2"/>.</summary>
        public static double Atan2(double y, double x)
        {
            const double Pi = 3.1415926535897931160e+00, PiLo = 1.2246467991473531772e-16, PiOver2 = 1.5707963267948965580e+00;
            // Finite: x - x is 0, NaN for NaN and infinities (Double.IsFinite, not an intrinsic in Mono's netstandard2.1
            // profile). |x| and |y| only where needed: Mono's JIT (Unity's) keeps a double local in memory once a method branches.
            if (!(x - x == 0 && y - y == 0)) return Math.Atan2(y, x); // NaN, infinities
            bool yNegative = BitConverter.DoubleToInt64Bits(y) < 0, xNegative = BitConverter.DoubleToInt64Bits(x) < 0;
            if (y == 0) return xNegative ? (yNegative ? -Pi : Pi) : y; // atan2(+-0, +x) = +-0, atan2(+-0, -x) = +-pi
            if (x == 0) return yNegative ? -PiOver2 : PiOver2;
            int k = Exponent(y) - Exponent(x);
            double z;
            if (k > 60) z = PiOver2 + 0.5 * PiLo; // |y/x| > 2^60
            else if (xNegative && k < -60) z = 0; // |y|/x < -2^-60
            else z = Atan((y < 0 ? -y : y) / (x < 0 ? -x : x));
            if (!xNegative) return yNegative ? -z : z;
            return yNegative ? (z - PiLo) - Pi : Pi - (z - PiLo);
        }

        // fdlibm atan for x >= 0 (finite): reduced to [-7/16, 7/16] about atan(1/2), atan(1), atan(3/2) or pi/2.
        static double Atan(double x)
        {
            // Below 7/16 (a foot's turn, nearly always) at once: on Mono every local that lives across a branch is a
            // store and a load on the chain.
            if (x < 0.4375) return x < 7.450580596923828e-9 ? x : x - x * AtanSeries(x * x);
            double hi, lo;
            if (x < 0.6875) { hi = 4.63647609000806093515e-01; lo = 2.26987774529616870924e-17; x = (2.0 * x - 1) / (2.0 + x); }
            else if (x < 1.1875) { hi = 7.85398163397448278999e-01; lo = 3.06161699786838301793e-17; x = (x - 1) / (x + 1); }
            else if (x < 2.4375) { hi = 9.82793723247329054082e-01; lo = 1.39033110312309984516e-17; x = (x - 1.5) / (1 + 1.5 * x); }
            else if (x < 7.37869762948382064640e19) { hi = 1.57079632679489655800e+00; lo = 6.12323399573676603587e-17; x = -1.0 / x; }
            else return 1.57079632679489655800e+00 + 6.12323399573676603587e-17;
            return hi - ((x * AtanSeries(x * x) - lo) - x);
        }

        /// <summary>atan(x) / x from z = x^2 &lt; 0.4375^2, no square root or division: 1 - fdlibm's atan series.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static double AtanOverXOfSquare(double z)
        {
            // 1 - z (A0 + A1 z + ... + A10 z^10), Estrin's form (see SinOverXOfSquare).
            double z2 = z * z, z4 = z2 * z2;
            double low = (A0 + A1 * z) + z2 * (A2 + A3 * z), high = (A4 + A5 * z) + z2 * (A6 + A7 * z);
            double top = (A8 + A9 * z) + z2 * A10;
            return 1 - z * ((low + z4 * high) + z4 * z4 * top);
        }

        const double A0 = 3.33333333333329318027e-01, A1 = -1.99999999998764832476e-01, A2 = 1.42857142725034663711e-01;
        const double A3 = -1.11111104054623557880e-01, A4 = 9.09088713343650656196e-02, A5 = -7.69187620504482999495e-02;
        const double A6 = 6.66107313738753120669e-02, A7 = -5.83357013379057348645e-02, A8 = 4.97687799461593236017e-02;
        const double A9 = -3.65315727442169155270e-02, A10 = 1.62858201153657823623e-02;

        // fdlibm's sum of aT[i] z^(i+1), i = 0..10, split in odd and even parts.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double AtanSeries(double z)
        {
            double w = z * z;
            double s1 = z * (A0 + w * (A2 + w * (A4 + w * (A6 + w * (A8 + w * A10)))));
            double s2 = w * (A1 + w * (A3 + w * (A5 + w * (A7 + w * A9))));
            return s1 + s2;
        }
    }
}

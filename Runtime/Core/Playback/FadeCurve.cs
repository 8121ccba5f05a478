using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// The shape of a cross-fade: a cubic from a start value and velocity to a target reached at rest, exactly at
    /// the fade's end. From rest it is the smoothstep (monotone, zero slope at both ends, so weights and poses start
    /// and stop moving without a kink). A fade that starts while another is under way keeps the current velocity,
    /// so a mood switched mid-fade bends smoothly toward the new target instead of jerking.
    /// </summary>
    /// <remarks>
    /// With end slope 0, the cubic Hermite from p0 (slope m) to p1 is monotone exactly when
    /// <c>0 &lt;= m * T / (p1 - p0) &lt;= 3</c>. The start velocity is clamped to that range: a fade never
    /// overshoots its target or turns back, at the price of a velocity kink when a new target lies behind the
    /// current motion (a reversal has to reverse somewhere).
    /// </remarks>
    internal static class FadeCurve
    {
        /// <summary>The start velocity (per second) actually used for a fade from <paramref name="start"/> to <paramref name="target"/> over <paramref name="durationSeconds"/>.</summary>
        public static double ClampStartVelocity(double start, double target, double startVelocity, double durationSeconds)
        {
            double delta = target - start;
            if (!(durationSeconds > 0) || delta == 0 || double.IsNaN(startVelocity)) return 0;
            double r = startVelocity * durationSeconds / delta;
            if (r < 0) r = 0;
            else if (r > 3) r = 3;
            return r * delta / durationSeconds;
        }

        /// <summary>
        /// Value and velocity (per second) of the fade at <paramref name="elapsedSeconds"/>; the target and 0 from
        /// <paramref name="durationSeconds"/> on (and for a zero duration), the start and its velocity before 0.
        /// </summary>
        /// <param name="start">Value at the start.</param>
        /// <param name="startVelocity">Velocity at the start, per second: pass it through <see cref="ClampStartVelocity"/> first for a monotone fade.</param>
        /// <param name="target">Value at the end.</param>
        /// <param name="durationSeconds">Fade length, seconds.</param>
        /// <param name="elapsedSeconds">Time since the start, seconds.</param>
        /// <param name="value">The value now.</param>
        /// <param name="velocity">Its derivative, per second.</param>
        public static void Evaluate(double start, double startVelocity, double target, double durationSeconds, double elapsedSeconds,
            out double value, out double velocity)
        {
            if (!(durationSeconds > 0) || elapsedSeconds >= durationSeconds)
            {
                value = target;
                velocity = 0;
                return;
            }
            if (!(elapsedSeconds > 0))
            {
                value = start;
                velocity = startVelocity;
                return;
            }
            At(elapsedSeconds / durationSeconds, out Basis basis);
            double delta = target - start, slope = startVelocity * durationSeconds;
            value = Value(basis, start, delta, slope);
            velocity = Velocity(basis, delta, slope, durationSeconds);
        }

        /// <summary>
        /// The cubic's basis at one fraction of a fade (0..1, exclusive): the same for every weight of a
        /// fader, which all fade in step, so <see cref="WeightFader"/> computes it once per frame.
        /// </summary>
        public struct Basis
        {
            /// <summary>Hermite basis with end slope 0: h01 = 3s^2 - 2s^3 (on the change), h10 = s - 2s^2 + s^3 (on the start slope).</summary>
            public double H01, H10;
            /// <summary>Their derivatives in s: 6s - 6s^2 and 1 - 4s + 3s^2.</summary>
            public double D01, D10;
        }

        /// <summary>The basis at fraction <paramref name="s"/> of the fade.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void At(double s, out Basis basis)
        {
            double s2 = s * s, s3 = s2 * s;
            basis.H01 = 3 * s2 - 2 * s3;
            basis.H10 = s - 2 * s2 + s3;
            basis.D01 = 6 * s - 6 * s2;
            basis.D10 = 1 - 4 * s + 3 * s2;
        }

        // Branch-free, so Mono's JIT keeps their doubles in registers where they are inlined (see TwoBoneIk).

        /// <summary>The value of a fade from <paramref name="start"/> by <paramref name="delta"/> (target - start) with start slope <paramref name="slope"/> (start velocity times the duration).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double Value(in Basis basis, double start, double delta, double slope) => start + delta * basis.H01 + slope * basis.H10;

        /// <summary>The velocity (per second) of that fade, <paramref name="durationSeconds"/> long.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double Velocity(in Basis basis, double delta, double slope, double durationSeconds) =>
            (delta * basis.D01 + slope * basis.D10) / durationSeconds;
    }
}

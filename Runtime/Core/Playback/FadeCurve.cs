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
            double s = elapsedSeconds / durationSeconds, delta = target - start, m = startVelocity * durationSeconds;
            double s2 = s * s, s3 = s2 * s;
            // Hermite basis with end slope 0: h01 = 3s^2 - 2s^3, h10 = s - 2s^2 + s^3.
            value = start + delta * (3 * s2 - 2 * s3) + m * (s - 2 * s2 + s3);
            velocity = (delta * (6 * s - 6 * s2) + m * (1 - 4 * s + 3 * s2)) / durationSeconds;
        }
    }
}

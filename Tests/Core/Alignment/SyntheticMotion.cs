using System;

namespace MotionStyle.Core.Tests.Alignment
{
    /// <summary>Multi-DOF test signals: per DOF a sum of sinusoids (0.6-3 Hz, gait-like), sampled through a time map.</summary>
    internal static class SyntheticMotion
    {
        /// <summary>
        /// DOF d at output frame i is F_d(timeOfFrame(i) / frameRate), F_d a fixed random sum of three sinusoids and
        /// an offset; the same seed gives the same F.
        /// </summary>
        public static double[][] Signals(int dofs, int frames, double frameRate, Func<double, double> timeOfFrame, int seed)
        {
            var rng = new Random(seed);
            var signals = new double[dofs][];
            for (int d = 0; d < dofs; d++)
            {
                double f1 = 0.6 + 0.6 * rng.NextDouble(), f2 = 1.5 + rng.NextDouble(), f3 = 2.5 + 0.5 * rng.NextDouble();
                double p1 = 6 * rng.NextDouble(), p2 = 6 * rng.NextDouble(), p3 = 6 * rng.NextDouble();
                double a2 = 0.3 + 0.4 * rng.NextDouble(), a3 = 0.1 + 0.2 * rng.NextDouble(), offset = 20 * rng.NextDouble() - 10;
                signals[d] = new double[frames];
                for (int i = 0; i < frames; i++)
                {
                    double t = timeOfFrame(i) / frameRate;
                    signals[d][i] = offset + Math.Sin(2 * Math.PI * f1 * t + p1) + a2 * Math.Sin(2 * Math.PI * f2 * t + p2)
                                  + a3 * Math.Sin(2 * Math.PI * f3 * t + p3);
                }
            }
            return signals;
        }

        public static double[][] Signals(int dofs, int frames, double frameRate, int seed) =>
            Signals(dofs, frames, frameRate, i => i, seed);

        /// <summary>Piecewise-linear map through the knots (xs increasing), linear extrapolation never needed.</summary>
        public static Func<double, double> PiecewiseLinear(double[] xs, double[] ys) => x =>
        {
            int k = 0;
            while (k < xs.Length - 2 && x > xs[k + 1]) k++;
            return ys[k] + (ys[k + 1] - ys[k]) * (x - xs[k]) / (xs[k + 1] - xs[k]);
        };

        /// <summary>
        /// <paramref name="signal"/> stretched uniformly in time by <paramref name="factor"/> (UTW, Fu et al. 2008): first
        /// sample onto first, last onto last, round((m - 1) factor) + 1 frames, values by Core's linear interpolation.
        /// </summary>
        public static double[] Stretched(double[] signal, double factor)
        {
            int m = signal.Length, n = (int)Math.Round((m - 1) * factor, MidpointRounding.AwayFromZero) + 1;
            var result = new double[n];
            for (int k = 0; k < n; k++) result[k] = k == n - 1 ? signal[m - 1] : Core.Signal.LinearInterpolation.At(signal, k * (double)(m - 1) / (n - 1));
            return result;
        }

        public static double[] Ones(int n)
        {
            var w = new double[n];
            for (int i = 0; i < n; i++) w[i] = 1;
            return w;
        }
    }
}

using System;
using MathNet.Numerics.LinearAlgebra;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// Folds signals onto the gait phase: a periodic least-squares fit (a Fourier series of a few harmonics in phase)
    /// averaged over every cycle of the clip, at evenly spaced phase samples.
    /// </summary>
    /// <remarks>A Fourier fit rather than phase bins: frames fall unevenly on phase, cycles are partial at the ends,
    /// and bins of a 4-cycle clip would be noisy; a few harmonics are what a gait's style holds (measured: 6 harmonics
    /// keep 99 % of the folded posture's variance on the dataset-2 walks).</remarks>
    public static class CycleFolding
    {
        /// <summary>Harmonics of the gait frequency kept by default.</summary>
        public const int DefaultHarmonics = 6;
        /// <summary>Phase samples per cycle stored in SF sets.</summary>
        public const int DefaultSamples = CycleForm.DefaultSamples;
        /// <summary>Tikhonov regularisation of the harmonic fit, relative to the frame count (keeps short clips stable).</summary>
        public const double Ridge = 1e-3;

        /// <summary>
        /// Folds every signal (DOF-major, one value per frame) onto phase and returns it sampled at
        /// <paramref name="samples"/> phases k / samples, phase-major: <c>result[k][dof]</c>.
        /// </summary>
        public static double[][] Fold(double[][] signals, double[] phaseCycles, int harmonics = DefaultHarmonics, int samples = DefaultSamples)
        {
            if (harmonics < 0 || harmonics > 32) throw new ArgumentOutOfRangeException(nameof(harmonics), harmonics, "Harmonics must be 0..32.");
            if (samples < 4 || samples > 4096) throw new ArgumentOutOfRangeException(nameof(samples), samples, "Samples must be 4..4096.");
            int n = phaseCycles.Length, columns = 2 * harmonics + 1, dofs = signals.Length;
            // Normal equations accumulated by hand over all DOFs at once: X^T X is shared, X^T y is one column per DOF,
            // in plain arrays (MathNet's indexers per frame and DOF cost more than the whole fit). The 13 x 13 Cholesky
            // stays MathNet's, solved one DOF column at a time: its solve of all columns at once runs them on the thread
            // pool, whose start-up costs a batch clip more than the solve itself (same arithmetic either way).
            for (int d = 0; d < dofs; d++)
                if (signals[d].Length != n) throw new ArgumentException($"Signal {d} has {signals[d].Length} frames, phase has {n}.", nameof(signals));
            var basis = new double[columns];
            var normal = new double[columns, columns];
            var rhs = new double[dofs * columns];
            for (int i = 0; i < n; i++)
            {
                FillBasis(phaseCycles[i], harmonics, basis);
                for (int a = 0; a < columns; a++)
                {
                    double ba = basis[a];
                    for (int b = 0; b <= a; b++) normal[a, b] += ba * basis[b];
                }
                for (int d = 0; d < dofs; d++)
                {
                    double y = signals[d][i];
                    int o = d * columns;
                    for (int a = 0; a < columns; a++) rhs[o + a] += basis[a] * y;
                }
            }
            for (int a = 0; a < columns; a++)
            {
                normal[a, a] += Ridge * n;
                for (int b = 0; b < a; b++) normal[b, a] = normal[a, b];
            }
            var cholesky = Matrix<double>.Build.DenseOfArray(normal).Cholesky();
            var coefficients = new double[dofs][];
            var column = new double[columns];
            for (int d = 0; d < dofs; d++)
            {
                Array.Copy(rhs, d * columns, column, 0, columns);
                coefficients[d] = cholesky.Solve(Vector<double>.Build.DenseOfArray(column)).AsArray() ?? throw new InvalidOperationException("MathNet returned a non-dense solution.");
            }
            var result = new double[samples][];
            for (int k = 0; k < samples; k++)
            {
                result[k] = new double[dofs];
                FillBasis(k / (double)samples, harmonics, basis);
                for (int d = 0; d < dofs; d++)
                {
                    double v = 0;
                    double[] c = coefficients[d];
                    for (int a = 0; a < columns; a++) v += basis[a] * c[a];
                    result[k][d] = v;
                }
            }
            return result;
        }

        static void FillBasis(double phase, int harmonics, double[] basis)
        {
            basis[0] = 1;
            for (int h = 1; h <= harmonics; h++)
            {
                double a = 2 * Math.PI * h * phase;
                basis[2 * h - 1] = Math.Cos(a);
                basis[2 * h] = Math.Sin(a);
            }
        }

        /// <summary>
        /// Value of DOF <paramref name="dof"/> of a folded cycle (phase-major) at <paramref name="phaseCycles"/>, by periodic
        /// linear interpolation between samples. Allocation-free.
        /// </summary>
        public static double Sample(double[][] cycle, int dof, double phaseCycles)
        {
            TableSampling.Locate(phaseCycles, cycle.Length, true, out int k, out int next, out double t);
            return cycle[k][dof] + (cycle[next][dof] - cycle[k][dof]) * t;
        }
    }
}

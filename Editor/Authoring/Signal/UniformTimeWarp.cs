using System;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Signal
{
    /// <summary>
    /// Uniform time warping (UTW, Fu et al. 2008): a signal linearly stretched or compressed in time, first sample onto
    /// first and last onto last, values by linear interpolation.
    /// </summary>
    public static class UniformTimeWarp
    {
        /// <summary>
        /// Length of a signal of <paramref name="length"/> frames stretched by <paramref name="factor"/> (Eq. 14's
        /// temporal ratio m_Y / m_N when warping a neutral onto a style): round((m - 1) * factor) + 1, half away from
        /// zero; 0 for an empty signal.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">The length is negative, or the factor is not positive and finite.</exception>
        public static int StretchedLength(int length, double factor)
        {
            if (length < 0) throw new ArgumentOutOfRangeException(nameof(length), length, "Length cannot be negative.");
            if (!(factor > 0) || double.IsInfinity(factor))
                throw new ArgumentOutOfRangeException(nameof(factor), factor, "Stretch factor must be positive and finite.");
            if (length == 0) return 0;
            double n = Math.Round((length - 1) * factor, MidpointRounding.AwayFromZero) + 1;
            if (n > int.MaxValue / 2) throw new ArgumentOutOfRangeException(nameof(factor), factor, "The stretched signal would be too long.");
            return (int)n;
        }

        /// <summary>
        /// The signal stretched in time by <paramref name="factor"/> (&gt; 1 longer, &lt; 1 shorter), of length
        /// <see cref="StretchedLength"/>.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">The factor is not positive and finite.</exception>
        public static double[] Stretch(double[] signal, double factor)
        {
            if (signal == null) throw new ArgumentNullException(nameof(signal));
            var result = new double[StretchedLength(signal.Length, factor)];
            Resample(signal, result);
            return result;
        }

        /// <summary>The signal resampled to <paramref name="length"/> frames over normalised time.</summary>
        /// <exception cref="ArgumentException">The signal is empty and the length is not 0.</exception>
        public static double[] Resample(ReadOnlySpan<double> signal, int length)
        {
            if (length < 0) throw new ArgumentOutOfRangeException(nameof(length), length, "Length cannot be negative.");
            var result = new double[length];
            Resample(signal, result);
            return result;
        }

        /// <summary>
        /// Writes the signal resampled to <c>result.Length</c> frames over normalised time into
        /// <paramref name="result"/>: result frame i samples the signal at frame i * (m - 1) / (n - 1). A one-frame
        /// result takes the first sample; a one-frame signal gives a constant. Allocation-free.
        /// </summary>
        /// <exception cref="ArgumentException">The signal is empty and the result is not.</exception>
        public static void Resample(ReadOnlySpan<double> signal, Span<double> result)
        {
            int m = signal.Length, n = result.Length;
            if (n == 0) return;
            if (m == 0) throw new ArgumentException("Cannot resample an empty signal.", nameof(signal));
            if (n == 1 || m == 1)
            {
                if (n == 1) result[0] = signal[0];
                else result.Fill(signal[0]);
                return;
            }
            // i * (m - 1) is an exact integer product, so the last position is exactly m - 1.
            double den = n - 1;
            for (int i = 0; i < n - 1; i++)
            {
                result[i] = LinearInterpolation.At(signal, i * (double)(m - 1) / den);
            }
            result[n - 1] = signal[m - 1];
        }
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// Gait phase of every frame of a cyclic action, from the feet's swing peaks: phase 0 at a left mid-swing
    /// (left foot highest above the right), 0.5 at a right mid-swing, linear in time between them and extrapolated
    /// at the ends with the mean half-cycle.
    /// </summary>
    public sealed class GaitPhase
    {
        GaitPhase(double[] phase, double periodSeconds, int[] leftPeaks, int[] rightPeaks)
        {
            Phase = phase; PeriodSeconds = periodSeconds; LeftPeaks = leftPeaks; RightPeaks = rightPeaks;
        }

        /// <summary>Unwrapped phase per frame, in cycles (0, 1, 2 ... at left mid-swings); take the fractional part for the position in a cycle.</summary>
        public double[] Phase { get; }
        /// <summary>Mean gait-cycle period, seconds (two steps).</summary>
        public double PeriodSeconds { get; }
        /// <summary>Frames of left mid-swing peaks.</summary>
        public int[] LeftPeaks { get; }
        /// <summary>Frames of right mid-swing peaks.</summary>
        public int[] RightPeaks { get; }
        /// <summary>Number of whole and partial cycles the clip spans.</summary>
        public double Cycles => Phase.Length > 0 ? Phase[Phase.Length - 1] - Phase[0] : 0;

        /// <summary>
        /// Finds the phase from the heights (cm) of the left and right feet per frame.
        /// Returns null when the clip shows fewer than two alternating swing peaks (not a gait, or too short).
        /// </summary>
        public static GaitPhase? FromFootHeights(double[] left, double[] right, double frameRate)
        {
            if (left.Length != right.Length) throw new ArgumentException("Foot height signals must have equal lengths.", nameof(right));
            int n = left.Length;
            if (n < 8) return null;
            var d = new double[n];
            for (int i = 0; i < n; i++) d[i] = left[i] - right[i];
            // Zero crossings come from a smoothed copy (mocap jitter would split a swing in two); the peaks themselves
            // from the raw signal, whose edge frames the smoothing would flatten (a 31-frame clip peaks 2 frames from its end).
            double[] raw = d;
            d = MovingAverage.Truncated(d, Math.Max(1, (int)Math.Round(0.05 * frameRate)));
            double amplitude = 0;
            foreach (double v in raw) amplitude = Math.Max(amplitude, Math.Abs(v));
            if (amplitude < 1.0) return null; // feet never more than 1 cm apart in height: not walking

            // Alternating extrema: the largest positive excursion between zero crossings is a left swing, the most negative a right swing.
            var extrema = new List<(int frame, bool left)>();
            int start = 0;
            double threshold = 0.2 * amplitude;
            while (start < n)
            {
                int sign = Math.Sign(d[start]);
                int end = start;
                while (end < n && Math.Sign(d[end]) == sign) end++;
                if (sign != 0)
                {
                    int best = start;
                    for (int i = start; i < end; i++) if (sign * raw[i] > sign * raw[best]) best = i;
                    bool interior = best > 0 && best < n - 1;
                    if (Math.Abs(raw[best]) >= threshold && interior)
                    {
                        bool isLeft = sign > 0;
                        if (extrema.Count > 0 && extrema[extrema.Count - 1].left == isLeft)
                        {
                            if (Math.Abs(raw[best]) > Math.Abs(raw[extrema[extrema.Count - 1].frame])) extrema[extrema.Count - 1] = (best, isLeft);
                        }
                        else extrema.Add((best, isLeft));
                    }
                }
                end = Math.Max(end, start + 1);
                start = end;
            }
            if (extrema.Count < 2) return null;

            var phase = new double[n];
            double halfSum = 0;
            for (int k = 1; k < extrema.Count; k++) halfSum += extrema[k].frame - extrema[k - 1].frame;
            double halfMean = halfSum / (extrema.Count - 1);
            if (halfMean < 1) return null;
            // Phase value at each extremum: left peaks at whole cycles, right peaks at halves.
            var at = new double[extrema.Count];
            at[0] = extrema[0].left ? 0.0 : 0.5;
            for (int k = 1; k < extrema.Count; k++) at[k] = at[k - 1] + 0.5;
            int e = 0;
            for (int i = 0; i < n; i++)
            {
                while (e + 1 < extrema.Count && extrema[e + 1].frame <= i) e++;
                if (i < extrema[0].frame)
                    phase[i] = at[0] - (extrema[0].frame - i) / (2 * halfMean);
                else if (e == extrema.Count - 1)
                    phase[i] = at[e] + (i - extrema[e].frame) / (2 * halfMean);
                else
                    phase[i] = at[e] + 0.5 * (i - extrema[e].frame) / (double)(extrema[e + 1].frame - extrema[e].frame);
            }
            // Shift by whole cycles so the values are comparable across clips: phase 0 is a left mid-swing, and the first frame lands in [0, 1).
            double shift = Math.Floor(phase[0]);
            for (int i = 0; i < n; i++) phase[i] -= shift;

            var leftPeaks = new List<int>();
            var rightPeaks = new List<int>();
            foreach (var x in extrema) (x.left ? leftPeaks : rightPeaks).Add(x.frame);
            return new GaitPhase(phase, 2 * halfMean / frameRate, leftPeaks.ToArray(), rightPeaks.ToArray());
        }

        /// <summary>
        /// Fractional frame of <paramref name="phaseCycles"/> (cycles, unwrapped) in this clip; phases beyond the clip's
        /// range are clamped to its ends.
        /// </summary>
        public double FrameAtPhase(double phaseCycles) => LinearInterpolation.FrameOf(Phase, phaseCycles);
    }
}

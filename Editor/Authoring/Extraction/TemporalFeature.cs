#nullable enable
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// The temporal feature: the paper's Eq. 14 (take lengths) and, for gaits, the ratio of mean gait-cycle periods;
    /// <see cref="ExtractionOptions.Temporal"/> says which one is the set's <see cref="TemporalFeatures.Ratio"/>.
    /// </summary>
    public sealed class TemporalFeature
    {
        TemporalFeature(double length, double? cycle, bool usesCycle) { LengthRatio = length; CycleRatio = cycle; UsesCycleRatio = usesCycle; }

        /// <summary>Eq. 14, Phi_temporal = m_Y / m_N, with the lengths in seconds ((m - 1) / fs).</summary>
        public double LengthRatio { get; }
        /// <summary>Style period over neutral period where both takes are gaits, else null.</summary>
        public double? CycleRatio { get; }
        /// <summary>Whether <see cref="Value"/> is the cycle ratio (else Eq. 14).</summary>
        public bool UsesCycleRatio { get; }
        /// <summary>The set's temporal feature: the cycle ratio where chosen and defined, else Eq. 14.</summary>
        public double Value => UsesCycleRatio ? CycleRatio!.Value : LengthRatio;

        /// <summary>
        /// Measures both ratios of a style take against its neutral: durations in seconds, and each one's mean gait
        /// period where it is a gait (null otherwise).
        /// </summary>
        public static TemporalFeature Measure(TemporalRatio mode, double styleSeconds, double neutralSeconds,
            double? stylePeriodSeconds, double? neutralPeriodSeconds)
        {
            double length = styleSeconds / neutralSeconds;
            double? cycle = stylePeriodSeconds.HasValue && neutralPeriodSeconds.HasValue ? stylePeriodSeconds.Value / neutralPeriodSeconds.Value : (double?)null;
            return new TemporalFeature(length, cycle, mode == TemporalRatio.Cycle && cycle.HasValue);
        }
    }
}

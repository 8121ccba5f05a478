#nullable enable
using System;

namespace MotionStyle.Core.Features
{
    /// <summary>Where a set's features came from: the clips extraction was given and the analysis rate it ran at.</summary>
    public sealed class SetSource
    {
        // A set creates its own (SecondaryFeatureSet.Source); nothing else needs one.
        internal SetSource() { }

        /// <summary>Name of the stylistic source clip.</summary>
        public string StyleClip { get; set; } = "";
        /// <summary>Names of every neutral clip offered.</summary>
        public string[] NeutralClips { get; set; } = Array.Empty<string>();
        /// <summary>Analysis rate every per-frame array of the set is sampled at (style, neutral, warp, residual), Hz.</summary>
        public double FrameRate { get; set; }
        /// <summary>Frames of the stylistic clip at <see cref="FrameRate"/>.</summary>
        public int FrameCount { get; set; }
        /// <summary>
        /// Which way the stylistic clip travels relative to its facing (measured by <see cref="Kinematics.TravelDirections"/>
        /// at extraction); sets written before the field existed read as forward. Playback keys what it applies to it
        /// (<see cref="Playback.DirectionRule"/>).
        /// </summary>
        public Kinematics.TravelDirection Travel { get; set; }
    }

    /// <summary>
    /// The temporal features: the ratio translation uses (<see cref="Ratio"/>), the two it may be (<see cref="LengthRatio"/>,
    /// Eq. 14, or <see cref="CycleRatio"/>, which <see cref="RatioSource"/> says), and the walking-speed ratio of gaits.
    /// </summary>
    public sealed class TemporalFeatures
    {
        // A set creates its own (SecondaryFeatureSet.Temporal); nothing else needs one.
        internal TemporalFeatures() { }

        /// <summary>The temporal ratio translation uses (style duration / neutral duration; &gt; 1 is slower).</summary>
        public double Ratio { get; set; } = 1;
        /// <summary>Which ratio <see cref="Ratio"/> is: the cycle-period ratio or Eq. 14's length ratio.</summary>
        public TemporalRatio RatioSource { get; set; } = TemporalRatio.Length;
        /// <summary>Eq. 14 in seconds: the stylistic clip's duration over the chosen neutral's.</summary>
        public double LengthRatio { get; set; } = 1;
        /// <summary>Cycle-based ratio: mean gait-cycle period of the style over the neutral's; null when either is not cyclic.</summary>
        public double? CycleRatio { get; set; }
        /// <summary>
        /// Walking speed of the style over the neutral's (root path, sway removed); null when either stays in place or the
        /// source had no root track. Gait translation sets the result's duration by it and its cadence by <see cref="Ratio"/>.
        /// </summary>
        public double? SpeedRatio { get; set; }
    }

    /// <summary>
    /// Movement and posture on the stylistic clip's timeline (<see cref="SetSource.FrameCount"/> frames at
    /// <see cref="SetSource.FrameRate"/>), frame-major <c>[frame][dof]</c>. A compact gait set leaves both empty: its cycle
    /// form carries what application reads (<see cref="Serialization.SfSetWriteOptions.CycleFormCarries"/>).
    /// </summary>
    public sealed class TimelineFeatures
    {
        // A set creates its own (SecondaryFeatureSet.Timeline); nothing else needs one.
        internal TimelineFeatures() { }

        /// <summary>Movement feature (Eq. 10), frame-major.</summary>
        public double[][] Movement { get; set; } = Array.Empty<double[]>();
        /// <summary>Smoothed posture feature (Eq. 13), frame-major.</summary>
        public double[][] Posture { get; set; } = Array.Empty<double[]>();
        /// <summary>Average posture (Eq. 11) per DOF.</summary>
        public double[] PostureAverage { get; set; } = Array.Empty<double>();
    }

    /// <summary>
    /// The neutral extraction chose, what binding another neutral aligns to (CoTW), and how every candidate scored.
    /// <see cref="Signals"/> and <see cref="WarpPath"/> are empty in a compact gait set, like <see cref="TimelineFeatures"/>.
    /// </summary>
    public sealed class ChosenNeutral
    {
        // A set creates its own (SecondaryFeatureSet.Neutral); nothing else needs one.
        internal ChosenNeutral() { }

        /// <summary>Name of the chosen neutral.</summary>
        public string Name { get; set; } = "";
        /// <summary>Frames of the chosen neutral at the analysis rate (<see cref="SetSource.FrameRate"/>).</summary>
        public int FrameCount { get; set; }
        /// <summary>The chosen neutral's DOFs at the analysis rate, frame-major <c>[frame][dof]</c>.</summary>
        public double[][] Signals { get; set; } = Array.Empty<double[]>();
        /// <summary>For every stylistic frame, the chosen neutral's fractional frame aligned to it (at the analysis rate).</summary>
        public double[] WarpPath { get; set; } = Array.Empty<double>();
        /// <summary>Similarity G of every candidate neutral after CoTW.</summary>
        public NeutralScore[] Similarity { get; set; } = Array.Empty<NeutralScore>();
    }
}

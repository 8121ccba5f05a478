#nullable enable
using System;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Features
{
    /// <summary>
    /// The secondary features of one stylistic clip: temporal ratio, per-DOF omega, movement and posture on the
    /// stylistic clip's timeline, the chosen neutral and every candidate's score, the warp between them, and for
    /// cyclic actions the cycle form (features folded onto gait phase). Plain data; <c>.sfset.json</c> holds the same.
    /// Layout of <see cref="Movement"/> and <see cref="Posture"/>: frame-major, <c>[frame][dof]</c>.
    /// </summary>
    public sealed class SecondaryFeatureSet
    {
        /// <summary>The file format's identifier.</summary>
        public const string FormatName = "motionstyle.sfset";
        /// <summary>The newest format version this code reads and writes (2: per-frame data optional where the cycle form carries it).</summary>
        public const int CurrentVersion = 2;

        /// <summary>Format version the set was read from (or <see cref="CurrentVersion"/>).</summary>
        public int Version { get; set; } = CurrentVersion;
        /// <summary>Analysis rate the features are sampled at, Hz.</summary>
        public double FrameRate { get; set; }
        /// <summary>Frames of the stylistic clip at <see cref="FrameRate"/>.</summary>
        public int FrameCount { get; set; }
        /// <summary>The temporal ratio translation uses (style duration / neutral duration; &gt; 1 is slower).</summary>
        public double Temporal { get; set; } = 1;
        /// <summary>Eq. 14 in seconds: the stylistic clip's duration over the chosen neutral's.</summary>
        public double TemporalLength { get; set; } = 1;
        /// <summary>Cycle-based ratio: mean gait-cycle period of the style over the neutral's; null when either is not cyclic.</summary>
        public double? TemporalCycle { get; set; }
        /// <summary>Which ratio <see cref="Temporal"/> is: the cycle-period ratio or Eq. 14's length ratio.</summary>
        public TemporalRatio TemporalSource { get; set; } = TemporalRatio.Length;
        /// <summary>
        /// Walking speed of the style over the neutral's (root path, sway removed); null when either stays in place or the
        /// source had no root track. Gait translation sets the result's duration by it and its cadence by <see cref="Temporal"/>.
        /// </summary>
        public double? SpeedRatio { get; set; }
        /// <summary>The DOFs, in signal order.</summary>
        public DofFeature[] Dofs { get; set; } = Array.Empty<DofFeature>();
        /// <summary>Movement feature (Eq. 10), frame-major; empty in a compact gait set (<see cref="Serialization.SfSetWriteOptions.CycleFormCarries"/>), like <see cref="Posture"/>, <see cref="WarpPath"/> and <see cref="NeutralSignals"/>.</summary>
        public double[][] Movement { get; set; } = Array.Empty<double[]>();
        /// <summary>Smoothed posture feature (Eq. 13), frame-major.</summary>
        public double[][] Posture { get; set; } = Array.Empty<double[]>();
        /// <summary>Average posture (Eq. 11) per DOF.</summary>
        public double[] PostureAverage { get; set; } = Array.Empty<double>();
        /// <summary>Name of the chosen neutral.</summary>
        public string Neutral { get; set; } = "";
        /// <summary>Similarity G of every candidate neutral after CoTW.</summary>
        public NeutralScore[] Similarity { get; set; } = Array.Empty<NeutralScore>();
        /// <summary>For every stylistic frame, the chosen neutral's fractional frame aligned to it (at <see cref="FrameRate"/>).</summary>
        public double[] WarpPath { get; set; } = Array.Empty<double>();
        /// <summary>Frames of the chosen neutral at <see cref="FrameRate"/>.</summary>
        public int NeutralFrameCount { get; set; }
        /// <summary>The chosen neutral's DOFs at <see cref="FrameRate"/>, frame-major: what binding another neutral aligns to (CoTW).</summary>
        public double[][] NeutralSignals { get; set; } = Array.Empty<double[]>();
        /// <summary>Name of the stylistic source clip.</summary>
        public string StyleClip { get; set; } = "";
        /// <summary>Names of every neutral clip offered.</summary>
        public string[] NeutralClips { get; set; } = Array.Empty<string>();
        /// <summary>The skeleton and DOF encoding the features belong to.</summary>
        public SkeletonDescription Skeleton { get; set; } = new SkeletonDescription();
        /// <summary>Features folded onto gait phase, for cyclic actions; null otherwise.</summary>
        public CycleForm? Cycle { get; set; }
        /// <summary>Movement the cycle form does not explain (gaits), played on the output's own time; null when none was kept.</summary>
        public MovementResidual? Residual { get; set; }
        /// <summary>J(omega) curves: users want to see them.</summary>
        public OmegaCurves? Omega { get; set; }
        /// <summary>
        /// Which way the stylistic clip travels relative to its facing (measured by <see cref="Kinematics.TravelDirections"/>
        /// at extraction); sets written before the field existed read as forward. Playback keys what it applies to it
        /// (<see cref="Playback.DirectionRule"/>).
        /// </summary>
        public Kinematics.TravelDirection Travel { get; set; }
        /// <summary>The settings that produced the set.</summary>
        public ExtractionSettings Settings { get; set; } = new ExtractionSettings();

        /// <summary>Number of DOFs.</summary>
        public int DofCount => Dofs.Length;
    }

    /// <summary>One DOF's identity and per-DOF results.</summary>
    public sealed class DofFeature
    {
        /// <summary>DOF name, e.g. "Spine.rx".</summary>
        public string Name { get; set; } = "";
        /// <summary>Weight (Eq. 3's u).</summary>
        public double Weight { get; set; }
        /// <summary>Cue rate chosen for the DOF, Hz (Eq. 9).</summary>
        public double Omega { get; set; }
    }

    /// <summary>A candidate neutral's similarity.</summary>
    public sealed class NeutralScore
    {
        /// <summary>The neutral's name.</summary>
        public string Neutral { get; set; } = "";
        /// <summary>G after CoTW (Eq. 3, normalised by the weight sum), in [-1, 1].</summary>
        public double Score { get; set; }
    }

    /// <summary>Features folded onto gait phase and averaged over the style's cycles.</summary>
    public sealed class CycleForm
    {
        /// <summary>Phase samples per cycle that extraction stores by default (the runtime's fallback contact table
        /// uses the same resolution).</summary>
        public const int DefaultSamples = 64;

        /// <summary>Phase samples per cycle: sample k is at phase k / Samples (0 = left mid-swing).</summary>
        public int Samples => Movement.Length;
        /// <summary>Movement by phase, phase-major <c>[sample][dof]</c>.</summary>
        public double[][] Movement { get; set; } = Array.Empty<double[]>();
        /// <summary>Posture by phase, phase-major <c>[sample][dof]</c>.</summary>
        public double[][] Posture { get; set; } = Array.Empty<double[]>();
        /// <summary>Mean gait-cycle period of the stylistic clip, seconds.</summary>
        public double StylePeriodSeconds { get; set; }
        /// <summary>Mean gait-cycle period of the chosen neutral, seconds.</summary>
        public double NeutralPeriodSeconds { get; set; }
        /// <summary>Cycles of the stylistic clip the fold averaged.</summary>
        public double Cycles { get; set; }
    }

    /// <summary>J(omega) for every DOF and J_seq, over the omega grid.</summary>
    public sealed class OmegaCurves
    {
        /// <summary>The omega grid, Hz (only values giving a distinct, valid cue count).</summary>
        public double[] OmegaHz { get; set; } = Array.Empty<double>();
        /// <summary>J per DOF, DOF-major <c>[dof][grid index]</c>.</summary>
        public double[][] J { get; set; } = Array.Empty<double[]>();
        /// <summary>J_seq (weighted over DOFs, normalised by the weight sum) per grid value.</summary>
        public double[] JSeq { get; set; } = Array.Empty<double>();
    }

    /// <summary>The skeleton and DOF encoding an SF set applies to.</summary>
    public sealed class SkeletonDescription
    {
        /// <summary>Joint names, parents first.</summary>
        public string[] Joints { get; set; } = Array.Empty<string>();
        /// <summary>Parent index per joint (-1 for roots).</summary>
        public int[] Parents { get; set; } = Array.Empty<int>();
        /// <summary>Channel names per joint ("Zrotation" ...).</summary>
        public string[][] Channels { get; set; } = Array.Empty<string[]>();
        /// <summary>Rest offset per joint, cm, as [x, y, z].</summary>
        public double[][] Offsets { get; set; } = Array.Empty<double[]>();
        /// <summary>How rotations are encoded.</summary>
        public RotationMode RotationMode { get; set; } = RotationMode.LogMap;
        /// <summary>The motion root joint's name.</summary>
        public string MotionRoot { get; set; } = "";
        /// <summary>
        /// The frame the rotations are expressed in: "bvh" (right-handed, Y up, as in the BVH files the set came from) or
        /// "" (the frame of the source clips, e.g. Unity's). A Unity rig imported from BVH is mirrored in X, so players
        /// convert "bvh" sets once when they bind them (<see cref="Playback.FrameMirror"/>).
        /// </summary>
        public string CoordinateFrame { get; set; } = "";
        /// <summary>Reference rotation per joint as [w, x, y, z] (log-map DOFs are measured from it).</summary>
        public double[][] Reference { get; set; } = Array.Empty<double[]>();

        /// <summary>Reference rotations as quaternions.</summary>
        public Quat[] ReferenceQuats()
        {
            var q = new Quat[Reference.Length];
            for (int i = 0; i < q.Length; i++) q[i] = new Quat(Reference[i][0], Reference[i][1], Reference[i][2], Reference[i][3]);
            return q;
        }
    }

    /// <summary>Settings of an extraction, recorded in the set so results can be reproduced.</summary>
    public sealed class ExtractionSettings
    {
        /// <summary>Per-DOF omega (J) or one for the sequence (J_seq).</summary>
        public OmegaMode OmegaMode { get; set; } = OmegaMode.PerDof;
        /// <summary>Where omega stopped on J: 0 at the first maximum, else the lowest omega within this of the maximum.</summary>
        public double OmegaTolerance { get; set; }
        /// <summary>Least-squares or interpolating (the paper) cue splines.</summary>
        public CueFit CueFit { get; set; } = CueFit.LeastSquares;
        /// <summary>Reference segment length CoTW used, frames at <see cref="SecondaryFeatureSet.FrameRate"/>.</summary>
        public int CotwSegmentFrames { get; set; }
        /// <summary>CoTW slack used, frames.</summary>
        public int CotwSlackFrames { get; set; }
        /// <summary>How the neutral library was searched.</summary>
        public NeutralSearch NeutralSearch { get; set; } = NeutralSearch.Screened;
        /// <summary>Posture smoothing parameter r of Eq. 13.</summary>
        public double PostureSmoothing { get; set; } = 0.01;
        /// <summary><see cref="AlignmentMode.Phase"/> (cyclic default) or <see cref="AlignmentMode.Cotw"/>: how translation maps the features onto a target.</summary>
        public AlignmentMode Alignment { get; set; } = AlignmentMode.Phase;
    }
}

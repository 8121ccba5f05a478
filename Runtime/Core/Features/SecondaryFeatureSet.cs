#nullable enable
using System;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Features
{
    /// <summary>
    /// The secondary features of one stylistic clip, grouped by what they describe: where they came from
    /// (<see cref="Source"/>: the clips, the analysis rate, the direction of travel), the temporal features
    /// (<see cref="Temporal"/>), movement and posture on the stylistic clip's timeline (<see cref="Timeline"/>), the chosen
    /// neutral and the warp onto it (<see cref="Neutral"/>), for cyclic actions the cycle form (<see cref="Cycle"/>, features
    /// folded onto gait phase) and what it leaves out (<see cref="Residual"/>), and how they were extracted
    /// (<see cref="Settings"/>, <see cref="Omega"/>). Plain data; a <c>.sfset</c> file holds the same, flat.
    /// </summary>
    /// <remarks>
    /// The groups belong to the set (never null, never shared between sets); code that builds a set fills them with
    /// nested initializers: <c>new SecondaryFeatureSet { Source = { FrameRate = 60 }, Temporal = { Ratio = 1.2 } }</c>.
    /// </remarks>
    public sealed class SecondaryFeatureSet
    {
        /// <summary>The file format's identifier.</summary>
        public const string FormatName = "motionstyle.sfset";
        /// <summary>The newest format version this code reads and writes (2: per-frame data optional where the cycle form carries it).</summary>
        public const int CurrentVersion = 2;

        /// <summary>A set of the current format version, every group empty.</summary>
        public SecondaryFeatureSet() : this(CurrentVersion) { }

        /// <summary>A set read from format <paramref name="version"/>, every group empty.</summary>
        public SecondaryFeatureSet(int version) { Version = version; }

        /// <summary>Format version the set was read from (or <see cref="CurrentVersion"/>).</summary>
        public int Version { get; }
        /// <summary>Where the features came from: the stylistic clip, the neutrals offered, the analysis rate and frames, the direction of travel.</summary>
        public SetSource Source { get; } = new SetSource();
        /// <summary>The DOFs, in signal order: name, weight and cue rate of each.</summary>
        public DofFeature[] Dofs { get; set; } = Array.Empty<DofFeature>();
        /// <summary>The temporal features: the ratio translation uses, the length and cycle ratios it came from, the speed ratio.</summary>
        public TemporalFeatures Temporal { get; } = new TemporalFeatures();
        /// <summary>Movement and posture on the stylistic clip's timeline (frame-major <c>[frame][dof]</c>), and the average posture.</summary>
        public TimelineFeatures Timeline { get; } = new TimelineFeatures();
        /// <summary>The chosen neutral: its name, frames and signals, the warp of the style onto it, and every candidate's score.</summary>
        public ChosenNeutral Neutral { get; } = new ChosenNeutral();
        /// <summary>Features folded onto gait phase, for cyclic actions; null otherwise.</summary>
        public CycleForm? Cycle { get; set; }
        /// <summary>Movement the cycle form does not explain (gaits), played on the output's own time; null when none was kept.</summary>
        public MovementResidual? Residual { get; set; }
        /// <summary>The skeleton and DOF encoding the features belong to.</summary>
        public SkeletonDescription Skeleton { get; set; } = new SkeletonDescription();
        /// <summary>The settings that produced the set.</summary>
        public ExtractionSettings Settings { get; } = new ExtractionSettings();
        /// <summary>J(omega) curves: users want to see them.</summary>
        public OmegaCurves? Omega { get; set; }

        /// <summary>Number of DOFs.</summary>
        public int DofCount => Dofs.Length;
    }

    /// <summary>One DOF's identity and per-DOF results.</summary>
    public sealed class DofFeature
    {
        /// <summary>A DOF named <paramref name="name"/> with weight <paramref name="weight"/> and cue rate <paramref name="omega"/>.</summary>
        public DofFeature(string name, double weight, double omega) { Name = name; Weight = weight; Omega = omega; }

        /// <summary>DOF name, e.g. "Spine.rx".</summary>
        public string Name { get; }
        /// <summary>Weight (Eq. 3's u).</summary>
        public double Weight { get; }
        /// <summary>Cue rate chosen for the DOF, Hz (Eq. 9).</summary>
        public double Omega { get; }
    }

    /// <summary>A candidate neutral's similarity.</summary>
    public sealed class NeutralScore
    {
        /// <summary>Candidate <paramref name="neutral"/> scored <paramref name="score"/>.</summary>
        public NeutralScore(string neutral, double score) { Neutral = neutral; Score = score; }

        /// <summary>The neutral's name.</summary>
        public string Neutral { get; }
        /// <summary>G after CoTW (Eq. 3, normalised by the weight sum), in [-1, 1].</summary>
        public double Score { get; }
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
        /// <summary>J per DOF (<paramref name="j"/>) and J_seq (<paramref name="jSeq"/>) over the grid <paramref name="omegaHz"/>.</summary>
        public OmegaCurves(double[] omegaHz, double[][] j, double[] jSeq) { OmegaHz = omegaHz; J = j; JSeq = jSeq; }

        /// <summary>The omega grid, Hz (only values giving a distinct, valid cue count).</summary>
        public double[] OmegaHz { get; }
        /// <summary>J per DOF, DOF-major <c>[dof][grid index]</c>.</summary>
        public double[][] J { get; }
        /// <summary>J_seq (weighted over DOFs, normalised by the weight sum) per grid value.</summary>
        public double[] JSeq { get; }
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
        // A set creates its own (SecondaryFeatureSet.Settings); nothing else needs one.
        internal ExtractionSettings() { }

        /// <summary>Per-DOF omega (J) or one for the sequence (J_seq).</summary>
        public OmegaMode OmegaMode { get; set; } = OmegaMode.PerDof;
        /// <summary>Where omega stopped on J: 0 at the first maximum, else the lowest omega within this of the maximum.</summary>
        public double OmegaTolerance { get; set; }
        /// <summary>Least-squares or interpolating (the paper) cue splines.</summary>
        public CueFit CueFit { get; set; } = CueFit.LeastSquares;
        /// <summary>Reference segment length CoTW used, frames at the analysis rate (<see cref="SetSource.FrameRate"/>).</summary>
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

using System;
using MotionStyle.Core.Features;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Converts an SF set extracted from BVH (right-handed, Y up) to a rig mirrored in X, as Unity's left-handed frame
    /// imports it (<c>MotionStyle.Authoring.AssetWriting.BvhClipConversion</c>, Editor-only): rotations (w, x, y, z) become (w, x, -y, -z), rotation
    /// vectors (x, y, z) become (x, -y, -z), Y and Z Euler angles and X translations change sign. The mirror respects
    /// composition, so a set converted once plays on the mirrored rig exactly as the original plays in BVH's frame.
    /// </summary>
    internal static class FrameMirror
    {
        /// <summary>The <see cref="SkeletonDescription.CoordinateFrame"/> of sets extracted from BVH.</summary>
        public const string BvhFrame = "bvh";

        /// <summary>True when <paramref name="set"/>'s rotations are in BVH's right-handed frame.</summary>
        public static bool IsBvhFrame(SecondaryFeatureSet set) => set.Skeleton?.CoordinateFrame == BvhFrame;

        /// <summary>-1 for DOF components that change sign under the X mirror, +1 otherwise.</summary>
        public static double SignOf(string dofName)
        {
            int dot = dofName.LastIndexOf('.');
            string part = dot >= 0 ? dofName.Substring(dot + 1) : dofName;
            switch (part)
            {
                case "ry": case "rz": case "Yrotation": case "Zrotation": case "Xposition": return -1;
                default: return 1;
            }
        }

        /// <summary>Metres per BVH centimetre: the scale the editor's BVH importer applies by default (here, in the player
        /// core, because mirroring needs it at bind time; the Editor-only importer refers to it).</summary>
        public const double BvhImportScale = 0.01;

        /// <summary>
        /// The factor from a BVH DOF's unit to the imported rig's: translations (the root height, position channels) go from
        /// centimetres to metres as the BVH importer scales them (<see cref="BvhImportScale"/>); rotations keep degrees.
        /// </summary>
        public static double UnitOf(string dofName)
        {
            int dot = dofName.LastIndexOf('.');
            string part = dot >= 0 ? dofName.Substring(dot + 1) : dofName;
            switch (part)
            {
                case "height": case "Xposition": case "Yposition": case "Zposition": return BvhImportScale;
                default: return 1;
            }
        }

        /// <summary>A mirrored deep copy of the parts a player uses (features, cycle form, movement residual, neutral, references), marked unframed.</summary>
        public static SecondaryFeatureSet BvhToUnity(SecondaryFeatureSet set)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            var sign = new double[set.DofCount];
            for (int d = 0; d < sign.Length; d++) sign[d] = SignOf(set.Dofs[d].Name) * UnitOf(set.Dofs[d].Name);
            var copy = new SecondaryFeatureSet(set.Version)
            {
                // Travel is relative to the body's facing, and the mirror carries the rig with the motion (the body's left stays
                // its left), so every direction keeps its word.
                Source = { StyleClip = set.Source.StyleClip, NeutralClips = set.Source.NeutralClips, FrameRate = set.Source.FrameRate, FrameCount = set.Source.FrameCount, Travel = set.Source.Travel },
                Temporal =
                {
                    Ratio = set.Temporal.Ratio, RatioSource = set.Temporal.RatioSource, LengthRatio = set.Temporal.LengthRatio,
                    CycleRatio = set.Temporal.CycleRatio, SpeedRatio = set.Temporal.SpeedRatio,
                },
                Timeline = { Movement = Rows(set.Timeline.Movement, sign), Posture = Rows(set.Timeline.Posture, sign), PostureAverage = Row(set.Timeline.PostureAverage, sign) },
                Neutral =
                {
                    Name = set.Neutral.Name, FrameCount = set.Neutral.FrameCount, Signals = Rows(set.Neutral.Signals, sign),
                    WarpPath = set.Neutral.WarpPath, Similarity = set.Neutral.Similarity,
                },
                Dofs = set.Dofs, Omega = set.Omega,
                Settings =
                {
                    OmegaMode = set.Settings.OmegaMode, OmegaTolerance = set.Settings.OmegaTolerance, CueFit = set.Settings.CueFit,
                    CotwSegmentFrames = set.Settings.CotwSegmentFrames, CotwSlackFrames = set.Settings.CotwSlackFrames,
                    NeutralSearch = set.Settings.NeutralSearch, PostureSmoothing = set.Settings.PostureSmoothing, Alignment = set.Settings.Alignment,
                },
            };
            if (set.Cycle != null)
                copy.Cycle = new CycleForm
                {
                    Movement = Rows(set.Cycle.Movement, sign), Posture = Rows(set.Cycle.Posture, sign),
                    StylePeriodSeconds = set.Cycle.StylePeriodSeconds, NeutralPeriodSeconds = set.Cycle.NeutralPeriodSeconds, Cycles = set.Cycle.Cycles,
                };
            if (set.Residual != null)
            {
                // The residual's columns are the kept DOFs: each takes its own DOF's sign and unit.
                var kept = new double[set.Residual.Dofs.Length];
                for (int k = 0; k < kept.Length; k++) { int d = set.Residual.Dofs[k]; kept[k] = d >= 0 && d < sign.Length ? sign[d] : 1; }
                copy.Residual = new MovementResidual { Dofs = (int[])set.Residual.Dofs.Clone(), Values = Rows(set.Residual.Values, kept) };
            }
            SkeletonDescription s = set.Skeleton;
            var reference = new double[s.Reference.Length][];
            for (int j = 0; j < reference.Length; j++)
            {
                double[] q = s.Reference[j];
                reference[j] = q.Length == 4 ? new[] { q[0], q[1], -q[2], -q[3] } : (double[])q.Clone();
            }
            copy.Skeleton = new SkeletonDescription
            {
                Joints = s.Joints, Parents = s.Parents, Channels = s.Channels, Offsets = s.Offsets, RotationMode = s.RotationMode,
                MotionRoot = s.MotionRoot, Reference = reference, CoordinateFrame = "",
            };
            return copy;
        }

        static double[][] Rows(double[][] rows, double[] sign)
        {
            var result = new double[rows.Length][];
            for (int i = 0; i < rows.Length; i++) result[i] = Row(rows[i], sign);
            return result;
        }

        static double[] Row(double[] row, double[] sign)
        {
            var result = new double[row.Length];
            for (int d = 0; d < row.Length; d++) result[d] = d < sign.Length ? row[d] * sign[d] : row[d];
            return result;
        }
    }
}

using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>World positions of each foot's ankle and toe over a clip, and the choice of the point in contact.</summary>
    /// <remarks>
    /// The point in contact is the toe once it is down (within <see cref="ToeDownCm"/> of its floor) and not rising,
    /// else whichever of ankle and toe is nearer its own floor level: the ankle at heel strike, the toe at push-off. Each point has its
    /// own floor because a joint is not the sole: the Bandai ankle stands 11.7 cm up when the foot is flat, the toe
    /// 4.2 cm. A flat foot has both points down; on a styled (retimed, re-posed) leg they are not both still, and
    /// pinning the heel there let the toe slide: on slow, shuffling walks (elderly applied to dataset-2 neutrals) the
    /// stance toe slid at a median of 4.2 cm/s with the nearer-point rule alone, against 1.1-1.6 cm/s in real takes.
    /// </remarks>
    internal sealed class FootTrajectories
    {
        FootTrajectories(Vec3[][] ankle, Vec3[][] toe, Vec3[] root, Quat[] rootParentRotation, double toeDownCm)
        {
            ToeDownCm = toeDownCm;
            Ankle = ankle;
            Toe = toe;
            Root = root;
            RootParentRotation = rootParentRotation;
        }

        /// <summary>Toe height above its floor (cm, 1 for a 90 cm leg, scaled) below which the toe carries the foot.</summary>
        public double ToeDownCm { get; }
        /// <summary>Ankle world positions, [leg][frame], cm.</summary>
        public Vec3[][] Ankle { get; }
        /// <summary>Toe world positions, [leg][frame], cm; the ankle's when the leg has no toe.</summary>
        public Vec3[][] Toe { get; }
        /// <summary>World positions of the root joint asked for, per frame, cm; empty when none was.</summary>
        public Vec3[] Root { get; }
        /// <summary>World rotation of the root joint's parent per frame (identity for a top-level joint).</summary>
        public Quat[] RootParentRotation { get; }

        /// <summary>Runs FK over every frame once, keeping the foot points and, when <paramref name="root"/> is a
        /// joint index, that joint's path.</summary>
        public static FootTrajectories Compute(MotionClip clip, LegRig legs, int root = -1)
        {
            int frames = clip.FrameCount, joints = clip.Skeleton.JointCount;
            var ankle = new Vec3[legs.Count][];
            var toe = new Vec3[legs.Count][];
            for (int leg = 0; leg < legs.Count; leg++) { ankle[leg] = new Vec3[frames]; toe[leg] = new Vec3[frames]; }
            var positions = new Vec3[joints];
            var rotations = new Quat[joints];
            var rootPath = new Vec3[root >= 0 ? frames : 0];
            var rootParent = new Quat[root >= 0 ? frames : 0];
            int rootParentIndex = root >= 0 ? clip.Skeleton.Joints[root].Parent : -1;
            for (int f = 0; f < frames; f++)
            {
                ForwardKinematics.World(clip.Skeleton, clip.Frame(f), positions, rotations);
                for (int leg = 0; leg < legs.Count; leg++)
                {
                    LegJoints l = legs[leg];
                    ankle[leg][f] = positions[l.Ankle];
                    toe[leg][f] = l.HasToe ? positions[l.Toe] : positions[l.Ankle];
                }
                if (root < 0) continue;
                rootPath[f] = positions[root];
                rootParent[f] = rootParentIndex >= 0 ? rotations[rootParentIndex] : Quat.Identity;
            }
            return new FootTrajectories(ankle, toe, rootPath, rootParent, ToeDownCmFor(legs));
        }

        /// <summary>The toe height (cm above its floor, for a 90 cm leg) that counts as down: real stance toes stay within it.</summary>
        const double ToeDownCmFor90CmLeg = 1.0;

        /// <summary>The toe's "down" height for these legs, cm (<see cref="ToeDownCm"/>).</summary>
        public static double ToeDownCmFor(LegRig legs) => ToeDownForLegLength(legs.MeanLengthCm);

        /// <summary>The toe's "down" height for a leg (hip to knee to ankle) of <paramref name="legLength"/>, in the same
        /// units: the one rule for BVH rigs in cm and for the Unity job's rig in its own units.</summary>
        internal static double ToeDownForLegLength(double legLength) => ToeDownCmFor90CmLeg * legLength / 90;

        /// <summary>True when the toe rather than the ankle is the point in contact at <paramref name="frame"/>.</summary>
        public bool ToeIsLower(int leg, int frame, double ankleFloorCm, double toeFloorCm) =>
            StanceStep.ToeIsLower(Ankle[leg][frame], Toe[leg][frame], frame > 0 ? Toe[leg][frame - 1] : Toe[leg][frame], frame > 0,
                ankleFloorCm, toeFloorCm, ToeDownCm);

        /// <summary>
        /// Horizontal displacement (cm, Y zeroed) from <paramref name="frame"/> - 1 to <paramref name="frame"/> of the
        /// point in contact at <paramref name="frame"/>: the foot's slide, if the foot is planted.
        /// </summary>
        public Vec3 SlideStep(int leg, int frame, double ankleFloorCm, double toeFloorCm) =>
            SlideStep(leg, frame, ToeIsLower(leg, frame, ankleFloorCm, toeFloorCm));

        /// <summary>Horizontal displacement (cm, Y zeroed) from <paramref name="frame"/> - 1 to <paramref name="frame"/> of the toe or the ankle.</summary>
        public Vec3 SlideStep(int leg, int frame, bool toe)
        {
            Vec3[] path = toe ? Toe[leg] : Ankle[leg];
            Vec3 d = path[frame] - path[frame - 1];
            return new Vec3(d.X, 0, d.Z);
        }

        /// <summary>How far the foot's lower point is below its floor level at <paramref name="frame"/>, cm (0 when above).</summary>
        public double Penetration(int leg, int frame, double ankleFloorCm, double toeFloorCm) =>
            StanceStep.Penetration(Ankle[leg][frame], Toe[leg][frame], ankleFloorCm, toeFloorCm);

        /// <summary>Horizontal (XZ) length of a vector, cm.</summary>
        public static double Horizontal(Vec3 v) => Math.Sqrt(v.X * v.X + v.Z * v.Z);

        /// <summary>Linear-interpolated percentile (0..100) of the values; 0 for an empty array.</summary>
        public static double Percentile(double[] values, double percent)
        {
            if (values.Length == 0) return 0;
            var sorted = (double[])values.Clone();
            Array.Sort(sorted);
            double rank = percent / 100.0 * (sorted.Length - 1);
            int lo = (int)Math.Floor(rank);
            int hi = Math.Min(lo + 1, sorted.Length - 1);
            return sorted[lo] + (sorted[hi] - sorted[lo]) * (rank - lo);
        }
    }
}

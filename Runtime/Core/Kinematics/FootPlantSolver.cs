using System;
using System.Runtime.CompilerServices;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>One leg's animated world transforms in one frame (cm, Y up). Fill from FK or from Unity stream handles.</summary>
    public struct LegPose
    {
        /// <summary>Hip (upper-leg joint) world position, cm.</summary>
        public Vec3 HipPosition;
        /// <summary>Knee (lower-leg joint) world position, cm.</summary>
        public Vec3 KneePosition;
        /// <summary>Ankle (foot joint) world position, cm.</summary>
        public Vec3 AnklePosition;
        /// <summary>Toe joint world position, cm; set it to <see cref="AnklePosition"/> when the rig has no toe.</summary>
        public Vec3 ToePosition;
        /// <summary>Hip world rotation.</summary>
        public Quat HipRotation;
        /// <summary>Knee world rotation.</summary>
        public Quat KneeRotation;
        /// <summary>Ankle world rotation (kept: the foot keeps its animated orientation in the world).</summary>
        public Quat AnkleRotation;
    }

    /// <summary>The contact state of one foot in one frame.</summary>
    public struct FootPlantGoal
    {
        /// <summary>Where the ankle should be, world, cm: the planted position (see <c>FootPlantCorrection</c> for how the offline pass picks it).</summary>
        public Vec3 AnkleTarget;
        /// <summary>0 when the foot is free, 1 when planted, in between while blending into or out of a contact.</summary>
        public double ContactWeight;
    }

    /// <summary>Tuning of <see cref="FootPlantSolver"/>.</summary>
    public struct FootPlantSettings
    {
        /// <summary>Soft IK zone as a fraction of the leg's length (see <see cref="TwoBoneIkInput.SoftFraction"/>).</summary>
        public double SoftFraction;
        /// <summary>
        /// How far (fraction of leg length) the pole hint is pushed from the animated knee toward the toes. It keeps
        /// the knee's side defined when the animated leg is straight, where the knee's own offset from the hip-ankle
        /// line vanishes; a bent knee's offset is far larger, so its animated direction wins.
        /// </summary>
        public double KneeForwardBiasFraction;

        /// <summary>Soft zone and knee bias both 1 % of the leg (the <c>CorrectionOptions</c> defaults).</summary>
        public static FootPlantSettings Default => new FootPlantSettings { SoftFraction = 0.01, KneeForwardBiasFraction = 0.01 };
    }

    /// <summary>The corrected leg: new world rotations (ankle unchanged in the world) and joint positions.</summary>
    public struct LegCorrection
    {
        /// <summary>New hip world rotation.</summary>
        public Quat HipRotation;
        /// <summary>New knee world rotation.</summary>
        public Quat KneeRotation;
        /// <summary>Ankle world rotation: the animated one.</summary>
        public Quat AnkleRotation;
        /// <summary>New knee world position, cm.</summary>
        public Vec3 KneePosition;
        /// <summary>New ankle world position, cm.</summary>
        public Vec3 AnklePosition;
    }

    /// <summary>
    /// Per-frame foot planting for one leg: two-bone IK of hip and knee toward the planted ankle target, the knee
    /// kept on its animated side, the foot's world orientation kept. Allocation-free; usable from an animation job
    /// (convert Unity's float3/quaternion to <see cref="Vec3"/>/<see cref="Quat"/> and back).
    /// </summary>
    public static class FootPlantSolver
    {
        /// <summary>Solves one leg for one frame.</summary>
        /// <param name="pose">The animated leg, world space.</param>
        /// <param name="goal">The planted target and how strongly to apply it.</param>
        /// <param name="settings">Soft limit and knee bias.</param>
        /// <param name="result">The corrected leg; the animated pose when the weight is 0 or the input is degenerate.</param>
        public static void Solve(in LegPose pose, in FootPlantGoal goal, in FootPlantSettings settings, out LegCorrection result)
        {
            if (!(goal.ContactWeight > 0))
            {
                // A free foot, the common case at run time: skip the pole as well as the solve.
                Unchanged(pose, out result);
                return;
            }
            Planted(pose, goal, settings, Distance(pose.HipPosition, pose.KneePosition), Distance(pose.KneePosition, pose.AnklePosition), out result);
        }

        /// <summary>
        /// <see cref="Solve(in LegPose, in FootPlantGoal, in FootPlantSettings, out LegCorrection)"/> with the leg's bone
        /// lengths as the caller has them already, <paramref name="upperLength"/> = |knee - hip| and
        /// <paramref name="lowerLength"/> = |ankle - knee| as <see cref="Vec3.Distance"/> gives them (the player's job
        /// measures the leg for its foot lock): the same bits, two square roots fewer per leg.
        /// </summary>
        internal static void Solve(in LegPose pose, in FootPlantGoal goal, in FootPlantSettings settings, double upperLength, double lowerLength,
            out LegCorrection result)
        {
            if (!(goal.ContactWeight > 0)) { Unchanged(pose, out result); return; }
            Planted(pose, goal, settings, upperLength, lowerLength, out result);
        }

        // The solve proper, inlined into both entries (on Mono a call passes its arguments through memory).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Planted(in LegPose pose, in FootPlantGoal goal, in FootPlantSettings settings, double upper, double lower, out LegCorrection result)
        {
            // The pole is a direction, not the knee point itself: a point that close to the hip-target line would
            // fall on its far side as soon as the target moves a little forward. So it is placed a leg's length out
            // from the knee, across the hip-ankle line, toward where the knee points (biased toward the toes).
            if (!CommonPole(pose, settings.KneeForwardBiasFraction, upper + lower, out double poleX, out double poleY, out double poleZ))
                Pole(pose, settings.KneeForwardBiasFraction, upper + lower, out poleX, out poleY, out poleZ);
            TwoBoneIk.Solve(pose.HipPosition, pose.KneePosition, pose.AnklePosition, pose.HipRotation, pose.KneeRotation, goal.AnkleTarget,
                poleX, poleY, poleZ, 1, goal.ContactWeight, settings.SoftFraction, upper, lower,
                out result.HipRotation, out result.KneeRotation, out result.KneePosition, out result.AnklePosition);
            result.AnkleRotation = pose.AnkleRotation;
        }

        static void Unchanged(in LegPose pose, out LegCorrection result)
        {
            result.HipRotation = pose.HipRotation;
            result.KneeRotation = pose.KneeRotation;
            result.AnkleRotation = pose.AnkleRotation;
            result.KneePosition = pose.KneePosition;
            result.AnklePosition = pose.AnklePosition;
        }

        // The pole on any leg: PoleAcross's offset where it is defined, else the knee itself (a leg folded onto the
        // hip-ankle line, a toe on it). Each operation in its Vec3 member's order (the same bits; Mono's JIT does not
        // inline the members), read in place from the pose: a struct copy is a memory copy on Mono.
        internal static void Pole(in LegPose pose, double kneeForwardBias, double length, out double poleX, out double poleY, out double poleZ)
        {
            double hx = pose.AnklePosition.X - pose.HipPosition.X, hy = pose.AnklePosition.Y - pose.HipPosition.Y, hz = pose.AnklePosition.Z - pose.HipPosition.Z;
            double ux = pose.KneePosition.X - pose.HipPosition.X, uy = pose.KneePosition.Y - pose.HipPosition.Y, uz = pose.KneePosition.Z - pose.HipPosition.Z;
            double axisSq = hx * hx + hy * hy + hz * hz;
            poleX = pose.KneePosition.X; poleY = pose.KneePosition.Y; poleZ = pose.KneePosition.Z;
            if (axisSq > 0)
            {
                double fx = pose.ToePosition.X - pose.AnklePosition.X, fy = pose.ToePosition.Y - pose.AnklePosition.Y, fz = pose.ToePosition.Z - pose.AnklePosition.Z;
                double inverseAxisSq = 1 / axisSq; // one division for both projections
                double kneeT = (ux * hx + uy * hy + uz * hz) * inverseAxisSq, toesT = (fx * hx + fy * hy + fz * hz) * inverseAxisSq;
                double ax = ux - hx * kneeT, ay = uy - hy * kneeT, az = uz - hz * kneeT;  // knee across the hip-ankle line
                double tx = fx - hx * toesT, ty = fy - hy * toesT, tz = fz - hz * toesT;  // toes across it
                double toesLength = Math.Sqrt(tx * tx + ty * ty + tz * tz);
                if (toesLength > 1e-9 * length)
                {
                    double bias = kneeForwardBias * length / toesLength;
                    ax += tx * bias; ay += ty * bias; az += tz * bias;
                }
                double acrossLength = Math.Sqrt(ax * ax + ay * ay + az * az);
                if (acrossLength > 1e-9 * length)
                {
                    double reach = length / acrossLength;
                    poleX += ax * reach; poleY += ay * reach; poleZ += az * reach;
                }
            }
        }

        // Pole's common path (a bent knee or a toe off the hip-ankle line, both offsets defined) as one block with no
        // branch, and whether it holds; Mono keeps the doubles of a method that branches in memory.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static bool CommonPole(in LegPose pose, double kneeForwardBias, double length, out double poleX, out double poleY, out double poleZ)
        {
            double hx = pose.AnklePosition.X - pose.HipPosition.X, hy = pose.AnklePosition.Y - pose.HipPosition.Y, hz = pose.AnklePosition.Z - pose.HipPosition.Z;
            double ux = pose.KneePosition.X - pose.HipPosition.X, uy = pose.KneePosition.Y - pose.HipPosition.Y, uz = pose.KneePosition.Z - pose.HipPosition.Z;
            double axisSq = hx * hx + hy * hy + hz * hz;
            double fx = pose.ToePosition.X - pose.AnklePosition.X, fy = pose.ToePosition.Y - pose.AnklePosition.Y, fz = pose.ToePosition.Z - pose.AnklePosition.Z;
            double inverseAxisSq = 1 / axisSq;
            double kneeT = (ux * hx + uy * hy + uz * hz) * inverseAxisSq, toesT = (fx * hx + fy * hy + fz * hz) * inverseAxisSq;
            double tx = fx - hx * toesT, ty = fy - hy * toesT, tz = fz - hz * toesT;
            double toesLength = Math.Sqrt(tx * tx + ty * ty + tz * tz);
            double bias = kneeForwardBias * length / toesLength;
            double ax = ux - hx * kneeT + tx * bias, ay = uy - hy * kneeT + ty * bias, az = uz - hz * kneeT + tz * bias;
            double acrossLength = Math.Sqrt(ax * ax + ay * ay + az * az);
            double reach = length / acrossLength;
            poleX = pose.KneePosition.X + ax * reach; poleY = pose.KneePosition.Y + ay * reach; poleZ = pose.KneePosition.Z + az * reach;
            return (axisSq > 0) & (toesLength > 1e-9 * length) & (acrossLength > 1e-9 * length);
        }

        // |b - a| as Vec3.Distance has it (the same bits), on the fields in place.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static double Distance(in Vec3 a, in Vec3 b)
        {
            double x = b.X - a.X, y = b.Y - a.Y, z = b.Z - a.Z;
            return Math.Sqrt(x * x + y * y + z * z);
        }

        /// <summary>A joint's local rotation from its parent's and its own world rotations.</summary>
        public static Quat ToLocal(Quat parentWorld, Quat world) => parentWorld.Conjugate() * world;
    }
}

using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// A humanoid foot as the style job plants it: read in the neutral pose before the style changes the stream, then
    /// locked on the styled foot goal, whose position and rotation the job hands to Unity's own IK
    /// (AnimationHumanStream.SolveIK). The job only copies Unity's values in and out (its HumanFoot); the arithmetic is
    /// here, so the benchmarks and tests run what the job runs.
    /// </summary>
    /// <remarks>
    /// Every frame, both feet, on Mono in the editor and in Mono players: the rotations are written out on doubles in
    /// <see cref="Quat"/>'s member order (the same bits as <c>rotation.Conjugate().Rotate(v)</c> and
    /// <c>rotation.Rotate(v)</c>), which Mono's JIT otherwise runs as calls with struct copies and returns.
    /// </remarks>
    internal struct HumanoidFoot
    {
        /// <summary>The neutral foot goal's world position.</summary>
        public Vec3 Ankle;
        /// <summary>The neutral toe's world position (the ankle where the rig has no toe).</summary>
        public Vec3 Toe;
        /// <summary>Toe minus foot goal, in the foot goal's frame: the styled foot carries it rigidly.</summary>
        public Vec3 ToeInFoot;
        /// <summary>Hip to knee to ankle, world units (the foot plant's distances are fractions of it).</summary>
        public double LegLength;

        /// <summary>
        /// The neutral foot from its goal (<paramref name="goal"/>, <paramref name="goalRotation"/>), its toe bone and
        /// its leg's hip, knee and ankle bones, all world space.
        /// </summary>
        public static HumanoidFoot Neutral(in Vec3 goal, in Quat goalRotation, in Vec3 toe, in Vec3 hip, in Vec3 knee, in Vec3 ankle)
        {
            double vx = toe.X - goal.X, vy = toe.Y - goal.Y, vz = toe.Z - goal.Z;
            // goalRotation.Conjugate().Rotate(v): the conjugate's vector part is the rotation's negated.
            double w = goalRotation.W, x = -goalRotation.X, y = -goalRotation.Y, z = -goalRotation.Z;
            double tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
            double ux = hip.X - knee.X, uy = hip.Y - knee.Y, uz = hip.Z - knee.Z;
            double lx = knee.X - ankle.X, ly = knee.Y - ankle.Y, lz = knee.Z - ankle.Z;
            HumanoidFoot foot;
            foot.Ankle = goal;
            foot.Toe = toe;
            foot.ToeInFoot = new Vec3(vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx));
            // Vec3.Distance(hip, knee) + Vec3.Distance(knee, ankle)
            foot.LegLength = Math.Sqrt(ux * ux + uy * uy + uz * uz) + Math.Sqrt(lx * lx + ly * ly + lz * lz);
            return foot;
        }

        /// <summary>The neutral foot from its goal alone (no bone Transforms): no toe pivot, the leg as the caller measures it.</summary>
        public static HumanoidFoot FromGoal(in Vec3 goal, double legLength)
        {
            HumanoidFoot foot;
            foot.Ankle = goal;
            foot.Toe = goal;
            foot.ToeInFoot = default;
            foot.LegLength = legLength;
            return foot;
        }

        /// <summary>
        /// One foot's plant on the styled goal (<paramref name="styled"/>, <paramref name="styledRotation"/>): the toe
        /// carried with the goal, <see cref="FootLock.Step"/> against the neutral, and the goal rotation turned by the
        /// plant's yaw about the vertical (heel held while the toe carries), which Unity's IK would otherwise take from the clip.
        /// </summary>
        public static FootPlantGoal Plant(ref FootLockState state, in FootLockState otherFoot, double contactWeight, in HumanoidFoot neutral,
            in Vec3 styled, in Quat styledRotation, double dt, double ikWeight, out Quat goalRotation)
        {
            // styled + styledRotation.Rotate(neutral.ToeInFoot)
            double vx = neutral.ToeInFoot.X, vy = neutral.ToeInFoot.Y, vz = neutral.ToeInFoot.Z;
            double w = styledRotation.W, x = styledRotation.X, y = styledRotation.Y, z = styledRotation.Z;
            double tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
            var styledToe = new Vec3(styled.X + (vx + w * tx + (y * tz - z * ty)), styled.Y + (vy + w * ty + (z * tx - x * tz)),
                styled.Z + (vz + w * tz + (x * ty - y * tx)));
            FootPlantGoal plant = FootLock.Step(ref state, otherFoot, contactWeight, neutral.Ankle, neutral.Toe, styled, styledToe,
                neutral.LegLength, dt, ikWeight, out double yaw);
            goalRotation = yaw != 0 ? Quat.TurnedAboutVertical(yaw, styledRotation) : styledRotation;
            return plant;
        }
    }
}

#nullable enable
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Feet
{
    /// <summary>
    /// The foot plant on BVH channels, one frame after another in play order: the one frame step of the whole-clip
    /// <see cref="FootPlantCorrection"/> and of <c>apply --runtime</c> (<c>RuntimeFootPlant</c>), stepping the player's
    /// <see cref="FootLock"/> and <see cref="RootSkateCorrection"/> as the Unity job does. Per frame the root first takes
    /// what the locked feet's skate asked so far, then each leg is locked and solved by two-bone IK, then the locked
    /// feet's skate is measured for the next frame.
    /// </summary>
    internal sealed class BvhFootPlant
    {
        readonly LegRig m_Legs;
        readonly FootLockState[] m_Feet;
        readonly FootPlantSettings m_Settings;
        readonly int m_Root;
        readonly double m_RootWeight;
        readonly double m_RootDecaySeconds;
        RootSkateState m_RootSkate;

        /// <param name="legs">The clip's legs (two: each foot's floor is shared with the other's).</param>
        /// <param name="settings">The IK's soft limit and knee bias.</param>
        /// <param name="root">The joint whose position channels take the root skate removal, or -1 for none.</param>
        /// <param name="rootWeight">The removal's share 0..1 (times the frame's IK weight).</param>
        /// <param name="rootDecaySeconds">Above 0, the root's offset relaxes toward the uncorrected path with this time constant.</param>
        public BvhFootPlant(LegRig legs, in FootPlantSettings settings, int root, double rootWeight, double rootDecaySeconds)
        {
            m_Legs = legs;
            m_Feet = new FootLockState[legs.Count];
            m_Settings = settings;
            m_Root = root;
            m_RootWeight = rootWeight;
            m_RootDecaySeconds = rootDecaySeconds;
        }

        /// <summary>
        /// Plants frame <paramref name="f"/>: writes the root's position and the legs' rotation channels into
        /// <paramref name="values"/>. <paramref name="positions"/> and <paramref name="rotations"/> hold the frame's world
        /// pose as played (before the plant); the root's shift moves them with it.
        /// </summary>
        /// <param name="values">The clip's channel values, frame-major; frame <paramref name="f"/>'s root and leg channels are rewritten.</param>
        /// <param name="clip">The clip the values belong to (its skeleton and channel layout).</param>
        /// <param name="f">The frame.</param>
        /// <param name="positions">The frame's world joint positions.</param>
        /// <param name="rotations">The frame's world joint rotations.</param>
        /// <param name="contactWeight">Per leg, the neutral's contact weight now, 0..1.</param>
        /// <param name="neutralAnkleHeight">Per leg, the neutral's ankle height now (the plant learns its floors from it).</param>
        /// <param name="neutralToeHeight">Per leg, the neutral's toe height now (the ankle's where the rig has no toe).</param>
        /// <param name="dt">Seconds since the previous frame (0 on the first).</param>
        /// <param name="ikWeight">The IK's overall weight 0..1 now.</param>
        public void Step(double[] values, MotionClip clip, int f, Vec3[] positions, Quat[] rotations,
            double[] contactWeight, double[] neutralAnkleHeight, double[] neutralToeHeight, double dt, double ikWeight)
        {
            if (m_Root >= 0)
            {
                RootSkateCorrection.Take(ref m_RootSkate, dt, m_RootDecaySeconds);
                RootSkateCorrection.ShiftRoot(values, clip.Skeleton, f, m_Root, RootSkateCorrection.Offset(m_RootSkate), positions, rotations);
            }
            double legLength = m_Legs.MeanLengthCm;
            for (int leg = 0; leg < m_Legs.Count; leg++)
            {
                LegJoints j = m_Legs[leg];
                Vec3 ankle = positions[j.Ankle], toe = j.HasToe ? positions[j.Toe] : ankle;
                // FootLock reads the neutral's points only for their heights (its floors).
                FootPlantGoal goal = FootLock.Step(ref m_Feet[leg], m_Feet[1 - leg], contactWeight[leg],
                    new Vec3(ankle.X, neutralAnkleHeight[leg], ankle.Z), new Vec3(toe.X, neutralToeHeight[leg], toe.Z),
                    ankle, toe, legLength, dt, ikWeight, out double yaw);
                // Every frame is decoded (a free foot's solve is its animation), so the channels come out unwrapped
                // throughout and a foot's weight reaching 0 on one frame and not another changes nothing discretely.
                FootPlantCorrection.SolveLegFrame(values, clip, f, j, goal, m_Settings, positions, rotations, yaw);
            }
            if (m_Root >= 0) RootSkateCorrection.Measure(ref m_RootSkate, m_Feet[0], m_Feet[1], m_RootWeight * ikWeight);
        }
    }
}

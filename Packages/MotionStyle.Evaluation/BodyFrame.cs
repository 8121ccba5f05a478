using System;
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Evaluation
{
    /// <summary>
    /// Joint positions in a per-frame body frame: origin at the hips, lateral axis from the left to the right upper-leg
    /// joint projected onto the floor, Y up, and the third axis their cross product. Positions in this frame say how
    /// the body is held and moves, not where the take walked or which way it faced: translating a clip or rotating it
    /// about the vertical leaves them unchanged.
    /// </summary>
    /// <remarks>
    /// The hips are the nearest common ancestor of the two upper-leg joints (Hips in the Bandai clips); the joints
    /// measured are the hips and every joint below them, never a world-fixed root above (joint_Root), whose position
    /// only says where the take walked. The hips' own offset in their frame is 0 by construction.
    /// </remarks>
    public sealed class BodyFrame
    {
        BodyFrame(Skeleton skeleton, int hips, int leftHip, int rightHip, int[] joints)
        {
            Skeleton = skeleton; Hips = hips; LeftHip = leftHip; RightHip = rightHip; Joints = joints;
            var names = new string[joints.Length];
            for (int i = 0; i < names.Length; i++) names[i] = skeleton.Joints[joints[i]].Name;
            JointNames = names;
        }

        /// <summary>The skeleton.</summary>
        public Skeleton Skeleton { get; }
        /// <summary>Index of the hips joint: the nearest common ancestor of the upper legs.</summary>
        public int Hips { get; }
        /// <summary>Index of the left upper-leg joint.</summary>
        public int LeftHip { get; }
        /// <summary>Index of the right upper-leg joint.</summary>
        public int RightHip { get; }
        /// <summary>The joints measured, skeleton indices in order: the hips first, then every joint below them.</summary>
        public int[] Joints { get; }
        /// <summary>Names of <see cref="Joints"/>.</summary>
        public string[] JointNames { get; }

        /// <summary>The body frame of a biped skeleton (legs found by <see cref="LegDetection"/>).</summary>
        /// <exception cref="ArgumentException">The legs cannot be found.</exception>
        public static BodyFrame For(Skeleton skeleton) => For(skeleton, LegDetection.Detect(skeleton));

        /// <summary>The body frame of <paramref name="skeleton"/> with the given legs.</summary>
        /// <exception cref="ArgumentException">The upper legs have no common ancestor.</exception>
        public static BodyFrame For(Skeleton skeleton, LegRig legs)
        {
            if (skeleton == null) throw new ArgumentNullException(nameof(skeleton));
            if (legs == null) throw new ArgumentNullException(nameof(legs));
            int left = legs.Left.Hip, right = legs.Right.Hip;
            var ancestorsOfLeft = new HashSet<int>();
            for (int j = skeleton.Joints[left].Parent; j >= 0; j = skeleton.Joints[j].Parent) ancestorsOfLeft.Add(j);
            int hips = -1;
            for (int j = skeleton.Joints[right].Parent; j >= 0; j = skeleton.Joints[j].Parent)
                if (ancestorsOfLeft.Contains(j)) { hips = j; break; }
            if (hips < 0)
                throw new ArgumentException($"The upper legs '{skeleton.Joints[left].Name}' and '{skeleton.Joints[right].Name}' have no common ancestor.", nameof(legs));
            var joints = new List<int> { hips };
            // Parents precede children, so one pass in index order finds the whole subtree.
            var below = new bool[skeleton.JointCount];
            below[hips] = true;
            for (int j = hips + 1; j < skeleton.JointCount; j++)
            {
                int p = skeleton.Joints[j].Parent;
                if (p >= 0 && below[p]) { below[j] = true; joints.Add(j); }
            }
            return new BodyFrame(skeleton, hips, left, right, joints.ToArray());
        }

        /// <summary>
        /// Positions of <see cref="Joints"/> in the body frame of every frame of <paramref name="clip"/>, frame-major:
        /// <c>[frame * Joints.Length + i]</c>, cm. Components: X along the lateral axis (left to right hip), Y up, Z
        /// the lateral axis crossed with up.
        /// </summary>
        public Vec3[] Positions(MotionClip clip) => Positions(ForwardKinematics.WorldPositions(clip), clip.FrameCount);

        /// <summary>Body-frame positions from world positions (frame-major, every joint of the skeleton per frame).</summary>
        /// <exception cref="ArgumentException">The array does not hold <paramref name="frames"/> frames of this skeleton.</exception>
        public Vec3[] Positions(Vec3[] world, int frames)
        {
            if (world == null) throw new ArgumentNullException(nameof(world));
            int all = Skeleton.JointCount, n = Joints.Length;
            if (world.Length != frames * all)
                throw new ArgumentException($"Expected {frames} x {all} world positions, got {world.Length}.", nameof(world));
            var result = new Vec3[frames * n];
            Vec3 lastLateral = Vec3.UnitX;
            for (int f = 0; f < frames; f++)
            {
                int b = f * all;
                Vec3 origin = world[b + Hips];
                Vec3 across = world[b + RightHip] - world[b + LeftHip];
                Vec3 lateral = new Vec3(across.X, 0, across.Z);
                // A body lying on its side has no horizontal hip axis: keep the last one.
                lateral = lateral.Length > 1e-9 ? lateral.Normalized() : lastLateral;
                lastLateral = lateral;
                Vec3 third = Vec3.Cross(lateral, Vec3.Up);
                for (int i = 0; i < n; i++)
                {
                    Vec3 d = world[b + Joints[i]] - origin;
                    result[f * n + i] = new Vec3(Vec3.Dot(d, lateral), d.Y, Vec3.Dot(d, third));
                }
            }
            return result;
        }
    }
}

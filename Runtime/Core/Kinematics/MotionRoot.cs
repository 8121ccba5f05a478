using System;
using System.Collections.Generic;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// Finds the joint that carries a clip's travel, and puts the travel of clips analysed together on one joint.
    /// </summary>
    /// <remarks>
    /// Clips of one skeleton need not carry their travel on the same joint: the Bandai neutral run keeps its travel on
    /// <c>joint_Root</c> with <c>Hips</c> in place, the styled runs keep <c>joint_Root</c> at zero and travel on <c>Hips</c>.
    /// A DOF must mean the same thing in every clip, so the travel is taken from wherever each clip carries it and
    /// composed onto the deepest of those joints (<see cref="ForClips"/>, <see cref="CarriedBy"/>).
    /// </remarks>
    public static class MotionRoot
    {
        /// <summary>Position changes below this (cm) over the whole clip count as constant channels.</summary>
        public const double ConstantToleranceCm = 1e-6;

        /// <summary>
        /// The first joint, in hierarchy order, with a position channel that actually varies over the clip: Hips in
        /// the Bandai clips, whose joint_Root has position channels that stay at zero. -1 when no position varies.
        /// </summary>
        public static int Find(MotionClip clip)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            Skeleton skeleton = clip.Skeleton;
            for (int j = 0; j < skeleton.JointCount; j++)
                for (int axis = 0; axis < 3; axis++)
                {
                    int channel = skeleton.PositionChannel(j, axis);
                    if (channel >= 0 && Varies(clip, channel)) return j;
                }
            return -1;
        }

        /// <summary>
        /// The one motion root of clips analysed together: the deepest of the clips' own travel joints (<see cref="Find"/>)
        /// when every other clip's lies above it on a chain it can be composed from (<see cref="CanCarry"/>); otherwise
        /// the first travel joint in hierarchy order. Joint 0 when no clip travels.
        /// </summary>
        internal static int ForClips(IReadOnlyList<MotionClip> clips)
        {
            Skeleton skeleton = clips[0].Skeleton;
            int first = int.MaxValue, deepest = -1, depthOfDeepest = -1;
            var found = new int[clips.Count];
            for (int i = 0; i < clips.Count; i++)
            {
                int root = found[i] = Find(clips[i]);
                if (root < 0) continue;
                first = Math.Min(first, root);
                int depth = Depth(skeleton, root);
                if (depth > depthOfDeepest) { deepest = root; depthOfDeepest = depth; }
            }
            if (deepest < 0) return 0;
            foreach (int root in found)
                if (root >= 0 && root != deepest && !(IsAncestor(skeleton, root, deepest) && CanCarry(skeleton, deepest)))
                    return first;
            return deepest;
        }

        /// <summary>
        /// True when <paramref name="root"/> can take its ancestors' motion: it has all three position channels and three
        /// distinct rotation axes (or no ancestor rotates), and each ancestor has it as its only descendant branch and
        /// no fixed offset beside its position channels, so leaving the ancestors at rest moves nothing else.
        /// </summary>
        internal static bool CanCarry(Skeleton skeleton, int root)
        {
            for (int axis = 0; axis < 3; axis++)
                if (skeleton.PositionChannel(root, axis) < 0) return false;
            ReadOnlySpan<int> axes = skeleton.RotationAxes(root);
            bool threeAxes = axes.Length == 3 && axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2];
            for (int a = skeleton.Joints[root].Parent; a >= 0; a = skeleton.Joints[a].Parent)
            {
                if (!threeAxes && skeleton.RotationChannels(a).Length > 0) return false;
                for (int j = 0; j < skeleton.JointCount; j++)
                    if (skeleton.Joints[j].Parent == a && j != root && !IsAncestor(skeleton, j, root)) return false;
                Vec3 offset = skeleton.Joints[a].Offset;
                if ((skeleton.PositionChannel(a, 0) < 0 && offset.X != 0) || (skeleton.PositionChannel(a, 1) < 0 && offset.Y != 0)
                    || (skeleton.PositionChannel(a, 2) < 0 && offset.Z != 0)) return false;
            }
            return true;
        }

        /// <summary>
        /// <paramref name="clip"/> with the motion of <paramref name="root"/>'s ancestors composed into
        /// <paramref name="root"/>'s channels and the ancestors left at rest (zero translation and rotation), so the world
        /// pose is unchanged and <paramref name="root"/> carries the travel. The clip itself (not a copy) when its
        /// ancestors are already at rest in every frame, or when <paramref name="root"/> cannot carry them.
        /// </summary>
        internal static MotionClip CarriedBy(MotionClip clip, int root)
        {
            Skeleton skeleton = clip.Skeleton;
            if (root < 0 || root >= skeleton.JointCount || AncestorsAtRest(clip, root) || !CanCarry(skeleton, root)) return clip;
            var values = (double[])clip.Values.Clone();
            var result = new MotionClip(clip.Name, skeleton, clip.FrameRate, clip.FrameCount, values);
            ReadOnlySpan<int> rootRotation = skeleton.RotationChannels(root);
            Span<double> previous = stackalloc double[3];
            Span<double> angles = stackalloc double[3];
            for (int f = 0; f < clip.FrameCount; f++)
            {
                ReadOnlySpan<double> source = clip.Frame(f);
                Span<double> frame = result.Frame(f);
                Vec3 position = Vec3.Zero;
                Quat rotation = Quat.Identity;
                bool rotates = false;
                for (int a = Top(skeleton, root); a != root; a = ChildTowards(skeleton, a, root))
                {
                    position = position + rotation.Rotate(ForwardKinematics.LocalTranslation(skeleton, source, a));
                    foreach (int c in skeleton.RotationChannels(a)) rotates |= source[c] != 0;
                    rotation = rotation * ForwardKinematics.LocalRotation(skeleton, source, a);
                    Joint joint = skeleton.Joints[a];
                    for (int c = 0; c < joint.Channels.Length; c++) frame[joint.FirstChannel + c] = 0;
                }
                position = position + rotation.Rotate(ForwardKinematics.LocalTranslation(skeleton, source, root));
                frame[skeleton.PositionChannel(root, 0)] = position.X;
                frame[skeleton.PositionChannel(root, 1)] = position.Y;
                frame[skeleton.PositionChannel(root, 2)] = position.Z;
                if (!rotates) continue; // the root's own rotation channels stand, exactly
                for (int i = 0; i < 3; i++) previous[i] = f == 0 ? source[rootRotation[i]] : result[f - 1, rootRotation[i]];
                Euler.FromQuat(rotation * ForwardKinematics.LocalRotation(skeleton, source, root), skeleton.RotationAxes(root), previous, angles);
                for (int i = 0; i < 3; i++) frame[rootRotation[i]] = angles[i];
            }
            return result;
        }

        static bool AncestorsAtRest(MotionClip clip, int root)
        {
            Skeleton skeleton = clip.Skeleton;
            for (int a = skeleton.Joints[root].Parent; a >= 0; a = skeleton.Joints[a].Parent)
            {
                Joint joint = skeleton.Joints[a];
                for (int axis = 0; axis < 3; axis++)
                    if (skeleton.PositionChannel(a, axis) < 0 && (axis == 0 ? joint.Offset.X : axis == 1 ? joint.Offset.Y : joint.Offset.Z) != 0) return false;
                for (int c = joint.FirstChannel; c < joint.FirstChannel + joint.Channels.Length; c++)
                    for (int f = 0; f < clip.FrameCount; f++)
                        if (clip[f, c] != 0) return false;
            }
            return true;
        }

        static int Depth(Skeleton skeleton, int joint)
        {
            int depth = 0;
            for (int p = skeleton.Joints[joint].Parent; p >= 0; p = skeleton.Joints[p].Parent) depth++;
            return depth;
        }

        static bool IsAncestor(Skeleton skeleton, int ancestor, int joint)
        {
            for (int p = skeleton.Joints[joint].Parent; p >= 0; p = skeleton.Joints[p].Parent)
                if (p == ancestor) return true;
            return false;
        }

        static int Top(Skeleton skeleton, int joint)
        {
            while (skeleton.Joints[joint].Parent >= 0) joint = skeleton.Joints[joint].Parent;
            return joint;
        }

        static int ChildTowards(Skeleton skeleton, int ancestor, int joint)
        {
            while (skeleton.Joints[joint].Parent != ancestor) joint = skeleton.Joints[joint].Parent;
            return joint;
        }

        static bool Varies(MotionClip clip, int channel)
        {
            double min = double.PositiveInfinity, max = double.NegativeInfinity;
            for (int f = 0; f < clip.FrameCount; f++)
            {
                double v = clip[f, channel];
                if (v < min) min = v;
                if (v > max) max = v;
            }
            return max - min > ConstantToleranceCm;
        }
    }
}

using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// Forward kinematics. Conventions: rotation channels compose in the listed order (intrinsic); a joint's
    /// position channels, where present, replace the matching components of its OFFSET; positions in cm, Y up.
    /// </summary>
    public static class ForwardKinematics
    {
        /// <summary>Local rotation and translation of every joint for one frame.</summary>
        public static void Local(Skeleton skeleton, ReadOnlySpan<double> frame, Span<Quat> localRotations, Span<Vec3> localTranslations)
        {
            for (int j = 0; j < skeleton.JointCount; j++)
            {
                localRotations[j] = LocalRotation(skeleton, frame, j);
                localTranslations[j] = LocalTranslation(skeleton, frame, j);
            }
        }

        /// <summary>Local rotation of joint <paramref name="joint"/>: its rotation channels composed in order.</summary>
        public static Quat LocalRotation(Skeleton skeleton, ReadOnlySpan<double> frame, int joint)
        {
            ReadOnlySpan<int> axes = skeleton.RotationAxes(joint);
            ReadOnlySpan<int> channels = skeleton.RotationChannels(joint);
            Quat q = Quat.Identity;
            for (int i = 0; i < axes.Length; i++)
                q = q * Euler.AxisRotation(axes[i], frame[channels[i]]);
            return q;
        }

        /// <summary>
        /// World rotation of the parent of joint <paramref name="joint"/>: its ancestors' local rotations composed from the
        /// root down (identity for a root joint).
        /// </summary>
        public static Quat ParentWorldRotation(Skeleton skeleton, ReadOnlySpan<double> frame, int joint)
        {
            Quat parent = Quat.Identity;
            for (int p = skeleton.Joints[joint].Parent; p >= 0; p = skeleton.Joints[p].Parent)
                parent = LocalRotation(skeleton, frame, p) * parent;
            return parent;
        }

        /// <summary>
        /// The heading of a world rotation: its twist about world Y (the up axis), as a unit rotation; identity where the
        /// rotation has no such part (it turns the up axis upside down).
        /// </summary>
        public static Quat HeadingTwist(Quat world)
        {
            double norm = Math.Sqrt(world.W * world.W + world.Y * world.Y);
            return norm < 1e-9 ? Quat.Identity : new Quat(world.W / norm, 0, world.Y / norm, 0);
        }

        /// <summary>Local translation of joint <paramref name="joint"/>: OFFSET, with position channels replacing components.</summary>
        public static Vec3 LocalTranslation(Skeleton skeleton, ReadOnlySpan<double> frame, int joint)
        {
            Vec3 offset = skeleton.Joints[joint].Offset;
            int cx = skeleton.PositionChannel(joint, 0), cy = skeleton.PositionChannel(joint, 1), cz = skeleton.PositionChannel(joint, 2);
            return new Vec3(cx >= 0 ? frame[cx] : offset.X, cy >= 0 ? frame[cy] : offset.Y, cz >= 0 ? frame[cz] : offset.Z);
        }

        /// <summary>World position and rotation of every joint for one frame.</summary>
        public static void World(Skeleton skeleton, ReadOnlySpan<double> frame, Span<Vec3> worldPositions, Span<Quat> worldRotations)
        {
            for (int j = 0; j < skeleton.JointCount; j++)
            {
                Quat local = LocalRotation(skeleton, frame, j);
                Vec3 translation = LocalTranslation(skeleton, frame, j);
                int parent = skeleton.Joints[j].Parent;
                if (parent < 0)
                {
                    worldPositions[j] = translation;
                    worldRotations[j] = local;
                }
                else
                {
                    worldPositions[j] = worldPositions[parent] + worldRotations[parent].Rotate(translation);
                    worldRotations[j] = worldRotations[parent] * local;
                }
            }
        }

        /// <summary>World joint positions of every frame, frame-major: <c>[frame * JointCount + joint]</c>, cm.</summary>
        public static Vec3[] WorldPositions(MotionClip clip)
        {
            int joints = clip.Skeleton.JointCount;
            var positions = new Vec3[clip.FrameCount * joints];
            var rotations = new Quat[joints];
            for (int f = 0; f < clip.FrameCount; f++)
                World(clip.Skeleton, clip.Frame(f), new Span<Vec3>(positions, f * joints, joints), rotations);
            return positions;
        }

        /// <summary>World position of an End Site below <paramref name="joint"/>, given that joint's world transform.</summary>
        public static Vec3 EndSitePosition(Skeleton skeleton, int joint, Vec3 jointPosition, Quat jointRotation) =>
            jointPosition + jointRotation.Rotate(skeleton.Joints[joint].EndSite ?? Vec3.Zero);
    }
}

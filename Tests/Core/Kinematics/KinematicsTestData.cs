#nullable enable
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>Shipped clips and hand-built skeletons shared by the kinematics tests.</summary>
    internal static class KinematicsTestData
    {
        public const string Neutral = "dataset-2_walk_normal_001.bvh";

        public static readonly string[] ShippedClips =
        {
            "dataset-2_walk_normal_001.bvh", "dataset-2_walk_normal_002.bvh", "dataset-2_walk_normal_003.bvh",
            "dataset-2_walk_elderly_001.bvh", "dataset-2_walk_active_001.bvh", "dataset-2_walk_feminine_001.bvh",
            "dataset-2_walk_masculine_001.bvh",
        };

        static readonly Dictionary<string, MotionClip> Cache = new Dictionary<string, MotionClip>();

        /// <summary>A shipped clip, read once per test run (tests copy before changing it).</summary>
        public static MotionClip Clip(string fileName)
        {
            lock (Cache)
            {
                if (!Cache.TryGetValue(fileName, out MotionClip? clip))
                    Cache[fileName] = clip = BvhReader.ReadFile(TestData.SampleClip(fileName));
                return clip;
            }
        }

        static readonly ChannelKind[] Rotations = { ChannelKind.Zrotation, ChannelKind.Xrotation, ChannelKind.Yrotation };
        static readonly ChannelKind[] RootChannels =
        {
            ChannelKind.Xposition, ChannelKind.Yposition, ChannelKind.Zposition,
            ChannelKind.Zrotation, ChannelKind.Xrotation, ChannelKind.Yrotation,
        };

        /// <summary>
        /// A pelvis with two legs named by <paramref name="names"/> (left hip, knee, ankle, toe, then the right
        /// ones; a null toe is left out), plus optional <paramref name="leftExtra"/> and <paramref name="rightExtra"/> joints (e.g. CMU's hip
        /// offset joint) between pelvis and hip. Thigh 40 cm, shin 42 cm, foot 15 cm, legs 10 cm apart.
        /// </summary>
        public static Skeleton Biped(string pelvis, string?[] names, string? leftExtra = null, string? rightExtra = null)
        {
            var joints = new List<Joint> { new Joint(pelvis, -1, new Vec3(0, 90, 0), RootChannels) };
            AddLeg(joints, names, 0, -1, leftExtra);
            AddLeg(joints, names, 4, +1, rightExtra);
            return new Skeleton(joints);
        }

        static void AddLeg(List<Joint> joints, string?[] names, int first, int side, string? extra)
        {
            int parent = 0;
            if (extra != null)
            {
                joints.Add(new Joint(extra, parent, new Vec3(side * 2, -2, 0), Rotations));
                parent = joints.Count - 1;
            }
            joints.Add(new Joint(names[first]!, parent, new Vec3(side * (extra != null ? 3 : 5), -3, 0), Rotations));
            joints.Add(new Joint(names[first + 1]!, joints.Count - 1, new Vec3(0, -40, 0), Rotations));
            joints.Add(new Joint(names[first + 2]!, joints.Count - 1, new Vec3(0, -42, 0), Rotations,
                names[first + 3] == null ? new Vec3(0, -5, 14) : (Vec3?)null));
            if (names[first + 3] != null)
                joints.Add(new Joint(names[first + 3]!, joints.Count - 1, new Vec3(0, -5, 14), Rotations, new Vec3(0, 0, 4)));
        }
    }
}

using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

using MotionStyle.Core.Tests;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>Shipped clips and exact edits of them for the evaluation tests.</summary>
    public static class EvaluationTestClips
    {
        static readonly Lazy<MotionClip> _normal1 = new Lazy<MotionClip>(() => Load("normal_001"));
        static readonly Lazy<MotionClip> _normal2 = new Lazy<MotionClip>(() => Load("normal_002"));

        /// <summary>dataset-2_walk_normal_001 (273 frames, 30 fps).</summary>
        public static MotionClip Normal1 => _normal1.Value;
        /// <summary>dataset-2_walk_normal_002.</summary>
        public static MotionClip Normal2 => _normal2.Value;

        /// <summary>A shipped clip by its style and take, e.g. "elderly_001".</summary>
        public static MotionClip Load(string styleAndTake) =>
            BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{styleAndTake}.bvh"));

        /// <summary>A copy with its values changed by <paramref name="edit"/>(frame, values of that frame).</summary>
        public static MotionClip Edited(MotionClip clip, string name, Action<int, double[]> edit)
        {
            var values = (double[])clip.Values.Clone();
            int c = clip.ChannelCount;
            var frame = new double[c];
            for (int f = 0; f < clip.FrameCount; f++)
            {
                Array.Copy(values, f * c, frame, 0, c);
                edit(f, frame);
                Array.Copy(frame, 0, values, f * c, c);
            }
            return new MotionClip(name, clip.Skeleton, clip.FrameRate, clip.FrameCount, values);
        }

        /// <summary>
        /// The clip turned by <paramref name="degrees"/> about the vertical through the world origin and moved by
        /// <paramref name="offset"/>, by editing the motion root (Hips), whose parent joint_Root is the identity in the Bandai clips.
        /// </summary>
        public static MotionClip TurnedAndMoved(MotionClip clip, double degrees, Vec3 offset)
        {
            Skeleton s = clip.Skeleton;
            int hips = s.IndexOf("Hips");
            Quat turn = Quat.FromAxisAngle(Vec3.Up, degrees * Math.PI / 180);
            ReadOnlySpan<int> rc = s.RotationChannels(hips);
            int[] channels = rc.ToArray();
            int[] axes = s.RotationAxes(hips).ToArray();
            int px = s.PositionChannel(hips, 0), py = s.PositionChannel(hips, 1), pz = s.PositionChannel(hips, 2);
            return Edited(clip, clip.Name + "_turned", (f, v) =>
            {
                var angles = new double[3];
                for (int i = 0; i < 3; i++) angles[i] = v[channels[i]];
                Quat q = turn * Euler.ToQuat(axes, angles);
                var result = new double[3];
                Euler.FromQuat(q, axes, angles, result);
                for (int i = 0; i < 3; i++) v[channels[i]] = result[i];
                Vec3 p = turn.Rotate(new Vec3(v[px], v[py], v[pz])) + offset;
                v[px] = p.X; v[py] = p.Y; v[pz] = p.Z;
            });
        }
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.AssetWriting
{
    /// <summary>
    /// A BVH clip as Unity transform curves: what the editor's BVH importer writes. BVH is right-handed (Y up, the
    /// character's left on +X when it faces +Z), centimetres; Unity is left-handed (Y up, +X right, +Z forward),
    /// metres. The conversion mirrors X: a position (x, y, z) becomes (-x, y, z) * <see cref="Scale"/>, and a rotation
    /// quaternion (w, x, y, z) becomes (w, x, -y, -z) (the mirror M R M of the rotation; it respects composition, so
    /// forward kinematics on the converted local transforms gives the BVH world positions mirrored in X).
    /// </summary>
    /// <remarks>
    /// Each joint is one transform below the importer's root object; its rest <c>localPosition</c> is the converted
    /// OFFSET and its rest rotation the identity (BVH's rest pose). Joints with rotation channels get rotation keys
    /// (quaternion signs made continuous from frame to frame, the first frame in the identity's hemisphere); joints
    /// whose local translation departs from their OFFSET by more than <see cref="PositionTolerance"/> in some frame
    /// (position channels replace the OFFSET, so a constant channel that differs from it counts too) get position keys. Keys are one per frame at
    /// <c>frame / FrameRate</c> seconds, in double precision.
    /// </remarks>
    public sealed class BvhClipConversion
    {
        /// <summary>The scale from BVH centimetres to Unity metres.</summary>
        public const double DefaultScale = MotionStyle.Core.Playback.FrameMirror.BvhImportScale;

        /// <summary>
        /// A local translation departs from the OFFSET beyond this, BVH units (1e-4 cm = 1 micrometre): exporters write
        /// the constant position channels of inner joints as the OFFSET rounded in the last digits (the Bandai clips
        /// differ by up to 1e-5 cm), which should not cost three constant curves per joint.
        /// </summary>
        public const double PositionTolerance = 1e-4;

        BvhClipConversion(string name, double frameRate, int frameCount, double scale, BvhJointCurves[] joints)
        {
            Name = name;
            FrameRate = frameRate;
            FrameCount = frameCount;
            Scale = scale;
            Joints = joints;
        }

        /// <summary>The clip's name.</summary>
        public string Name { get; }
        /// <summary>Frames per second (the file's).</summary>
        public double FrameRate { get; }
        /// <summary>Number of frames (keys per curve).</summary>
        public int FrameCount { get; }
        /// <summary>BVH units to Unity units.</summary>
        public double Scale { get; }
        /// <summary>One entry per BVH joint, parents first (the skeleton's order).</summary>
        public IReadOnlyList<BvhJointCurves> Joints { get; }
        /// <summary>Duration, seconds: the time of the last key.</summary>
        public double DurationSeconds => FrameCount > 1 ? (FrameCount - 1) / FrameRate : 0;
        /// <summary>Curves the clip holds: 3 per joint with positions, 4 per joint with rotations.</summary>
        public int CurveCount
        {
            get
            {
                int n = 0;
                foreach (BvhJointCurves j in Joints) n += (j.HasPositions ? 3 : 0) + (j.HasRotations ? 4 : 0);
                return n;
            }
        }

        /// <summary>Time of key <paramref name="frame"/>, seconds.</summary>
        public double KeyTime(int frame) => frame / FrameRate;

        /// <summary>A BVH position (cm, right-handed) in Unity's frame: (-x, y, z) * <paramref name="scale"/>.</summary>
        public static Vec3 ToUnityPosition(Vec3 bvh, double scale) => new Vec3(-bvh.X * scale, bvh.Y * scale, bvh.Z * scale);

        /// <summary>A BVH rotation (right-handed) in Unity's frame: (w, x, y, z) becomes (w, x, -y, -z).</summary>
        public static Quat ToUnityRotation(Quat bvh) => new Quat(bvh.W, bvh.X, -bvh.Y, -bvh.Z);

        /// <summary>Converts <paramref name="clip"/>.</summary>
        /// <param name="clip">The BVH clip.</param>
        /// <param name="scale">BVH units to Unity units (0.01: centimetres to metres).</param>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="scale"/> is not positive and finite.</exception>
        public static BvhClipConversion Convert(MotionClip clip, double scale = DefaultScale)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (!(scale > 0) || double.IsInfinity(scale)) throw new ArgumentOutOfRangeException(nameof(scale), scale, "The scale must be positive and finite.");
            Skeleton skeleton = clip.Skeleton;
            int frames = clip.FrameCount;
            var joints = new BvhJointCurves[skeleton.JointCount];
            for (int j = 0; j < skeleton.JointCount; j++)
            {
                Joint joint = skeleton.Joints[j];
                string path = joint.Parent < 0 ? joint.Name : joints[joint.Parent].Path + "/" + joint.Name;
                Vec3 rest = ToUnityPosition(joint.Offset, scale);
                double[][]? positions = HasPositionKeys(clip, j) ? PositionKeys(clip, j, scale) : null;
                double[][]? rotations = joint.RotationChannelCount > 0 ? RotationKeys(clip, j) : null;
                joints[j] = new BvhJointCurves(joint.Name, path, joint.Parent, rest, positions, rotations);
            }
            return new BvhClipConversion(clip.Name, clip.FrameRate, frames, scale, joints);
        }

        static bool HasPositionKeys(MotionClip clip, int joint)
        {
            Skeleton s = clip.Skeleton;
            if (s.PositionChannel(joint, 0) < 0 && s.PositionChannel(joint, 1) < 0 && s.PositionChannel(joint, 2) < 0) return false;
            Vec3 offset = s.Joints[joint].Offset;
            for (int f = 0; f < clip.FrameCount; f++)
            {
                Vec3 t = ForwardKinematics.LocalTranslation(s, clip.Frame(f), joint);
                if (Math.Abs(t.X - offset.X) > PositionTolerance || Math.Abs(t.Y - offset.Y) > PositionTolerance ||
                    Math.Abs(t.Z - offset.Z) > PositionTolerance)
                    return true;
            }
            return false;
        }

        static double[][] PositionKeys(MotionClip clip, int joint, double scale)
        {
            int n = clip.FrameCount;
            var keys = new[] { new double[n], new double[n], new double[n] };
            for (int f = 0; f < n; f++)
            {
                Vec3 p = ToUnityPosition(ForwardKinematics.LocalTranslation(clip.Skeleton, clip.Frame(f), joint), scale);
                keys[0][f] = p.X; keys[1][f] = p.Y; keys[2][f] = p.Z;
            }
            return keys;
        }

        static double[][] RotationKeys(MotionClip clip, int joint)
        {
            int n = clip.FrameCount;
            var keys = new[] { new double[n], new double[n], new double[n], new double[n] };
            Quat previous = Quat.Identity;
            for (int f = 0; f < n; f++)
            {
                Quat q = ToUnityRotation(ForwardKinematics.LocalRotation(clip.Skeleton, clip.Frame(f), joint));
                if (Quat.Dot(q, previous) < 0) q = q.Negated();
                keys[0][f] = q.X; keys[1][f] = q.Y; keys[2][f] = q.Z; keys[3][f] = q.W;
                previous = q;
            }
            return keys;
        }
    }
}

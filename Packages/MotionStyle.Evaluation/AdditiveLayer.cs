using System;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;

namespace MotionStyle.Evaluation
{
    /// <summary>
    /// The baseline a designer builds in Unity today: an additive animation layer. The style's per-joint local rotation
    /// deltas against its neutral, <c>delta_j(u) = q_style,j(u) * q_neutral,j(u)^-1</c>, both clips time-normalised
    /// uniformly (u in [0, 1] from first to last frame), are multiplied onto the target: <c>q_out,j(u) = delta_j(u) * q_target,j(u)</c>.
    /// All of it in rotation space (quaternions, slerp between frames), never by subtracting Euler angles.
    /// </summary>
    /// <remarks>
    /// The motion root's rotation is taken without its heading (the twist of its world rotation about Y), because takes
    /// face different ways: its delta is <c>swing_style * swing_neutral^-1</c> and the result is
    /// <c>twist_target * delta * swing_target</c>. Its height gets the additive offset <c>y_style(u) - y_neutral(u)</c>;
    /// its horizontal path stays the target's. The result keeps the target's length and frame rate (a layer does not
    /// retime). Joints without three distinct rotation axes keep the target's channels.
    /// </remarks>
    public static class AdditiveLayer
    {
        /// <summary>The target with the style's additive layer on top, named <c>{target}_additive</c>.</summary>
        /// <exception cref="ArgumentException">The skeletons differ, or a clip has fewer than 2 frames.</exception>
        public static MotionClip Apply(MotionClip style, MotionClip neutral, MotionClip target)
        {
            if (style == null) throw new ArgumentNullException(nameof(style));
            if (neutral == null) throw new ArgumentNullException(nameof(neutral));
            if (target == null) throw new ArgumentNullException(nameof(target));
            Skeleton skeleton = target.Skeleton;
            foreach (MotionClip c in new[] { style, neutral })
                if (!ReferenceEquals(c.Skeleton, skeleton) && !skeleton.IsCompatibleWith(c.Skeleton, out string why))
                    throw new ArgumentException($"Clip '{c.Name}' has another skeleton than '{target.Name}': {why}.", nameof(style));
            foreach (MotionClip c in new[] { style, neutral, target })
                if (c.FrameCount < 2) throw new ArgumentException($"Clip '{c.Name}' has {c.FrameCount} frame(s); at least 2 are needed.", nameof(style));

            int root = DofLayout.Create(new[] { style, neutral, target }, RotationMode.LogMap).MotionRoot;
            int joints = skeleton.JointCount, m = target.FrameCount, channels = skeleton.ChannelCount;
            Quat[] qs = Rotations(style, root), qn = Rotations(neutral, root), qt = Rotations(target, root);
            var values = (double[])target.Values.Clone();
            int heightChannel = skeleton.PositionChannel(root, 1);
            Span<double> previous = stackalloc double[3];
            Span<double> angles = stackalloc double[3];
            for (int i = 0; i < m; i++)
            {
                double u = i / (double)(m - 1);
                ReadOnlySpan<double> frame = target.Frame(i);
                Span<double> outFrame = new Span<double>(values, i * channels, channels);
                for (int j = 0; j < joints; j++)
                {
                    ReadOnlySpan<int> rc = skeleton.RotationChannels(j);
                    if (!HasThreeAxes(skeleton, j)) continue;
                    Quat delta = Sample(qs, style.FrameCount, joints, j, u) * Sample(qn, neutral.FrameCount, joints, j, u).Conjugate();
                    Quat local;
                    if (j == root)
                    {
                        // qt holds the target's swing; rebuild the world rotation with its own heading, then go back to local.
                        Quat parent = ForwardKinematics.ParentWorldRotation(skeleton, frame, j);
                        Quat world = parent * ForwardKinematics.LocalRotation(skeleton, frame, j);
                        Quat twist = ForwardKinematics.HeadingTwist(world);
                        local = (parent.Conjugate() * twist * delta * qt[i * joints + j]).Normalized();
                    }
                    else local = (delta * qt[i * joints + j]).Normalized();
                    for (int a = 0; a < 3; a++) previous[a] = frame[rc[a]];
                    Euler.FromQuat(local, skeleton.RotationAxes(j), previous, angles);
                    for (int a = 0; a < 3; a++) outFrame[rc[a]] = angles[a];
                }
                if (heightChannel >= 0)
                    outFrame[heightChannel] = frame[heightChannel] + SampleChannel(style, heightChannel, u) - SampleChannel(neutral, heightChannel, u);
            }
            return new MotionClip(target.Name + "_additive", skeleton, target.FrameRate, m, values);
        }

        /// <summary>Local rotations per frame, frame-major; the motion root's without heading (its world swing).</summary>
        static Quat[] Rotations(MotionClip clip, int root)
        {
            Skeleton s = clip.Skeleton;
            int joints = s.JointCount;
            var q = new Quat[clip.FrameCount * joints];
            for (int f = 0; f < clip.FrameCount; f++)
            {
                ReadOnlySpan<double> frame = clip.Frame(f);
                for (int j = 0; j < joints; j++)
                {
                    Quat local = ForwardKinematics.LocalRotation(s, frame, j);
                    if (j == root)
                    {
                        Quat world = ForwardKinematics.ParentWorldRotation(s, frame, j) * local;
                        local = ForwardKinematics.HeadingTwist(world).Conjugate() * world;
                    }
                    q[f * joints + j] = local;
                }
            }
            return q;
        }

        static Quat Sample(Quat[] q, int frames, int joints, int joint, double u)
        {
            TableSampling.Locate(u, frames, false, out int k, out int next, out double t);
            return Quat.Slerp(q[k * joints + joint], q[next * joints + joint], t);
        }

        static double SampleChannel(MotionClip clip, int channel, double u)
        {
            TableSampling.Locate(u, clip.FrameCount, false, out int k, out int next, out double t);
            return clip[k, channel] + (clip[next, channel] - clip[k, channel]) * t;
        }

        static bool HasThreeAxes(Skeleton s, int joint)
        {
            ReadOnlySpan<int> a = s.RotationAxes(joint);
            return a.Length == 3 && a[0] != a[1] && a[1] != a[2] && a[0] != a[2];
        }
    }
}

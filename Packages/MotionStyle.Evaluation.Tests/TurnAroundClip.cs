#nullable enable
using System;
using System.IO;
using MotionStyle.Core.Motion;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>
    /// A constructed target that walks forward, then backward, on the shared dataset-1 neutrals: the forward neutral
    /// <c>walk_normal_001</c> as it is (6.5 s along +Z, facing +Z, its path on the hips), then the backward neutral
    /// <c>walk-back_normal_001</c> (one cycle, facing +Z, its path on <c>joint_Root</c>: 120 cm back in 1 s) repeated, its
    /// path moved onto the hips and carried on cycle after cycle at its own speed, so its feet stay planted.
    /// The join is blended: the pose eases from the forward clip's last frame into the loop over
    /// <see cref="PoseBlendFrames"/>, the hips' velocity from the forward walk's to the backward one over
    /// <see cref="VelocityBlendFrames"/> (the body slows, stops and reverses as a person does).
    /// </summary>
    static class TurnAroundClip
    {
        /// <summary>Frames of the pose blend at the join (0.5 s at 30 fps).</summary>
        public const int PoseBlendFrames = 15;
        /// <summary>Frames of the velocity blend at the join (0.67 s at 30 fps).</summary>
        public const int VelocityBlendFrames = 20;
        /// <summary>Backward cycles played: 4 (4 s, 480 cm: less than the forward part's 670, so the whole clip still travels forward).</summary>
        public const int BackwardCycles = 4;

        /// <summary>The backward part's speed, cm/s (the loop's own).</summary>
        public static double BackwardCmPerSecond(string dataset1)
        {
            MotionClip loop = BvhReader.ReadFile(Path.Combine(dataset1, "dataset-1_walk-back_normal_001.bvh"));
            int c = loop.Skeleton.PositionChannel(loop.Skeleton.IndexOf("joint_Root"), 2), period = loop.FrameCount - 1;
            return -(loop[period, c] - loop[0, c]) / period * loop.FrameRate;
        }

        /// <summary>The clip, and the frame where the backward part begins.</summary>
        public static MotionClip Build(string dataset1, out int backwardStart)
        {
            MotionClip forward = BvhReader.ReadFile(Path.Combine(dataset1, "dataset-1_walk_normal_001.bvh"));
            MotionClip loop = BvhReader.ReadFile(Path.Combine(dataset1, "dataset-1_walk-back_normal_001.bvh"));
            Skeleton skeleton = forward.Skeleton;
            if (!skeleton.IsCompatibleWith(loop.Skeleton, out string reason)) throw new InvalidOperationException(reason);
            int hips = skeleton.IndexOf("Hips"), root = skeleton.IndexOf("joint_Root");
            int x = skeleton.PositionChannel(hips, 0), z = skeleton.PositionChannel(hips, 2), rootZ = skeleton.PositionChannel(root, 2);
            var rotation = new bool[forward.ChannelCount];
            for (int j = 0; j < skeleton.JointCount; j++)
                foreach (int c in skeleton.RotationChannels(j)) rotation[c] = true;
            int channels = forward.ChannelCount, period = loop.FrameCount - 1; // the loop's last frame repeats its first
            int backFrames = BackwardCycles * period;
            backwardStart = forward.FrameCount;
            var values = new double[(forward.FrameCount + backFrames) * channels];
            Array.Copy(forward.Values, values, forward.Values.Length);

            double rate = forward.FrameRate;
            int last = forward.FrameCount - 1;
            // The forward walk's speed over its last cycle-length, cm per frame.
            double forwardStep = (forward[last, z] - forward[last - period, z]) / period;
            double backStep = (loop[period, rootZ] - loop[0, rootZ]) / period;
            double hipsZ = forward[last, z];
            for (int k = 0; k < backFrames; k++)
            {
                int src = k % period, at = (backwardStart + k) * channels;
                double s = Smooth((k + 1) / (double)PoseBlendFrames);
                for (int c = 0; c < channels; c++)
                {
                    double difference = loop[src, c] - forward[last, c];
                    // Euler channels of the two takes may sit a turn apart: blend the short way round.
                    if (rotation[c]) difference -= 360 * Math.Round(difference / 360);
                    values[at + c] = forward[last, c] + s * difference;
                }
                // The root joint stays where the forward clip keeps it: the path is the hips'.
                for (int axis = 0; axis < 3; axis++)
                {
                    int c = skeleton.PositionChannel(root, axis);
                    if (c >= 0) values[at + c] = forward[last, c];
                }
                // The hips: the loop's own sway about its first frame, carried along the blended velocity.
                hipsZ += forwardStep + Smooth((k + 1) / (double)VelocityBlendFrames) * (backStep - forwardStep);
                values[at + z] = hipsZ + s * (loop[src, z] - loop[0, z]);
                values[at + x] = forward[last, x] + s * (loop[src, x] - loop[0, x]);
            }
            return new MotionClip("walk_forward_then_backward", skeleton, rate, forward.FrameCount + backFrames, values);
        }

        // Smoothstep on [0, 1]: no jump in value or slope at either end of a blend.
        static double Smooth(double t)
        {
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            return t * t * (3 - 2 * t);
        }
    }
}

#nullable enable
using System;
using System.Globalization;
using System.IO;
using System.Text;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Files
{
    /// <summary>Writes clips as BVH text.</summary>
    public static class BvhWriter
    {
        /// <summary>
        /// Writes <paramref name="clip"/> to <paramref name="path"/> atomically (a temporary file renamed over the target).
        /// </summary>
        /// <param name="clip">The clip.</param>
        /// <param name="path">Destination.</param>
        /// <param name="decimals">Fixed decimals for channel values, or null for the shortest text that reads back to the same double.</param>
        /// <exception cref="MotionFormatException">A value the reader would refuse (past <see cref="BvhReader.MaxMagnitude"/>, not finite): nothing is written.</exception>
        public static void WriteFile(MotionClip clip, string path, int? decimals = null)
        {
            CheckReadable(clip, path);
            AtomicFile.WriteAllText(path, Write(clip, decimals));
        }

        // What we write must read back: the reader's value bound, checked before a byte is written (resampling a clip at
        // the bound can land an unwrapped angle a fraction of a turn past it).
        static void CheckReadable(MotionClip clip, string path)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (!(clip.FrameRate >= MotionClip.MinFrameRate && clip.FrameRate <= MotionClip.MaxFrameRate))
                throw new MotionFormatException(path, 0, $"not written: {NumberText.Format(clip.FrameRate)} Hz is outside the {MotionClip.MinFrameRate}..{MotionClip.MaxFrameRate} Hz the reader takes");
            double[] values = clip.Values;
            int channels = Math.Max(1, clip.ChannelCount);
            for (int i = 0; i < values.Length; i++)
                if (!(Math.Abs(values[i]) <= BvhReader.MaxMagnitude))
                    throw new MotionFormatException(path, 0,
                        $"not written: frame {i / channels}, channel {i % channels} would be {NumberText.Format(values[i])}, past the +-1e20 the reader takes");
        }

        /// <summary>BVH text for <paramref name="clip"/>.</summary>
        public static string Write(MotionClip clip, int? decimals = null)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (decimals.HasValue && (decimals < 0 || decimals > 15))
                throw new ArgumentOutOfRangeException(nameof(decimals), decimals, "Decimals must be 0..15.");
            var sb = new StringBuilder(clip.Values.Length * 10 + 4096);
            sb.Append("HIERARCHY\n");
            Skeleton skeleton = clip.Skeleton;
            for (int j = 0; j < skeleton.JointCount; j++)
                if (skeleton.Joints[j].Parent < 0) WriteJoint(sb, skeleton, j, 0);
            sb.Append("MOTION\n");
            sb.Append("Frames:\t").Append(clip.FrameCount.ToString(CultureInfo.InvariantCulture)).Append('\n');
            sb.Append("Frame Time:\t").Append(Format(1.0 / clip.FrameRate)).Append('\n');
            int channels = clip.ChannelCount;
            for (int f = 0; f < clip.FrameCount; f++)
            {
                int offset = f * channels;
                for (int c = 0; c < channels; c++)
                {
                    if (c > 0) sb.Append(' ');
                    double v = clip.Values[offset + c];
                    if (v == 0) v = 0; // no "-0"
                    if (decimals.HasValue) NumberText.AppendFixed(sb, v, decimals.Value);
                    else NumberText.Append(sb, v);
                }
                sb.Append('\n');
            }
            return sb.ToString();
        }

        static void WriteJoint(StringBuilder sb, Skeleton skeleton, int j, int depth)
        {
            Joint joint = skeleton.Joints[j];
            // The reader would reject or alter such a name, so writing it would make a file that does not read back.
            if (joint.Name.Length == 0 || joint.Name != joint.Name.Trim() || joint.Name.IndexOfAny(BvhReader.UnwritableNameChars) >= 0)
                throw new ArgumentException($"Joint {j} '{ErrorText.Cut(joint.Name)}' cannot be written to BVH: names must be non-empty, without surrounding spaces, braces or control characters.", nameof(skeleton));
            string indent = new string(' ', depth * 2);
            sb.Append(indent).Append(depth == 0 ? "ROOT " : "JOINT ").Append(joint.Name).Append('\n');
            sb.Append(indent).Append("{\n");
            sb.Append(indent).Append("  OFFSET ").Append(FormatVec(joint.Offset)).Append('\n');
            if (joint.Channels.Length > 0 || depth == 0)
            {
                sb.Append(indent).Append("  CHANNELS ").Append(joint.Channels.Length.ToString(CultureInfo.InvariantCulture));
                foreach (ChannelKind c in joint.Channels) sb.Append(' ').Append(c.ToString());
                sb.Append('\n');
            }
            for (int k = j + 1; k < skeleton.JointCount; k++)
                if (skeleton.Joints[k].Parent == j) WriteJoint(sb, skeleton, k, depth + 1);
            if (joint.EndSite.HasValue)
            {
                sb.Append(indent).Append("  End Site\n");
                sb.Append(indent).Append("  {\n");
                sb.Append(indent).Append("    OFFSET ").Append(FormatVec(joint.EndSite.Value)).Append('\n');
                sb.Append(indent).Append("  }\n");
            }
            sb.Append(indent).Append("}\n");
        }

        static string FormatVec(Vec3 v) => Format(v.X) + " " + Format(v.Y) + " " + Format(v.Z);

        /// <summary>The shortest text that reads back to the same double, the same on every runtime (no "-0").</summary>
        static string Format(double v) => NumberText.Format(v == 0 ? 0 : v);
    }
}

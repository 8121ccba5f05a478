#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// Clips of one skeleton written in different length units (a style in metres, its neutrals in centimetres): found
    /// from the bone lengths, which then differ by one factor, and undone by scaling every length of a clip.
    /// </summary>
    internal static class ClipUnits
    {
        /// <summary>
        /// Length ratio from which two clips of the same skeleton count as written in different units. The nearest units
        /// differ by 2.54 (inches and centimetres); two people differ far less (adults' legs within about 15 %, and a
        /// child of four has half an adult's), so a ratio of 2.2 or more is a unit, not a body.
        /// </summary>
        public const double UnitRatio = 2.2;

        /// <summary>How far a bone's ratio may stray from the median for the factor to count as one (proportions differ by less between people).</summary>
        const double ConsistentWithin = 0.25;

        /// <summary>
        /// The factor that brings <paramref name="from"/>'s lengths to <paramref name="to"/>'s (the median ratio of their
        /// bones) when both have the same joints and
        /// channels, their bones differ by one factor (each within 25 % of the median) and that factor is a unit's
        /// (<see cref="UnitRatio"/> or more either way); null otherwise: same units, other skeletons, or other proportions.
        /// </summary>
        public static double? MismatchFactor(Skeleton from, Skeleton to)
        {
            if (from == null) throw new ArgumentNullException(nameof(from));
            if (to == null) throw new ArgumentNullException(nameof(to));
            if (!from.IsCompatibleWith(to, out _)) return null;
            var a = new Vec3[from.JointCount];
            var b = new Vec3[to.JointCount];
            for (int j = 0; j < a.Length; j++) { a[j] = from.Joints[j].Offset; b[j] = to.Joints[j].Offset; }
            return MismatchFactor(a, b);
        }

        /// <summary>
        /// <see cref="MismatchFactor(Skeleton, Skeleton)"/> from the joints' rest offsets of two skeletons already known to
        /// have the same joints (an SF set's recorded skeleton and a target's); null when the counts differ.
        /// </summary>
        public static double? MismatchFactor(IReadOnlyList<Vec3> from, IReadOnlyList<Vec3> to)
        {
            if (from == null) throw new ArgumentNullException(nameof(from));
            if (to == null) throw new ArgumentNullException(nameof(to));
            if (from.Count != to.Count) return null;
            var ratios = new List<double>(from.Count);
            for (int j = 0; j < from.Count; j++)
            {
                double a = Length(from[j]), b = Length(to[j]);
                if (a > 0 && b > 0 && !double.IsInfinity(a) && !double.IsInfinity(b)) ratios.Add(b / a);
            }
            if (ratios.Count == 0) return null;
            ratios.Sort();
            double median = ratios[ratios.Count / 2];
            if (!(median >= UnitRatio || median <= 1 / UnitRatio)) return null;
            int consistent = 0;
            foreach (double r in ratios) if (Math.Abs(r / median - 1) <= ConsistentWithin) consistent++;
            if (consistent * 10 < ratios.Count * 9) return null;
            return median;
        }

        /// <summary>
        /// <paramref name="clip"/> with every length times <paramref name="factor"/>: joint offsets, end sites and position
        /// channels (rotations are unit-free). The same motion in another unit.
        /// </summary>
        /// <exception cref="ArgumentException">The factor is not positive and finite.</exception>
        public static MotionClip Scaled(MotionClip clip, double factor, string? name = null)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (!(factor > 0) || double.IsInfinity(factor)) throw new ArgumentException($"The scale factor must be positive and finite, got {factor}.", nameof(factor));
            Skeleton s = clip.Skeleton;
            var joints = new Joint[s.JointCount];
            var isPosition = new bool[s.ChannelCount];
            for (int j = 0; j < joints.Length; j++)
            {
                Joint joint = s.Joints[j];
                joints[j] = new Joint(joint.Name, joint.Parent, joint.Offset * factor, (ChannelKind[])joint.Channels.Clone(),
                    joint.EndSite is Vec3 end ? end * factor : (Vec3?)null);
                for (int c = 0; c < joint.Channels.Length; c++) isPosition[joint.FirstChannel + c] = !joint.Channels[c].IsRotation();
            }
            var values = (double[])clip.Values.Clone();
            int channels = s.ChannelCount;
            for (int i = 0; i < values.Length; i++)
                if (isPosition[i % channels]) values[i] *= factor;
            return new MotionClip(name ?? clip.Name, new Skeleton(joints), clip.FrameRate, clip.FrameCount, values);
        }

        /// <summary>A factor as a message says it, 4 significant digits ("100", "0.3937", "2.54").</summary>
        public static string Words(double factor) => factor.ToString("G4", System.Globalization.CultureInfo.InvariantCulture);

        static double Length(Vec3 v) => Math.Sqrt(v.X * v.X + v.Y * v.Y + v.Z * v.Z);
    }
}

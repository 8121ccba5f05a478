#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Evaluation
{
    /// <summary>What style descriptors are measured against: the corpus' neutral takes.</summary>
    public sealed class DescriptorBaseline
    {
        /// <summary>Creates a baseline.</summary>
        public DescriptorBaseline(double neutralDurationSeconds, double neutralPeriodSeconds)
        {
            if (!(neutralDurationSeconds > 0)) throw new ArgumentOutOfRangeException(nameof(neutralDurationSeconds), neutralDurationSeconds, "Must be positive.");
            NeutralDurationSeconds = neutralDurationSeconds;
            NeutralPeriodSeconds = neutralPeriodSeconds;
        }

        /// <summary>Mean duration of the neutral takes, s.</summary>
        public double NeutralDurationSeconds { get; }
        /// <summary>Mean gait-cycle period of the neutral takes, s (NaN when they are not gaits).</summary>
        public double NeutralPeriodSeconds { get; }

        /// <summary>The baseline of a set of neutral clips.</summary>
        /// <exception cref="ArgumentException">No clips.</exception>
        public static DescriptorBaseline Of(IReadOnlyList<MotionClip> neutrals)
        {
            if (neutrals == null || neutrals.Count == 0) throw new ArgumentException("At least one neutral clip is needed.", nameof(neutrals));
            double duration = 0, period = 0;
            int periods = 0;
            foreach (MotionClip c in neutrals)
            {
                duration += c.DurationSeconds;
                GaitPhase? phase = GaitAnalysis.TryPhase(c);
                if (phase != null) { period += phase.PeriodSeconds; periods++; }
            }
            return new DescriptorBaseline(duration / neutrals.Count, periods > 0 ? period / periods : double.NaN);
        }
    }

    /// <summary>
    /// Descriptors of how a take is performed, for recognising its style: the temporal ratio (duration over the
    /// neutrals' mean duration, Eq. 14's form), the gait-cycle period (s), posture averages (the hips' mean height above
    /// the floor, and the mean body-frame position of every end joint below the hips: head, hands, toes in the Bandai
    /// skeleton, cm) and movement energy per body part (RMS body-frame speed of each end joint, cm/s).
    /// </summary>
    /// <remarks>
    /// Everything is measured in the <see cref="BodyFrame"/>, so where a take walks and which way it faces do not enter.
    /// A clip that is not a gait has a NaN period, which <see cref="NearestCentroidClassifier"/> treats as the training
    /// mean (no evidence either way).
    /// </remarks>
    public static class StyleDescriptors
    {
        /// <summary>The descriptor names for a body frame, in the order <see cref="Compute"/> returns them.</summary>
        public static string[] Names(BodyFrame frame)
        {
            int[] ends = EndJoints(frame);
            var names = new List<string> { "temporalRatio", "cyclePeriodS", "hipsHeightCm" };
            foreach (int i in ends)
                foreach (char axis in "xyz") names.Add("posture." + frame.JointNames[i] + "." + axis);
            foreach (int i in ends) names.Add("energy." + frame.JointNames[i]);
            return names.ToArray();
        }

        /// <summary>The descriptors of <paramref name="clip"/> (see the class summary).</summary>
        public static double[] Compute(MotionClip clip, DescriptorBaseline baseline)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (baseline == null) throw new ArgumentNullException(nameof(baseline));
            LegRig legs = LegDetection.Detect(clip.Skeleton);
            BodyFrame frame = BodyFrame.For(clip.Skeleton, legs);
            Vec3[] world = ForwardKinematics.WorldPositions(clip);
            int frames = clip.FrameCount, all = clip.Skeleton.JointCount, n = frame.Joints.Length;
            Vec3[] local = frame.Positions(world, frames);
            int[] ends = EndJoints(frame);
            var result = new List<double>();
            result.Add(clip.DurationSeconds / baseline.NeutralDurationSeconds);
            GaitPhase? phase = GaitAnalysis.Phase(world, all, frames, clip.FrameRate, legs);
            result.Add(phase?.PeriodSeconds ?? double.NaN);

            var feet = new List<double>(frames * 4);
            double hips = 0;
            for (int f = 0; f < frames; f++)
            {
                hips += world[f * all + frame.Hips].Y;
                for (int leg = 0; leg < 2; leg++)
                {
                    feet.Add(world[f * all + legs[leg].Ankle].Y);
                    if (legs[leg].HasToe) feet.Add(world[f * all + legs[leg].Toe].Y);
                }
            }
            feet.Sort();
            double floor = feet.Count > 0 ? feet[(int)(0.05 * (feet.Count - 1))] : 0;
            result.Add(frames > 0 ? hips / frames - floor : 0);

            foreach (int i in ends)
            {
                double x = 0, y = 0, z = 0;
                for (int f = 0; f < frames; f++) { Vec3 p = local[f * n + i]; x += p.X; y += p.Y; z += p.Z; }
                int count = Math.Max(1, frames);
                result.Add(x / count); result.Add(y / count); result.Add(z / count);
            }
            foreach (int i in ends)
            {
                double sum = 0;
                int samples = 0;
                for (int f = 0; f + 1 < frames; f++)
                {
                    double v = Vec3.Distance(local[(f + 1) * n + i], local[f * n + i]) * clip.FrameRate;
                    sum += v * v;
                    samples++;
                }
                result.Add(samples > 0 ? Math.Sqrt(sum / samples) : 0);
            }
            return result.ToArray();
        }

        /// <summary>Indices into <see cref="BodyFrame.Joints"/> of the joints with no child below the hips.</summary>
        static int[] EndJoints(BodyFrame frame)
        {
            Skeleton s = frame.Skeleton;
            var hasChild = new bool[s.JointCount];
            foreach (int j in frame.Joints)
            {
                int p = s.Joints[j].Parent;
                if (p >= 0) hasChild[p] = true;
            }
            var ends = new List<int>();
            for (int i = 1; i < frame.Joints.Length; i++)
                if (!hasChild[frame.Joints[i]]) ends.Add(i);
            return ends.ToArray();
        }
    }
}

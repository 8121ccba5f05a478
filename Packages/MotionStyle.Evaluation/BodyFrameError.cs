#nullable enable
using System;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Signal;

namespace MotionStyle.Evaluation
{
    /// <summary>How the real take is put onto the output's timeline before positions are compared.</summary>
    public enum TimeAlignment
    {
        /// <summary>CoTW on the DOFs (the real take is the sample warped onto the output): the default.</summary>
        Cotw,
        /// <summary>Uniform time normalisation: output frame i shows real frame i (m_real - 1) / (m_out - 1).</summary>
        Uniform,
        /// <summary>Frame by frame over the shorter clip, no warping (for clips known to be in step).</summary>
        None,
    }

    /// <summary>Settings of <see cref="BodyFrameError.Measure"/>.</summary>
    public sealed class BodyFrameErrorOptions
    {
        /// <summary>How the real take is aligned onto the output.</summary>
        public TimeAlignment Alignment { get; set; } = TimeAlignment.Cotw;
        /// <summary>
        /// Rate the DOFs are aligned at, Hz (30: the corpus' own rate; the alignment only has to find which real
        /// frame matches each output frame, and positions are then interpolated at the output's frames).
        /// </summary>
        public double AlignmentFrameRate { get; set; } = 30;
        /// <summary>CoTW segment length and slack (null: the conventions' searched grid).</summary>
        public CotwOptions Cotw { get; set; } = new CotwOptions();
        /// <summary>
        /// For gaits, crop both clips to the same number of whole gait cycles, each from its first left mid-swing, before
        /// aligning. CoTW fixes both end points, so clips ending at different phases of a step are forced out of step:
        /// measured on a dataset-2 masculine translation, cropping the same output by 10 % moved its error between 4.9 and
        /// 14.5 cm, and a real take cropped by 15 frames scored 6.4 cm against itself. With matched cycles the score
        /// measures the pose; the duration is scored separately.
        /// </summary>
        public bool MatchCycles { get; set; } = true;
    }

    /// <summary>The position error of an output against a real take.</summary>
    public sealed class BodyFrameErrorResult
    {
        internal BodyFrameErrorResult(double meanCm, double[] perJointCm, double[] perFrameCm, string[] jointNames, double similarity, double[] realFrameOfOutputFrame)
        {
            MeanCm = meanCm; PerJointCm = perJointCm; PerFrameCm = perFrameCm; JointNames = jointNames; Similarity = similarity; RealFrameOfOutputFrame = realFrameOfOutputFrame;
        }

        /// <summary>Mean over output frames and over the joints below the hips of the body-frame position distance, cm.</summary>
        public double MeanCm { get; }
        /// <summary>Mean distance per joint (the joints of <see cref="BodyFrame.Joints"/>, hips first), cm.</summary>
        public double[] PerJointCm { get; }
        /// <summary>Mean distance over the joints below the hips per output frame, cm.</summary>
        public double[] PerFrameCm { get; }
        /// <summary>The joints' names, hips first.</summary>
        public string[] JointNames { get; }
        /// <summary>The paper's weighted correlation G of the output and the aligned real take (blind to offsets and amplitude), in [-1, 1].</summary>
        public double Similarity { get; }
        /// <summary>For every output frame, the fractional real frame compared with it.</summary>
        public double[] RealFrameOfOutputFrame { get; }
    }

    /// <summary>
    /// The evaluation's score: the mean per-joint position error (cm) of the hips and every joint below them in a per-frame
    /// body frame (see <see cref="BodyFrame"/>), after aligning the real take onto the output in time.
    /// </summary>
    /// <remarks>
    /// The hips' own body-frame position is 0 in both clips, so the mean is taken over the joints below them (20 in the
    /// Bandai skeleton); <see cref="BodyFrameErrorResult.PerJointCm"/> lists the hips too, at 0. With CoTW, both clips
    /// are encoded with one log-map <see cref="DofLayout"/> (heading-free, the gait weights), resampled to
    /// <see cref="BodyFrameErrorOptions.AlignmentFrameRate"/>, and the real take is warped onto the output; the real
    /// take's body-frame positions are then interpolated linearly at the warped frames.
    /// </remarks>
    public static class BodyFrameError
    {
        /// <summary>Scores <paramref name="output"/> against the real take <paramref name="real"/> (same skeleton).</summary>
        /// <exception cref="ArgumentException">The skeletons differ, legs cannot be found, or a clip has fewer than 2 frames.</exception>
        public static BodyFrameErrorResult Measure(MotionClip output, MotionClip real, BodyFrameErrorOptions? options = null)
        {
            if (output == null) throw new ArgumentNullException(nameof(output));
            if (real == null) throw new ArgumentNullException(nameof(real));
            options ??= new BodyFrameErrorOptions();
            if (!ReferenceEquals(output.Skeleton, real.Skeleton) && !output.Skeleton.IsCompatibleWith(real.Skeleton, out string why))
                throw new ArgumentException($"'{output.Name}' and '{real.Name}' have different skeletons: {why}.", nameof(real));
            if (output.FrameCount < 2 || real.FrameCount < 2)
                throw new ArgumentException($"Both clips need at least 2 frames ('{output.Name}' {output.FrameCount}, '{real.Name}' {real.FrameCount}).", nameof(real));
            if (options.MatchCycles) CropToMatchedCycles(ref output, ref real);
            BodyFrame frame = BodyFrame.For(output.Skeleton);
            double similarity;
            double[] map = RealFrames(output, real, options, out similarity);
            return Compare(frame, frame.Positions(output), output.FrameCount, frame.Positions(real), real.FrameCount, map, similarity);
        }

        /// <summary>
        /// Compares body-frame positions (from <see cref="BodyFrame.Positions(MotionClip)"/>) given which real frame each output
        /// frame shows.
        /// </summary>
        public static BodyFrameErrorResult Compare(BodyFrame frame, Vec3[] output, int outputFrames, Vec3[] real, int realFrames, double[] realFrameOfOutputFrame, double similarity)
        {
            int n = frame.Joints.Length;
            var perJoint = new double[n];
            var perFrame = new double[outputFrames];
            double total = 0;
            int below = Math.Max(1, n - 1);
            for (int f = 0; f < outputFrames; f++)
            {
                double r = Math.Max(0, Math.Min(realFrames - 1, realFrameOfOutputFrame[f]));
                int k = Math.Min((int)r, realFrames - 2);
                double t = r - k;
                double sum = 0;
                for (int i = 1; i < n; i++)
                {
                    Vec3 p = Vec3.Lerp(real[k * n + i], real[(k + 1) * n + i], t);
                    double d = Vec3.Distance(output[f * n + i], p);
                    perJoint[i] += d;
                    sum += d;
                }
                perFrame[f] = sum / below;
                total += perFrame[f];
            }
            for (int i = 0; i < n; i++) perJoint[i] /= outputFrames;
            return new BodyFrameErrorResult(total / outputFrames, perJoint, perFrame, frame.JointNames, similarity, realFrameOfOutputFrame);
        }

        static void CropToMatchedCycles(ref MotionClip output, ref MotionClip real)
        {
            GaitPhase? po = GaitAnalysis.TryPhase(output), pr = GaitAnalysis.TryPhase(real);
            if (po == null || pr == null || po.LeftPeaks.Length < 2 || pr.LeftPeaks.Length < 2) return;
            int cycles = Math.Min(po.LeftPeaks.Length, pr.LeftPeaks.Length) - 1;
            output = Crop(output, po.LeftPeaks[0], po.LeftPeaks[cycles]);
            real = Crop(real, pr.LeftPeaks[0], pr.LeftPeaks[cycles]);
        }

        static MotionClip Crop(MotionClip clip, int first, int last)
        {
            int frames = last - first + 1;
            var values = new double[frames * clip.ChannelCount];
            Array.Copy(clip.Values, first * clip.ChannelCount, values, 0, values.Length);
            return new MotionClip(clip.Name, clip.Skeleton, clip.FrameRate, frames, values);
        }

        /// <summary>For every output frame, the real frame it is compared with, and G of the aligned DOFs.</summary>
        static double[] RealFrames(MotionClip output, MotionClip real, BodyFrameErrorOptions options, out double similarity)
        {
            int mO = output.FrameCount, mR = real.FrameCount;
            var map = new double[mO];
            DofLayout layout = DofLayout.Create(new[] { output, real }, RotationMode.LogMap);
            DofMatrix o = DofEncoder.Encode(output, layout).Dofs, r = DofEncoder.Encode(real, layout).Dofs;
            double rate = options.AlignmentFrameRate;
            DofMatrix oA = Math.Abs(o.FrameRate - rate) < 1e-9 ? o : o.Resample(rate);
            DofMatrix rA = Math.Abs(r.FrameRate - rate) < 1e-9 ? r : r.Resample(rate);
            switch (options.Alignment)
            {
                case TimeAlignment.None:
                    for (int f = 0; f < mO; f++) map[f] = Math.Min(f * real.FrameRate / output.FrameRate, mR - 1);
                    similarity = SimilarityAt(oA, rA, Uniform(oA.FrameCount, rA.FrameCount, identity: true));
                    return map;
                case TimeAlignment.Uniform:
                    for (int f = 0; f < mO; f++) map[f] = f * (mR - 1) / (double)(mO - 1);
                    similarity = SimilarityAt(oA, rA, Uniform(oA.FrameCount, rA.FrameCount, identity: false));
                    return map;
                default:
                    CotwResult warp = Cotw.Align(oA.Signals, rA.Signals, oA.Weights, rate, options.Cotw);
                    similarity = warp.Score;
                    double[] path = warp.SampleFrameOfReferenceFrame;
                    for (int f = 0; f < mO; f++)
                    {
                        // Output frame f is at alignment-rate frame f * rate / outputRate; the path maps it to a real frame at that rate.
                        double at = Math.Min(f * rate / output.FrameRate, path.Length - 1);
                        map[f] = Math.Min(LinearInterpolation.At(path, at) * real.FrameRate / rate, mR - 1);
                    }
                    return map;
            }
        }

        static double[] Uniform(int mO, int mR, bool identity)
        {
            var frames = new double[mO];
            for (int i = 0; i < mO; i++) frames[i] = identity ? Math.Min(i, mR - 1) : (mO > 1 ? i * (mR - 1) / (double)(mO - 1) : 0);
            return frames;
        }

        static double SimilarityAt(DofMatrix o, DofMatrix r, double[] realFrames)
        {
            var warped = new double[r.DofCount][];
            for (int d = 0; d < warped.Length; d++) warped[d] = Resampling.AtFrames(r.Signals[d], realFrames);
            return Similarity.Weighted(o.Signals, warped, o.Weights);
        }
    }
}

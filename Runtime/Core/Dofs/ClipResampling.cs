using System;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Signal;

namespace MotionStyle.Core.Dofs
{
    /// <summary>Resamples whole clips to another frame rate without wrap or gimbal artefacts.</summary>
    public static class ClipResampling
    {
        /// <summary>
        /// <paramref name="clip"/> at <paramref name="frameRate"/> Hz over the same duration. Rotations are resampled as
        /// log-map vectors (cubic), not Euler channels, so a channel that wraps at 180 degrees or drifts near gimbal lock
        /// interpolates correctly; the path and heading are resampled cubically. Each value between input frames i and
        /// i + 1 is kept within the range of frames i - 1 .. i + 2: a cubic through one glitched frame (a video-estimated
        /// take's) otherwise swings past its neighbours on either side, and that swing, not the glitch, is what shows.
        /// </summary>
        /// <remarks>
        /// The output has <c>round((frames - 1) x new rate / old rate) + 1</c> frames (<see cref="DofMatrix.ResampledFrameCount"/>),
        /// so its duration is the input's to within half an output frame; frames past the input's end hold its last frame.
        /// A one-frame clip (a pose) stays one frame at the new rate.
        /// </remarks>
        /// <exception cref="ArgumentOutOfRangeException">The rate is outside <see cref="MotionClip.MinFrameRate"/>..<see cref="MotionClip.MaxFrameRate"/> Hz.</exception>
        public static MotionClip Resample(MotionClip clip, double frameRate)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            MotionClip.CheckFrameRate(frameRate, nameof(frameRate));
            if (Math.Abs(frameRate - clip.FrameRate) < 1e-9) return clip.WithName(clip.Name);
            // A pose has no motion to interpolate: the same frame, at the new rate.
            if (clip.FrameCount <= 1) return new MotionClip(clip.Name, clip.Skeleton, frameRate, clip.FrameCount, (double[])clip.Values.Clone());
            DofLayout layout = DofLayout.Create(new[] { clip }, RotationMode.LogMap);
            EncodedMotion encoded = DofEncoder.Encode(clip, layout);
            int count = DofMatrix.ResampledFrameCount(clip.FrameCount, clip.FrameRate, frameRate);
            var sourceFrames = new double[count];
            for (int i = 0; i < count; i++) sourceFrames[i] = Math.Min(i * clip.FrameRate / frameRate, clip.FrameCount - 1);
            var spline = new UniformCubicSpline(clip.FrameCount);
            DofMatrix source = encoded.Dofs;
            var signals = new double[source.DofCount][];
            for (int d = 0; d < signals.Length; d++) signals[d] = Bounded(spline, source.Signals[d], sourceFrames);
            var dofs = new DofMatrix((string[])source.Names.Clone(), (double[])source.Weights.Clone(), frameRate, signals);
            RootTrack r = encoded.Root;
            var root = new RootTrack(Bounded(spline, r.X, sourceFrames), Bounded(spline, r.Z, sourceFrames), Bounded(spline, r.HeadingDegrees, sourceFrames));
            return DofEncoder.Decode(dofs, root, layout, clip, clip.Name);
        }

        /// <summary>
        /// The cubic through <paramref name="signal"/> at <paramref name="frames"/>, each value clamped to the range of the
        /// four samples around it (the two it lies between and one more each side): a monotone stretch stays monotone
        /// within them, a real peak between samples keeps what its neighbours allow, and no swing carries past them.
        /// </summary>
        internal static double[] Bounded(UniformCubicSpline spline, double[] signal, double[] frames)
        {
            var result = new double[frames.Length];
            spline.Evaluate(signal, frames, result);
            int last = signal.Length - 1;
            for (int k = 0; k < frames.Length; k++)
            {
                int i = Math.Max(0, Math.Min(last, (int)Math.Floor(frames[k])));
                double lo = double.PositiveInfinity, hi = double.NegativeInfinity;
                for (int j = Math.Max(0, i - 1); j <= Math.Min(last, i + 2); j++)
                {
                    lo = Math.Min(lo, signal[j]);
                    hi = Math.Max(hi, signal[j]);
                }
                result[k] = Math.Max(lo, Math.Min(hi, result[k]));
            }
            return result;
        }
    }
}

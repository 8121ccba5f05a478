using System;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Dofs
{
    /// <summary>Resamples whole clips to another frame rate without wrap or gimbal artefacts.</summary>
    public static class ClipResampling
    {
        /// <summary>
        /// <paramref name="clip"/> at <paramref name="frameRate"/> Hz over the same duration. Rotations are resampled as
        /// log-map vectors (cubic), not Euler channels, so a channel that wraps at 180 degrees or drifts near gimbal lock
        /// interpolates correctly; the path and heading are resampled cubically.
        /// </summary>
        /// <exception cref="ArgumentOutOfRangeException">The rate is outside <see cref="MotionClip.MinFrameRate"/>..<see cref="MotionClip.MaxFrameRate"/> Hz.</exception>
        public static MotionClip Resample(MotionClip clip, double frameRate)
        {
            MotionClip.CheckFrameRate(frameRate, nameof(frameRate));
            if (Math.Abs(frameRate - clip.FrameRate) < 1e-9) return clip.WithName(clip.Name);
            DofLayout layout = DofLayout.Create(new[] { clip }, RotationMode.LogMap);
            EncodedMotion encoded = DofEncoder.Encode(clip, layout);
            int count = DofMatrix.ResampledFrameCount(clip.FrameCount, clip.FrameRate, frameRate);
            DofMatrix dofs = encoded.Dofs.Resample(frameRate);
            var sourceFrames = new double[count];
            for (int i = 0; i < count; i++) sourceFrames[i] = Math.Min(i * clip.FrameRate / frameRate, clip.FrameCount - 1);
            RootTrack root = encoded.Root.Sample(sourceFrames);
            return DofEncoder.Decode(dofs, root, layout, clip, clip.Name);
        }
    }
}

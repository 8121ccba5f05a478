using System;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Core.Motion
{
    /// <summary>
    /// A skeleton's channel data at one frame rate. Layout: frame-major, <c>Values[frame * ChannelCount + channel]</c>,
    /// in the units of the file (cm, degrees).
    /// </summary>
    public sealed class MotionClip
    {
        /// <summary>
        /// The one range of frame rates, Hz, everywhere a rate enters or leaves the program: the BVH reader (Frame Time
        /// 0.001..1 s) and writer, SF sets, <c>apply --fps</c>, <c>convert --fps</c>, <c>info</c>. Below 1 Hz nothing is
        /// motion capture; above 1000 Hz nothing samples motion, and a set or output that fast costs gigabytes.
        /// </summary>
        public const double MinFrameRate = 1, MaxFrameRate = 1000;

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> when <paramref name="hz"/> is outside <see cref="MinFrameRate"/>..<see cref="MaxFrameRate"/>.</summary>
        /// <param name="hz">The rate.</param>
        /// <param name="what">What it is, for the message and the parameter ("--fps", "frameRate").</param>
        public static void CheckFrameRate(double hz, string what)
        {
            if (!(hz >= MinFrameRate && hz <= MaxFrameRate))
                throw new ArgumentOutOfRangeException(what, hz, $"{what} is {NumberText.Format(hz)} Hz; frame rates must be {MinFrameRate}..{MaxFrameRate} Hz.");
        }

        /// <summary>Creates a clip over existing channel data (not copied).</summary>
        /// <exception cref="ArgumentException">The data length is not frames x channels, or the rate is not positive.</exception>
        public MotionClip(string name, Skeleton skeleton, double frameRate, int frameCount, double[] values)
        {
            Name = name ?? "";
            Skeleton = skeleton ?? throw new ArgumentNullException(nameof(skeleton));
            if (!(frameRate > 0) || double.IsInfinity(frameRate))
                throw new ArgumentException($"Frame rate must be positive and finite, got {frameRate}.", nameof(frameRate));
            if (frameCount < 0) throw new ArgumentException("Frame count cannot be negative.", nameof(frameCount));
            if (values == null) throw new ArgumentNullException(nameof(values));
            if (values.Length != (long)frameCount * skeleton.ChannelCount)
                throw new ArgumentException($"Expected {frameCount} x {skeleton.ChannelCount} values, got {values.Length}.", nameof(values));
            FrameRate = frameRate;
            FrameCount = frameCount;
            Values = values;
        }

        /// <summary>Clip name (usually the file name without extension).</summary>
        public string Name { get; }
        /// <summary>The hierarchy the channels belong to.</summary>
        public Skeleton Skeleton { get; }
        /// <summary>Frames per second, Hz.</summary>
        public double FrameRate { get; }
        /// <summary>Number of frames.</summary>
        public int FrameCount { get; }
        /// <summary>Channel values, frame-major.</summary>
        public double[] Values { get; }
        /// <summary>Channels per frame.</summary>
        public int ChannelCount => Skeleton.ChannelCount;
        /// <summary>Duration in seconds, (frames - 1) / rate: the time from the first to the last sample.</summary>
        public double DurationSeconds => FrameCount > 1 ? (FrameCount - 1) / FrameRate : 0;

        /// <summary>The channels of frame <paramref name="frame"/>.</summary>
        public Span<double> Frame(int frame) => new Span<double>(Values, frame * ChannelCount, ChannelCount);

        /// <summary>Value of <paramref name="channel"/> at <paramref name="frame"/>.</summary>
        public double this[int frame, int channel] => Values[frame * ChannelCount + channel];

        /// <summary>A deep copy with another name.</summary>
        public MotionClip WithName(string name) => new MotionClip(name, Skeleton, FrameRate, FrameCount, (double[])Values.Clone());
    }
}

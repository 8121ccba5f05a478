#nullable enable
using System;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>One stance of one foot: the frames <see cref="StartFrame"/>..<see cref="EndFrame"/>, both included.</summary>
    public readonly struct ContactInterval : IEquatable<ContactInterval>
    {
        /// <summary>Creates an interval; <paramref name="endFrame"/> is included.</summary>
        public ContactInterval(int startFrame, int endFrame)
        {
            if (startFrame < 0 || endFrame < startFrame)
                throw new ArgumentException($"A contact runs from a non-negative frame to a later or equal one, got {startFrame}..{endFrame}.");
            StartFrame = startFrame;
            EndFrame = endFrame;
        }

        /// <summary>First frame in contact.</summary>
        public int StartFrame { get; }
        /// <summary>Last frame in contact (included).</summary>
        public int EndFrame { get; }
        /// <summary>Frames in contact.</summary>
        public int FrameCount => EndFrame - StartFrame + 1;
        /// <summary>Duration in seconds, counting each frame as 1 / rate (so 3 frames at 30 fps last 0.1 s).</summary>
        public double DurationSeconds(double frameRate) => FrameCount / frameRate;
        /// <summary>True when <paramref name="frame"/> lies in the interval.</summary>
        public bool Contains(int frame) => frame >= StartFrame && frame <= EndFrame;

        /// <inheritdoc />
        public bool Equals(ContactInterval other) => StartFrame == other.StartFrame && EndFrame == other.EndFrame;
        /// <inheritdoc />
        public override bool Equals(object? obj) => obj is ContactInterval other && Equals(other);
        /// <inheritdoc />
        public override int GetHashCode() => HashCode.Combine(StartFrame, EndFrame);
        /// <inheritdoc />
        public override string ToString() => $"{StartFrame}..{EndFrame}";
    }
}

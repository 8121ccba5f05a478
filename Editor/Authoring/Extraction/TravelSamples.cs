#nullable enable
using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// What a clip that is not a BVH file gives of its travel, for the extraction to measure the set's direction the
    /// way the BVH path does (<see cref="TravelDirections"/>): the body's position per frame (cm of a human-scale body:
    /// Unity's humanoid body position in metres times 100), where it faces and its left (any length; Unity's humanoid
    /// body rotation q gives facing q(+Z) and left q(-X)), and the clip's duration.
    /// </summary>
    public sealed class TravelSamples
    {
        /// <summary>Samples of one clip.</summary>
        /// <exception cref="ArgumentException">The arrays differ in length, or the duration is not a non-negative time.</exception>
        public TravelSamples(Vec3[] path, Vec3[] facing, Vec3[] left, double durationSeconds)
        {
            Path = path ?? throw new ArgumentNullException(nameof(path));
            Facing = facing ?? throw new ArgumentNullException(nameof(facing));
            Left = left ?? throw new ArgumentNullException(nameof(left));
            if (facing.Length != path.Length || left.Length != path.Length)
                throw new ArgumentException($"{path.Length} positions, {facing.Length} facings and {left.Length} left axes.", nameof(facing));
            if (!(durationSeconds >= 0) || double.IsInfinity(durationSeconds))
                throw new ArgumentException($"The duration must be a non-negative time, got {durationSeconds}.", nameof(durationSeconds));
            DurationSeconds = durationSeconds;
        }

        /// <summary>Body position per frame.</summary>
        public Vec3[] Path { get; }
        /// <summary>Where the body faces, per frame.</summary>
        public Vec3[] Facing { get; }
        /// <summary>The body's left, per frame.</summary>
        public Vec3[] Left { get; }
        /// <summary>The clip's duration, seconds.</summary>
        public double DurationSeconds { get; }

        /// <summary>The direction of travel (the classifier of every path: <see cref="TravelDirections.Classify(Vec3[], Vec3[], Vec3[], double, out double, out double)"/>).</summary>
        public TravelDirection Classify(out double angleDegrees) => TravelDirections.Classify(Path, Facing, Left, DurationSeconds, out angleDegrees, out _);
    }
}

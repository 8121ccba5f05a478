#nullable enable
using System;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Authoring.Rigs
{
    /// <summary>
    /// A generic clip sampled as local bone rotations (one quaternion per bone and frame, bone-major) plus, optionally,
    /// the motion root's local height: what <see cref="GenericDofEncoding"/> turns into DOFs.
    /// </summary>
    public sealed class BoneRotationSet
    {
        /// <summary>Creates a set over existing arrays (not copied).</summary>
        /// <exception cref="ArgumentException">Counts disagree, a bone has another frame count, a path repeats, or the rate is not positive.</exception>
        public BoneRotationSet(string name, double frameRate, string[] bonePaths, Quat[][] rotations, string? rootHeightPath = null, double[]? rootHeight = null)
        {
            Name = name ?? "";
            BonePaths = bonePaths ?? throw new ArgumentNullException(nameof(bonePaths));
            Rotations = rotations ?? throw new ArgumentNullException(nameof(rotations));
            if (!(frameRate > 0) || double.IsInfinity(frameRate)) throw new ArgumentException($"Frame rate must be positive, got {frameRate}.", nameof(frameRate));
            if (bonePaths.Length != rotations.Length) throw new ArgumentException($"{bonePaths.Length} bones but {rotations.Length} rotation tracks.", nameof(rotations));
            if ((rootHeightPath == null) != (rootHeight == null)) throw new ArgumentException("Give the root height's path and samples together.", nameof(rootHeight));
            FrameRate = frameRate;
            FrameCount = rotations.Length > 0 ? rotations[0]?.Length ?? 0 : rootHeight?.Length ?? 0;
            var seen = new System.Collections.Generic.HashSet<string>(StringComparer.Ordinal);
            for (int b = 0; b < rotations.Length; b++)
            {
                if (bonePaths[b] == null || !seen.Add(bonePaths[b])) throw new ArgumentException($"Bone path {b} is null or repeated.", nameof(bonePaths));
                if (rotations[b] == null || rotations[b].Length != FrameCount)
                    throw new ArgumentException($"Bone '{bonePaths[b]}' has {rotations[b]?.Length ?? 0} frames, expected {FrameCount}.", nameof(rotations));
            }
            if (rootHeight != null && rootHeight.Length != FrameCount)
                throw new ArgumentException($"The root height has {rootHeight.Length} frames, expected {FrameCount}.", nameof(rootHeight));
            RootHeightPath = rootHeightPath;
            RootHeight = rootHeight;
        }

        /// <summary>Clip name.</summary>
        public string Name { get; }
        /// <summary>Sampling rate, Hz.</summary>
        public double FrameRate { get; }
        /// <summary>Frames per track.</summary>
        public int FrameCount { get; }
        /// <summary>Transform paths of the bones, parents first.</summary>
        public string[] BonePaths { get; }
        /// <summary>Local rotations, <c>[bone][frame]</c>.</summary>
        public Quat[][] Rotations { get; }
        /// <summary>Path of the bone whose local height is kept, or null.</summary>
        public string? RootHeightPath { get; }
        /// <summary>That bone's local height per frame (the clip's units), or null.</summary>
        public double[]? RootHeight { get; }

        /// <summary>Index of a bone path, or -1.</summary>
        public int IndexOf(string path) => Array.IndexOf(BonePaths, path);
    }
}

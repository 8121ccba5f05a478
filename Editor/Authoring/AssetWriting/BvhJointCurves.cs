#nullable enable
using System;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Authoring.AssetWriting
{
    /// <summary>One BVH joint's transform and curves in Unity's frame (see <see cref="BvhClipConversion"/>).</summary>
    public sealed class BvhJointCurves
    {
        /// <summary>Unity's Transform property names of the position curves, x, y, z.</summary>
        public static readonly string[] PositionProperties = { "localPosition.x", "localPosition.y", "localPosition.z" };
        /// <summary>Unity's Transform property names of the rotation curves, x, y, z, w.</summary>
        public static readonly string[] RotationProperties = { "localRotation.x", "localRotation.y", "localRotation.z", "localRotation.w" };

        readonly double[][]? _positions;
        readonly double[][]? _rotations;

        internal BvhJointCurves(string name, string path, int parent, Vec3 restPosition, double[][]? positions, double[][]? rotations)
        {
            Name = name;
            Path = path;
            Parent = parent;
            RestPosition = restPosition;
            _positions = positions;
            _rotations = rotations;
        }

        /// <summary>The joint's name (the GameObject's).</summary>
        public string Name { get; }
        /// <summary>Transform path below the importer's root object, '/'-separated ("joint_Root/Hips").</summary>
        public string Path { get; }
        /// <summary>Index of the parent joint, -1 for a BVH root (a child of the importer's root object).</summary>
        public int Parent { get; }
        /// <summary>Rest local position: the OFFSET in Unity's frame and units.</summary>
        public Vec3 RestPosition { get; }
        /// <summary>True when the clip animates the local position.</summary>
        public bool HasPositions => _positions != null;
        /// <summary>True when the clip animates the local rotation (the joint has rotation channels).</summary>
        public bool HasRotations => _rotations != null;

        /// <summary>Position keys of component <paramref name="axis"/> (0 x, 1 y, 2 z), one per frame, Unity units.</summary>
        /// <exception cref="InvalidOperationException">The joint has no position keys.</exception>
        public double[] PositionKeys(int axis) =>
            (_positions ?? throw new InvalidOperationException($"Joint '{Name}' has no position keys."))[axis];

        /// <summary>Rotation keys of component <paramref name="component"/> (0 x, 1 y, 2 z, 3 w), one per frame.</summary>
        /// <exception cref="InvalidOperationException">The joint has no rotation keys.</exception>
        public double[] RotationKeys(int component) =>
            (_rotations ?? throw new InvalidOperationException($"Joint '{Name}' has no rotation keys."))[component];

        /// <summary>The local position at <paramref name="frame"/>: the keys where animated, else the rest position.</summary>
        public Vec3 LocalPosition(int frame) =>
            _positions == null ? RestPosition : new Vec3(_positions[0][frame], _positions[1][frame], _positions[2][frame]);

        /// <summary>The local rotation at <paramref name="frame"/>: the keys where animated, else the identity.</summary>
        public Quat LocalRotation(int frame) =>
            _rotations == null ? Quat.Identity : new Quat(_rotations[3][frame], _rotations[0][frame], _rotations[1][frame], _rotations[2][frame]);
    }
}

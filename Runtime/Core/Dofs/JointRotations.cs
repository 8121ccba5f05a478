#nullable enable
using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Dofs
{
    /// <summary>
    /// Every frame's heading-free local rotation of every joint of one clip, and the motion root's heading
    /// (<see cref="DofEncoder.HeadingFreeLocalRotation"/>), computed once. Both the layout's reference (a mean over all
    /// clips) and the encoding read them, and they depend on the clip and the motion root alone, not on the reference, so
    /// a neutral library keeps them for a whole batch. Immutable, so parallel extractions share one.
    /// </summary>
    internal sealed class JointRotations
    {
        readonly Quat[] _rotations;
        readonly double[] _heading;
        readonly int _joints;

        /// <summary>
        /// Computes the rotations of <paramref name="clip"/> for <paramref name="layout"/>'s skeleton and motion root, as the
        /// layout and the encoding read it: carried by that root (<see cref="Kinematics.MotionRoot.CarriedBy"/>).
        /// </summary>
        internal JointRotations(MotionClip clip, DofLayout layout)
        {
            Skeleton skeleton = layout.Skeleton;
            if (!ReferenceEquals(clip.Skeleton, skeleton) && !skeleton.IsCompatibleWith(clip.Skeleton, out string why))
                throw new ArgumentException($"Clip '{clip.Name}' does not match the layout's skeleton: {why}.", nameof(clip));
            Clip = clip;
            MotionRoot = layout.MotionRoot;
            clip = Kinematics.MotionRoot.CarriedBy(clip, MotionRoot);
            _joints = skeleton.JointCount;
            _rotations = new Quat[clip.FrameCount * _joints];
            _heading = new double[clip.FrameCount];
            for (int f = 0; f < clip.FrameCount; f++)
            {
                ReadOnlySpan<double> frame = clip.Frame(f);
                for (int j = 0; j < _joints; j++)
                {
                    _rotations[f * _joints + j] = DofEncoder.HeadingFreeLocalRotation(layout, frame, j, out double heading);
                    if (j == MotionRoot) _heading[f] = heading;
                }
            }
        }

        /// <summary>The clip they were computed from (as given, before the motion root carries it).</summary>
        internal MotionClip Clip { get; }

        /// <summary>The motion root whose heading was taken out.</summary>
        internal int MotionRoot { get; }

        /// <summary>Heading-free local rotation of <paramref name="joint"/> at <paramref name="frame"/>.</summary>
        internal Quat At(int frame, int joint) => _rotations[frame * _joints + joint];

        /// <summary>The motion root's heading at <paramref name="frame"/>, degrees (not unwrapped).</summary>
        internal double HeadingDegrees(int frame) => _heading[frame];

        /// <summary>Whether these are <paramref name="clip"/>'s rotations for <paramref name="layout"/>'s motion root.</summary>
        internal bool Fit(MotionClip clip, DofLayout layout) =>
            ReferenceEquals(clip, Clip) && layout.MotionRoot == MotionRoot && layout.Skeleton.JointCount == _joints;
    }
}

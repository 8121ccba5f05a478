#nullable enable
using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Dofs
{
    /// <summary>Turns clips into DOF signals and back (see <see cref="DofLayout"/> for what the DOFs are).</summary>
    public static class DofEncoder
    {
        const double RadToDeg = 180.0 / Math.PI;
        const double DegToRad = Math.PI / 180.0;

        /// <summary>
        /// Encodes <paramref name="clip"/> with <paramref name="layout"/>. Weights come from <paramref name="weightOfJoint"/>
        /// (default <see cref="GaitWeights.ForJoint"/>); DOFs constant in this clip get weight 0.
        /// </summary>
        public static EncodedMotion Encode(MotionClip clip, DofLayout layout, Func<string, double>? weightOfJoint = null) =>
            Encode(clip, layout, weightOfJoint, null);

        /// <summary>
        /// <see cref="Encode(MotionClip, DofLayout, Func{string, double})"/> from the clip's <paramref name="rotations"/>
        /// computed before (kept by a neutral library, or made for the layout's reference) instead of frame by frame.
        /// </summary>
        internal static EncodedMotion Encode(MotionClip clip, DofLayout layout, Func<string, double>? weightOfJoint, JointRotations? rotations)
        {
            Skeleton skeleton = layout.Skeleton;
            if (!ReferenceEquals(clip.Skeleton, skeleton) && !skeleton.IsCompatibleWith(clip.Skeleton, out string why))
                throw new ArgumentException($"Clip '{clip.Name}' does not match the layout's skeleton: {why}.", nameof(clip));
            if (rotations != null && !rotations.Fit(clip, layout))
                throw new ArgumentException($"The rotations given are not those of clip '{clip.Name}' for this layout.", nameof(rotations));
            weightOfJoint ??= GaitWeights.ForJoint;
            clip = MotionRoot.CarriedBy(clip, layout.MotionRoot);
            int frames = clip.FrameCount;
            var signals = new double[layout.DofCount][];
            for (int d = 0; d < signals.Length; d++) signals[d] = new double[frames];
            var x = new double[frames];
            var z = new double[frames];
            var heading = new double[frames];
            var previous = new Quat[skeleton.JointCount];
            int root = layout.MotionRoot;
            int rootX = skeleton.PositionChannel(root, 0), rootZ = skeleton.PositionChannel(root, 2);

            for (int f = 0; f < frames; f++)
            {
                ReadOnlySpan<double> frame = clip.Frame(f);
                x[f] = rootX >= 0 ? frame[rootX] : skeleton.Joints[root].Offset.X;
                z[f] = rootZ >= 0 ? frame[rootZ] : skeleton.Joints[root].Offset.Z;
                int lastJoint = -1;
                Vec3 vector = default;
                for (int d = 0; d < layout.DofCount; d++)
                {
                    DofSource source = layout.Sources[d];
                    switch (source.Kind)
                    {
                        case DofKind.RotationVector:
                            if (source.Joint != lastJoint)
                            {
                                lastJoint = source.Joint;
                                double headingDeg = 0;
                                Quat q = rotations != null ? rotations.At(f, source.Joint) : HeadingFreeLocalRotation(layout, frame, source.Joint, out headingDeg);
                                if (rotations != null && source.Joint == root) headingDeg = rotations.HeadingDegrees(f);
                                if (source.Joint == root) heading[f] = f == 0 ? headingDeg : Euler.NearestEquivalent(headingDeg, heading[f - 1]);
                                Quat relative = layout.Reference[source.Joint].Conjugate() * q;
                                // Signs follow the previous frame; the first frame takes the one nearest the reference.
                                if (f == 0 ? relative.W < 0 : Quat.Dot(relative, previous[source.Joint]) < 0) relative = relative.Negated();
                                previous[source.Joint] = relative;
                                vector = relative.LogContinuous() * RadToDeg;
                            }
                            signals[d][f] = source.Axis == 0 ? vector.X : source.Axis == 1 ? vector.Y : vector.Z;
                            break;
                        case DofKind.EulerChannel:
                            double angle = frame[source.Channel];
                            signals[d][f] = f == 0 ? angle : Euler.NearestEquivalent(angle, signals[d][f - 1]);
                            break;
                        default:
                            signals[d][f] = frame[source.Channel];
                            break;
                    }
                }
                if (layout.Mode == RotationMode.Euler || !HasRotationVector(layout, root))
                {
                    double h = 0;
                    if (rotations != null) h = rotations.HeadingDegrees(f);
                    else HeadingFreeLocalRotation(layout, frame, root, out h);
                    heading[f] = f == 0 ? h : Euler.NearestEquivalent(h, heading[f - 1]);
                }
            }

            var weights = new double[layout.DofCount];
            for (int d = 0; d < weights.Length; d++)
            {
                weights[d] = weightOfJoint(skeleton.Joints[layout.Sources[d].Joint].Name);
                if (IsConstant(signals[d])) weights[d] = 0;
            }
            var dofs = new DofMatrix((string[])layout.Names.Clone(), weights, clip.FrameRate, signals);
            return new EncodedMotion(dofs, new RootTrack(x, z, heading), layout);
        }

        /// <summary>
        /// Writes DOF signals back to BVH channels: rotations as Euler angles in each joint's channel order, each frame
        /// choosing the solution nearest the previous one (no wrap jumps); the root takes <paramref name="root"/>'s path
        /// and heading; channels outside the layout take <paramref name="template"/>'s first frame.
        /// </summary>
        public static MotionClip Decode(DofMatrix dofs, RootTrack root, DofLayout layout, MotionClip template, string name)
        {
            Skeleton skeleton = layout.Skeleton;
            if (dofs.DofCount != layout.DofCount)
                throw new ArgumentException($"Expected {layout.DofCount} DOFs, got {dofs.DofCount}.", nameof(dofs));
            // A matrix without DOFs (a root-only clip: only the path and heading move) holds no frame count: the root's is the clip's.
            if (dofs.DofCount > 0 && root.FrameCount != dofs.FrameCount)
                throw new ArgumentException($"Root track has {root.FrameCount} frames, DOFs {dofs.FrameCount}.", nameof(root));
            int frames = dofs.DofCount > 0 ? dofs.FrameCount : root.FrameCount, channels = skeleton.ChannelCount;
            var values = new double[frames * channels];
            int rootJoint = layout.MotionRoot;
            template = MotionRoot.CarriedBy(template, rootJoint); // ancestors at rest: the travel is the root track's alone
            int rootX = skeleton.PositionChannel(rootJoint, 0), rootZ = skeleton.PositionChannel(rootJoint, 2);
            Span<double> angles = stackalloc double[3];
            Span<double> previousAngles = stackalloc double[3];
            double[] vx = new double[skeleton.JointCount], vy = new double[skeleton.JointCount], vz = new double[skeleton.JointCount];
            var hasVector = new bool[skeleton.JointCount];
            foreach (DofSource s in layout.Sources) if (s.Kind == DofKind.RotationVector) hasVector[s.Joint] = true;

            for (int f = 0; f < frames; f++)
            {
                Span<double> frame = new Span<double>(values, f * channels, channels);
                ReadOnlySpan<double> seed = f == 0 ? template.Frame(0) : new ReadOnlySpan<double>(values, (f - 1) * channels, channels);
                template.Frame(0).CopyTo(frame);
                for (int d = 0; d < layout.DofCount; d++)
                {
                    DofSource s = layout.Sources[d];
                    double v = dofs.Signals[d][f];
                    switch (s.Kind)
                    {
                        case DofKind.RotationVector:
                            if (s.Axis == 0) vx[s.Joint] = v; else if (s.Axis == 1) vy[s.Joint] = v; else vz[s.Joint] = v;
                            break;
                        default:
                            frame[s.Channel] = v;
                            break;
                    }
                }
                if (rootX >= 0) frame[rootX] = root.X[f];
                if (rootZ >= 0) frame[rootZ] = root.Z[f];

                for (int j = 0; j < skeleton.JointCount; j++)
                {
                    // Euler-mode joints were written channel by channel above (the paper's literal mode keeps the heading in them).
                    if (!hasVector[j]) continue;
                    ReadOnlySpan<int> rc = skeleton.RotationChannels(j);
                    Quat local = layout.Reference[j] * Quat.Exp(new Vec3(vx[j], vy[j], vz[j]) * DegToRad);
                    if (j == rootJoint)
                        local = ApplyHeading(layout, frame, j, local, root.HeadingDegrees[f]);
                    for (int i = 0; i < 3; i++) previousAngles[i] = seed[rc[i]];
                    Euler.FromQuat(local, skeleton.RotationAxes(j), previousAngles, angles);
                    for (int i = 0; i < 3; i++) frame[rc[i]] = angles[i];
                }
            }
            return new MotionClip(name, skeleton, dofs.FrameRate, frames, values);
        }

        /// <summary>
        /// Joint <paramref name="joint"/>'s local rotation; for the motion root, with the heading (twist of its world
        /// rotation about world Y) removed, and that heading returned in degrees.
        /// </summary>
        internal static Quat HeadingFreeLocalRotation(DofLayout layout, ReadOnlySpan<double> frame, int joint, out double headingDegrees)
        {
            Skeleton skeleton = layout.Skeleton;
            Quat local = ForwardKinematics.LocalRotation(skeleton, frame, joint);
            headingDegrees = 0;
            if (joint != layout.MotionRoot) return local;
            Quat parent = ForwardKinematics.ParentWorldRotation(skeleton, frame, joint);
            Quat world = parent * local;
            Quat twist = ForwardKinematics.HeadingTwist(world);
            headingDegrees = 2 * Math.Atan2(twist.Y, twist.W) * RadToDeg;
            return parent.Conjugate() * twist.Conjugate() * world;
        }

        static Quat ApplyHeading(DofLayout layout, ReadOnlySpan<double> frame, int joint, Quat headingFreeLocal, double headingDegrees)
        {
            Quat parent = ForwardKinematics.ParentWorldRotation(layout.Skeleton, frame, joint);
            Quat twist = Quat.FromAxisAngle(Vec3.Up, headingDegrees * DegToRad);
            return parent.Conjugate() * twist * parent * headingFreeLocal;
        }

        static bool HasRotationVector(DofLayout layout, int joint)
        {
            foreach (DofSource s in layout.Sources) if (s.Joint == joint && s.Kind == DofKind.RotationVector) return true;
            return false;
        }

        static bool IsConstant(double[] signal)
        {
            if (signal.Length == 0) return true;
            double min = signal[0], max = signal[0];
            foreach (double v in signal) { if (v < min) min = v; if (v > max) max = v; }
            return max - min <= DofLayout.ConstantRange;
        }
    }
}

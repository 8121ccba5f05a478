#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Dofs
{
    /// <summary>
    /// Which signals a skeleton's clips become, shared by every clip analysed together (a style and its
    /// neutrals): the rotation DOFs of every joint that moves, the motion root's height, any varying non-root
    /// translation, and the reference rotations log-map DOFs are measured from. Channels constant in every
    /// clip ("zero columns") are left out and listed in <see cref="DroppedChannels"/>.
    /// </summary>
    public sealed class DofLayout
    {
        /// <summary>A channel whose range over a clip is below this (cm or degrees) counts as constant.</summary>
        public const double ConstantRange = 1e-6;

        internal DofLayout(Skeleton skeleton, RotationMode mode, int motionRoot, DofSource[] sources, Quat[] reference, string[] dropped)
        {
            Skeleton = skeleton;
            Mode = mode;
            MotionRoot = motionRoot;
            Sources = sources;
            Reference = reference;
            DroppedChannels = dropped;
            Names = new string[sources.Length];
            for (int i = 0; i < sources.Length; i++) Names[i] = sources[i].Name;
        }

        /// <summary>The skeleton the layout belongs to.</summary>
        public Skeleton Skeleton { get; }
        /// <summary>How rotations are encoded.</summary>
        public RotationMode Mode { get; }
        /// <summary>
        /// Index of the motion root: the joint whose position channels carry the travel (Hips in the Bandai clips), one for
        /// all the clips analysed together (<see cref="Kinematics.MotionRoot.ForClips"/>); a clip travelling on an
        /// ancestor of it is read with that travel composed into it (<see cref="Kinematics.MotionRoot.CarriedBy"/>).
        /// </summary>
        public int MotionRoot { get; }
        /// <summary>Where each DOF comes from, in DOF order.</summary>
        public DofSource[] Sources { get; }
        /// <summary>DOF names in order.</summary>
        public string[] Names { get; }
        /// <summary>Per-joint reference rotation for log-map DOFs (heading-free for the motion root); identity elsewhere.</summary>
        public Quat[] Reference { get; }
        /// <summary>Channels left out of the analysis because they are constant in every clip.</summary>
        public string[] DroppedChannels { get; }
        /// <summary>Number of DOFs.</summary>
        public int DofCount => Sources.Length;

        /// <summary>
        /// Builds the layout for clips of one skeleton. In <see cref="RotationMode.LogMap"/> the reference of each joint
        /// is the mean of its (heading-free) rotation over every frame of every clip given.
        /// </summary>
        /// <exception cref="ArgumentException">No clips, or clips whose skeletons differ (the message says how).</exception>
        public static DofLayout Create(IReadOnlyList<MotionClip> clips, RotationMode mode) => Create(clips, mode, null);

        /// <summary>
        /// <see cref="Create(IReadOnlyList{MotionClip}, RotationMode)"/>, the reference read from <paramref name="rotationsOf"/>
        /// (clip index, the layout without its reference: the rotations of that clip, computed or kept) instead of computed
        /// frame by frame; the same numbers either way.
        /// </summary>
        internal static DofLayout Create(IReadOnlyList<MotionClip> clips, RotationMode mode, Func<int, DofLayout, JointRotations>? rotationsOf)
        {
            if (clips == null || clips.Count == 0) throw new ArgumentException("At least one clip is needed.", nameof(clips));
            Skeleton skeleton = clips[0].Skeleton;
            foreach (MotionClip clip in clips)
                if (!ReferenceEquals(clip.Skeleton, skeleton) && !skeleton.IsCompatibleWith(clip.Skeleton, out string why))
                    throw new ArgumentException($"Clip '{clip.Name}' has another skeleton than '{clips[0].Name}': {why}.", nameof(clips));

            // One motion root for every clip, whichever joint each carries its travel on; the DOFs read the clips as that root carries them.
            int motionRoot = Kinematics.MotionRoot.ForClips(clips);
            IReadOnlyList<MotionClip> given = clips;
            clips = Array.ConvertAll(ToArray(clips), c => Kinematics.MotionRoot.CarriedBy(c, motionRoot));
            var varies = new bool[skeleton.ChannelCount];
            foreach (MotionClip clip in clips) MarkVaryingChannels(clip, varies);

            var sources = new List<DofSource>();
            var dropped = new List<string>();
            for (int j = 0; j < skeleton.JointCount; j++)
            {
                Joint joint = skeleton.Joints[j];
                ReadOnlySpan<int> rotationChannels = skeleton.RotationChannels(j);
                bool rotates = false;
                foreach (int c in rotationChannels) rotates |= varies[c];
                bool logMap = mode == RotationMode.LogMap && rotationChannels.Length == 3 && IsDistinct(skeleton.RotationAxes(j));
                if (rotates && logMap)
                {
                    for (int axis = 0; axis < 3; axis++)
                        sources.Add(new DofSource(joint.Name + ".r" + "xyz"[axis], DofKind.RotationVector, j, axis, -1));
                }
                else if (rotates)
                {
                    foreach (int c in rotationChannels)
                        sources.Add(new DofSource(skeleton.ChannelName(c), DofKind.EulerChannel, j, -1, c));
                }
                else
                {
                    foreach (int c in rotationChannels) dropped.Add(skeleton.ChannelName(c));
                }

                for (int axis = 0; axis < 3; axis++)
                {
                    int c = skeleton.PositionChannel(j, axis);
                    if (c < 0) continue;
                    if (j == motionRoot && axis != 1) continue; // the path: the target's own
                    if (!varies[c]) { dropped.Add(skeleton.ChannelName(c)); continue; }
                    string name = j == motionRoot ? joint.Name + ".height" : skeleton.ChannelName(c);
                    sources.Add(new DofSource(name, DofKind.Position, j, axis, c));
                }
            }

            var reference = new Quat[skeleton.JointCount];
            for (int j = 0; j < reference.Length; j++) reference[j] = Quat.Identity;
            var layout = new DofLayout(skeleton, mode, motionRoot, sources.ToArray(), reference, dropped.ToArray());
            if (mode == RotationMode.LogMap) ComputeReference(layout, clips, given, reference, rotationsOf);
            return layout;
        }

        /// <summary>
        /// Rebuilds a layout from DOF names (as stored in an SF set): "Joint.rx|ry|rz" rotation vectors, "Root.height", and
        /// channel names ("Joint.Zrotation", "Joint.Xposition").
        /// </summary>
        /// <exception cref="ArgumentException">A name does not match the skeleton.</exception>
        public static DofLayout FromNames(Skeleton skeleton, RotationMode mode, int motionRoot, string[] names, Quat[] reference)
        {
            var sources = new DofSource[names.Length];
            var used = new bool[skeleton.ChannelCount];
            for (int i = 0; i < names.Length; i++)
            {
                string name = names[i];
                // Names come from an SF set: messages give the name's JSON path there, and cut the name.
                string at = $"$.dofs[{i}].name: DOF '{Serialization.ErrorText.Cut(name)}'";
                int dot = name.LastIndexOf('.');
                if (dot <= 0) throw new ArgumentException($"{at} is not 'Joint.component'.", nameof(names));
                string jointName = name.Substring(0, dot), part = name.Substring(dot + 1);
                int j = skeleton.IndexOf(jointName);
                if (j < 0) throw new ArgumentException($"{at} names a joint the clip's skeleton lacks.", nameof(names));
                if (part.Length == 2 && part[0] == 'r' && part[1] >= 'x' && part[1] <= 'z')
                {
                    if (skeleton.RotationChannels(j).Length != 3) throw new ArgumentException($"{at} needs three rotation channels on its joint.", nameof(names));
                    sources[i] = new DofSource(name, DofKind.RotationVector, j, part[1] - 'x', -1);
                    continue;
                }
                if (part == "height")
                {
                    int c = skeleton.PositionChannel(j, 1);
                    if (c < 0) throw new ArgumentException($"{at} needs a Yposition channel on its joint.", nameof(names));
                    sources[i] = new DofSource(name, DofKind.Position, j, 1, c); used[c] = true;
                    continue;
                }
                int channel = -1;
                Joint joint = skeleton.Joints[j];
                for (int c = 0; c < joint.Channels.Length; c++)
                    if (joint.Channels[c].ToString() == part) channel = joint.FirstChannel + c;
                if (channel < 0) throw new ArgumentException($"{at}: its joint has no such channel in the clip.", nameof(names));
                used[channel] = true;
                ChannelKind kind = joint.Channels[channel - joint.FirstChannel];
                sources[i] = kind.IsRotation()
                    ? new DofSource(name, DofKind.EulerChannel, j, -1, channel)
                    : new DofSource(name, DofKind.Position, j, kind.Axis(), channel);
            }
            var dropped = new List<string>();
            return new DofLayout(skeleton, mode, motionRoot, sources, reference, dropped.ToArray());
        }

        /// <summary>The same layout with other reference rotations (those stored with an SF set).</summary>
        public DofLayout WithReference(Quat[] reference)
        {
            if (reference.Length != Skeleton.JointCount)
                throw new ArgumentException($"Expected {Skeleton.JointCount} reference rotations, got {reference.Length}.", nameof(reference));
            return new DofLayout(Skeleton, Mode, MotionRoot, Sources, reference, DroppedChannels);
        }

        // clips: as the motion root carries them (what the rotations are computed from); given: as passed to Create
        // (what kept rotations were made for).
        static void ComputeReference(DofLayout layout, IReadOnlyList<MotionClip> clips, IReadOnlyList<MotionClip> given, Quat[] reference,
            Func<int, DofLayout, JointRotations>? rotationsOf)
        {
            Skeleton skeleton = layout.Skeleton;
            var sums = new double[skeleton.JointCount * 4];
            var firsts = new Quat[skeleton.JointCount];
            var haveFirst = new bool[skeleton.JointCount];
            for (int c = 0; c < clips.Count; c++)
            {
                MotionClip clip = clips[c];
                JointRotations? rotations = rotationsOf?.Invoke(c, layout);
                if (rotations != null && !rotations.Fit(given[c], layout))
                    throw new ArgumentException($"The rotations given for clip {c} are not those of '{clip.Name}' for this layout.", nameof(rotationsOf));
                for (int f = 0; f < clip.FrameCount; f++)
                {
                    ReadOnlySpan<double> frame = clip.Frame(f);
                    for (int j = 0; j < skeleton.JointCount; j++)
                    {
                        Quat q = rotations != null ? rotations.At(f, j) : DofEncoder.HeadingFreeLocalRotation(layout, frame, j, out _);
                        if (!haveFirst[j]) { firsts[j] = q; haveFirst[j] = true; }
                        if (Quat.Dot(q, firsts[j]) < 0) q = q.Negated();
                        sums[j * 4] += q.W; sums[j * 4 + 1] += q.X; sums[j * 4 + 2] += q.Y; sums[j * 4 + 3] += q.Z;
                    }
                }
            }
            for (int j = 0; j < skeleton.JointCount; j++)
                reference[j] = new Quat(sums[j * 4], sums[j * 4 + 1], sums[j * 4 + 2], sums[j * 4 + 3]).Normalized();
        }

        static void MarkVaryingChannels(MotionClip clip, bool[] varies)
        {
            int channels = clip.ChannelCount;
            for (int c = 0; c < channels; c++)
            {
                if (varies[c]) continue;
                double first = clip.Values[c];
                for (int f = 1; f < clip.FrameCount; f++)
                    if (Math.Abs(clip.Values[f * channels + c] - first) > ConstantRange) { varies[c] = true; break; }
            }
        }

        static MotionClip[] ToArray(IReadOnlyList<MotionClip> clips)
        {
            var array = new MotionClip[clips.Count];
            for (int i = 0; i < array.Length; i++) array[i] = clips[i];
            return array;
        }

        static bool IsDistinct(ReadOnlySpan<int> axes) => axes.Length == 3 && axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2];
    }

    /// <summary>What a DOF measures.</summary>
    public enum DofKind
    {
        /// <summary>One component of a joint's log-map rotation vector relative to its reference, degrees.</summary>
        RotationVector,
        /// <summary>One Euler rotation channel, unwrapped, degrees.</summary>
        EulerChannel,
        /// <summary>A translation channel, cm (the motion root's height, or a varying non-root translation).</summary>
        Position,
    }

    /// <summary>Where one DOF comes from.</summary>
    public readonly struct DofSource
    {
        /// <summary>Creates a source.</summary>
        public DofSource(string name, DofKind kind, int joint, int axis, int channel)
        {
            Name = name; Kind = kind; Joint = joint; Axis = axis; Channel = channel;
        }

        /// <summary>DOF name, e.g. "Spine.rx", "Hips.height", "Spine.Zrotation".</summary>
        public string Name { get; }
        /// <summary>What the DOF measures.</summary>
        public DofKind Kind { get; }
        /// <summary>The joint it belongs to.</summary>
        public int Joint { get; }
        /// <summary>Component 0..2 for rotation vectors and positions, -1 otherwise.</summary>
        public int Axis { get; }
        /// <summary>The frame channel for Euler and position DOFs, -1 for rotation vectors.</summary>
        public int Channel { get; }
    }
}

using System;
using System.Collections.Generic;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>Converts between a <see cref="DofLayout"/> and the <see cref="SkeletonDescription"/> stored in SF sets.</summary>
    public static class SkeletonDescriptions
    {
        /// <summary>The description of a layout's skeleton, encoding and reference rotations.</summary>
        public static SkeletonDescription Describe(DofLayout layout)
        {
            Skeleton s = layout.Skeleton;
            var d = new SkeletonDescription
            {
                Joints = new string[s.JointCount],
                Parents = new int[s.JointCount],
                Channels = new string[s.JointCount][],
                Offsets = new double[s.JointCount][],
                Reference = new double[s.JointCount][],
                RotationMode = layout.Mode,
                MotionRoot = s.Joints[layout.MotionRoot].Name,
                CoordinateFrame = "bvh",
            };
            for (int j = 0; j < s.JointCount; j++)
            {
                Joint joint = s.Joints[j];
                d.Joints[j] = joint.Name;
                d.Parents[j] = joint.Parent;
                d.Channels[j] = Array.ConvertAll(joint.Channels, c => c.ToString());
                d.Offsets[j] = new[] { joint.Offset.X, joint.Offset.Y, joint.Offset.Z };
                Quat q = layout.Reference[j];
                d.Reference[j] = new[] { q.W, q.X, q.Y, q.Z };
            }
            return d;
        }

        /// <summary>
        /// The layout an SF set's DOF names describe, over a target's <paramref name="skeleton"/>: same joints, parents and
        /// channels required (the offsets may differ: another character with the same rig).
        /// </summary>
        /// <exception cref="ArgumentException">The skeletons do not match, or a DOF names a joint the skeleton lacks.</exception>
        public static DofLayout LayoutFor(SecondaryFeatureSet set, Skeleton skeleton)
        {
            SkeletonDescription d = set.Skeleton;
            if (d.Joints.Length != skeleton.JointCount)
                throw new ArgumentException($"$.skeleton.joints: the SF set's skeleton has {d.Joints.Length} joints, the clip's {skeleton.JointCount}.", nameof(skeleton));
            for (int j = 0; j < skeleton.JointCount; j++)
            {
                Joint joint = skeleton.Joints[j];
                // Messages name the set's JSON path: the caller knows the file, and names alone can agree while parents differ.
                if (joint.Name != d.Joints[j])
                    throw new ArgumentException($"$.skeleton.joints[{j}]: joint {j} is '{ErrorText.Cut(joint.Name)}' in the clip but '{ErrorText.Cut(d.Joints[j])}' in the SF set.", nameof(skeleton));
                if (joint.Parent != d.Parents[j])
                    throw new ArgumentException($"$.skeleton.parents[{j}]: joint {j} '{ErrorText.Cut(joint.Name)}' hangs from joint {joint.Parent} in the clip but from joint {d.Parents[j]} in the SF set.", nameof(skeleton));
                string[] channels = Array.ConvertAll(joint.Channels, c => c.ToString());
                if (string.Join(" ", channels) != string.Join(" ", d.Channels[j]))
                    throw new ArgumentException($"$.skeleton.channels[{j}]: joint '{ErrorText.Cut(joint.Name)}' has channels '{string.Join(" ", channels)}' in the clip but '{ErrorText.Cut(string.Join(" ", d.Channels[j]))}' in the SF set.", nameof(skeleton));
            }
            var names = new string[set.Dofs.Length];
            for (int i = 0; i < names.Length; i++) names[i] = set.Dofs[i].Name;
            int root = skeleton.IndexOf(d.MotionRoot);
            if (root < 0) throw new ArgumentException($"$.skeleton.motionRoot: the SF set's motion root '{ErrorText.Cut(d.MotionRoot)}' is not in the clip.", nameof(skeleton));
            return DofLayout.FromNames(skeleton, d.RotationMode, root, names, d.ReferenceQuats());
        }
    }
}

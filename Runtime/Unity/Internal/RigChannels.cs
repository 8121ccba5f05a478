using System;
using System.Collections.Generic;
using MotionStyle.Core.Playback;
using UnityEngine;
using UnityEngine.Animations;

namespace MotionStyle.Internal
{
    /// <summary>
    /// Which of the sets' DOFs drive something on this rig, resolved once at bind time: the union of their names
    /// that are humanoid muscles (humanoid rigs) or rotation components of bones found under the animator
    /// (generic rigs), plus the root height, and what each channel drives.
    /// </summary>
    sealed class RigChannels
    {
        public string[] Names = Array.Empty<string>();
        public MuscleHandle[] Muscles = Array.Empty<MuscleHandle>();
        public Transform[] Bones = Array.Empty<Transform>();
        public int[] BoneChannels = Array.Empty<int>();
        public Quaternion[] BoneReferences = Array.Empty<Quaternion>();
        /// <summary>The channel of the root-height DOF ("RootT.y" on humanoids, "joint.height" on generic rigs), or -1.</summary>
        public int HeightChannel = -1;
        /// <summary>Generic rigs: the bone whose local height the root-height channel moves (null on humanoids).</summary>
        public Transform HeightBone;
        /// <summary>DOFs (counted over every set) that bind to nothing on this rig.</summary>
        public int UnboundDofs;

        public static RigChannels Build(Animator animator, IReadOnlyList<StyleFeatureSet> sets, bool humanoid)
        {
            var names = new List<string[]>(sets.Count);
            var buffer = new List<string>();
            foreach (StyleFeatureSet set in sets)
            {
                set.GetDofNames(buffer);
                names.Add(buffer.ToArray());
            }
            var result = humanoid ? Human(names) : Generic(animator.transform, names, sets);
            foreach (string[] n in names)
                foreach (int c in DofNames.Map(n, result.Names))
                    if (c < 0) result.UnboundDofs++;
            return result;
        }

        // Sets name muscles as HumanTrait.MuscleName does ("Left Index 1 Stretched"); MuscleHandle.name is native and
        // may give the clip-attribute form of finger muscles ("LeftHand.Index.1 Stretched"). Both are keyed by the
        // muscle name, through the one mapping there is (HumanoidCurveNames), so either form binds.
        internal static RigChannels Human(List<string[]> names)
        {
            var handles = new MuscleHandle[MuscleHandle.muscleHandleCount];
            MuscleHandle.GetMuscleHandles(handles);
            var byName = new Dictionary<string, MuscleHandle>(handles.Length, StringComparer.Ordinal);
            foreach (MuscleHandle h in handles)
            {
                string muscle = HumanoidMuscleNames.MuscleNameOf(h.name);
                if (!byName.ContainsKey(muscle)) byName.Add(muscle, h);
            }
            // The root height is played as the body's height (AnimationHumanStream.bodyLocalPosition), not as a muscle.
            var result = new RigChannels { Names = DofNames.Union(names, n => byName.ContainsKey(n) || n == DofNames.HumanoidRootHeight) };
            result.Muscles = new MuscleHandle[result.Names.Length];
            for (int c = 0; c < result.Names.Length; c++)
            {
                if (result.Names[c] == DofNames.HumanoidRootHeight) { result.HeightChannel = c; continue; }
                result.Muscles[c] = byName[result.Names[c]];
            }
            return result;
        }

        static RigChannels Generic(Transform root, List<string[]> names, IReadOnlyList<StyleFeatureSet> sets)
        {
            var found = new Dictionary<string, Transform>(StringComparer.Ordinal);
            Transform Resolve(string joint)
            {
                if (!found.TryGetValue(joint, out Transform t))
                {
                    t = joint.IndexOf('/') >= 0 ? root.Find(joint) : FindByName(root, joint);
                    found.Add(joint, t);
                }
                return t;
            }
            bool Bindable(string dof) => DofNames.TryParseRotation(dof, out string joint, out _) ? Resolve(joint) != null
                : TryParseHeight(dof, out string heightJoint) && Resolve(heightJoint) != null;

            var result = new RigChannels { Names = DofNames.Union(names, Bindable) };
            var bones = new List<Transform>();
            var channels = new List<int>();
            var references = new List<Quaternion>();
            var boneOfJoint = new Dictionary<string, int>(StringComparer.Ordinal);
            for (int c = 0; c < result.Names.Length; c++)
            {
                if (TryParseHeight(result.Names[c], out string heightJoint))
                {
                    result.HeightChannel = c;
                    result.HeightBone = Resolve(heightJoint);
                    continue;
                }
                DofNames.TryParseRotation(result.Names[c], out string joint, out int axis);
                if (!boneOfJoint.TryGetValue(joint, out int b))
                {
                    b = bones.Count;
                    boneOfJoint.Add(joint, b);
                    bones.Add(Resolve(joint));
                    channels.Add(-1); channels.Add(-1); channels.Add(-1);
                    references.Add(ReferenceOf(joint, sets));
                }
                channels[b * 3 + axis] = c;
            }
            result.Bones = bones.ToArray();
            result.BoneChannels = channels.ToArray();
            result.BoneReferences = references.ToArray();
            return result;
        }

        // Sets that share a bone should share its reference; the first set listing the joint decides.
        static Quaternion ReferenceOf(string joint, IReadOnlyList<StyleFeatureSet> sets)
        {
            foreach (StyleFeatureSet set in sets)
                if (set.TryGetReferenceRotation(joint, out double w, out double x, out double y, out double z))
                    return set.IsBvhFrame
                        ? new Quaternion((float)x, (float)-y, (float)-z, (float)w) // BVH is right-handed: mirror as FrameMirror does
                        : new Quaternion((float)x, (float)y, (float)z, (float)w);
            return Quaternion.identity;
        }

        // "joint.height": the motion root's height (the generic encoding's and the BVH layout's name for it).
        static bool TryParseHeight(string dof, out string joint)
        {
            const string suffix = ".height";
            bool ok = dof.EndsWith(suffix, StringComparison.Ordinal) && dof.Length > suffix.Length;
            joint = ok ? dof.Substring(0, dof.Length - suffix.Length) : null;
            return ok;
        }

        static Transform FindByName(Transform parent, string name)
        {
            if (parent.name == name) return parent;
            for (int i = 0; i < parent.childCount; i++)
            {
                Transform t = FindByName(parent.GetChild(i), name);
                if (t != null) return t;
            }
            return null;
        }
    }
}

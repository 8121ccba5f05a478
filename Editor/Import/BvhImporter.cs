using System;
using System.IO;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using UnityEditor;
using UnityEditor.AssetImporters;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Imports <c>.bvh</c> motion capture files as a prefab (a root object named after the file, with an
    /// <see cref="Animator"/> whose generic Avatar (a sub-asset, root motion from the moving root joint) is built from the
    /// hierarchy, and one child GameObject per joint, named after it, at its OFFSET) and a generic
    /// <see cref="AnimationClip"/> of the take (local position curves where the positions move, local rotation curves
    /// for every rotated joint). BVH's right-handed centimetres become Unity's left-handed metres by mirroring X; the
    /// conversion is Core's <see cref="BvhClipConversion"/>. A malformed file is an import error naming its line.
    /// </summary>
    [ScriptedImporter(2, "bvh")] // 2: the prefab gets a generic Avatar (re-imports BVH files imported before)
    public sealed class BvhImporter : ScriptedImporter
    {
        /// <summary>Smallest <see cref="Scale"/>.</summary>
        public const float MinScale = 1e-6f;

        [SerializeField, Min(MinScale), Tooltip("Scale from BVH units to metres: 0.01 for centimetre files (most), 1 for metre files.")]
        float m_Scale = (float)BvhClipConversion.DefaultScale;
        [SerializeField, Tooltip("Mark the clip to loop (Loop Time), as a walk played by a Style Player should.")]
        bool m_LoopTime = true;

        /// <summary>Scale from BVH units to metres (0.01 for centimetres), at least <see cref="MinScale"/>.</summary>
        public float Scale
        {
            get => m_Scale;
            set => m_Scale = ValidScale(value);
        }

        /// <summary>Whether the imported clip loops.</summary>
        public bool LoopTime
        {
            get => m_LoopTime;
            set => m_LoopTime = value;
        }

        /// <inheritdoc/>
        public override void OnImportAsset(AssetImportContext ctx)
        {
            string name = Path.GetFileNameWithoutExtension(ctx.assetPath);
            BvhClipConversion conversion;
            try
            {
                MotionClip motion = BvhReader.Parse(File.ReadAllText(ctx.assetPath), ctx.assetPath, name);
                conversion = BvhClipConversion.Convert(motion, ValidScale(m_Scale));
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                ctx.LogImportError($"Could not read '{ctx.assetPath}': {e.Message}");
                return;
            }
            catch (MotionFormatException e)
            {
                // The message is "file:line: problem".
                ctx.LogImportError(e.Message);
                return;
            }

            GameObject root = BuildHierarchy(name, conversion);
            AnimationClip clip = BuildClip(name, conversion, m_LoopTime);
            Avatar avatar = BuildAvatar(name, root, conversion);
            ctx.AddObjectToAsset("root", root);
            ctx.AddObjectToAsset("clip", clip);
            if (avatar != null) ctx.AddObjectToAsset("avatar", avatar);
            ctx.SetMainObject(root);
        }

        // At least MinScale; NaN and infinity (a hand-edited .meta) become MinScale and 0.01.
        static float ValidScale(float scale) =>
            float.IsInfinity(scale) ? (float)BvhClipConversion.DefaultScale : scale > MinScale ? scale : MinScale;

        static GameObject BuildHierarchy(string name, BvhClipConversion conversion)
        {
            var root = new GameObject(name);
            root.AddComponent<Animator>();
            var transforms = new Transform[conversion.Joints.Count];
            for (int j = 0; j < transforms.Length; j++)
            {
                BvhJointCurves joint = conversion.Joints[j];
                Transform t = new GameObject(joint.Name).transform;
                t.SetParent(joint.Parent < 0 ? root.transform : transforms[joint.Parent], false);
                t.localPosition = ToVector3(joint.RestPosition);
                t.localRotation = Quaternion.identity;
                transforms[j] = t;
            }
            return root;
        }

        // A generic Avatar, so the prefab's Animator binds its hierarchy as every imported model's does (stream handles
        // resolve against the avatar's skeleton) and the clip streams root motion: the root-motion node is the first
        // joint whose position moves (the BVH root, usually Hips), as Unity's importer picks a generic rig's root node.
        static Avatar BuildAvatar(string name, GameObject root, BvhClipConversion conversion)
        {
            string motionNode = "";
            foreach (BvhJointCurves joint in conversion.Joints)
                if (joint.HasPositions) { motionNode = joint.Name; break; }
            Avatar avatar = AvatarBuilder.BuildGenericAvatar(root, motionNode);
            if (avatar == null || !avatar.isValid) return null; // the prefab still imports; a StylePlayer then binds without one
            avatar.name = name + "Avatar";
            root.GetComponent<Animator>().avatar = avatar;
            return avatar;
        }

        static AnimationClip BuildClip(string name, BvhClipConversion conversion, bool loop)
        {
            var clip = new AnimationClip { name = name, frameRate = (float)conversion.FrameRate };
            foreach (BvhJointCurves joint in conversion.Joints)
            {
                if (joint.HasPositions)
                    for (int axis = 0; axis < 3; axis++)
                        clip.SetCurve(joint.Path, typeof(Transform), BvhJointCurves.PositionProperties[axis],
                            CurveWriting.FromSamples(joint.PositionKeys(axis), conversion.FrameRate));
                if (joint.HasRotations)
                    for (int component = 0; component < 4; component++)
                        clip.SetCurve(joint.Path, typeof(Transform), BvhJointCurves.RotationProperties[component],
                            CurveWriting.FromSamples(joint.RotationKeys(component), conversion.FrameRate));
            }
            AnimationClipSettings settings = AnimationUtility.GetAnimationClipSettings(clip);
            settings.loopTime = loop;
            AnimationUtility.SetAnimationClipSettings(clip, settings);
            return clip;
        }

        static Vector3 ToVector3(Vec3 v) => new Vector3((float)v.X, (float)v.Y, (float)v.Z);
    }
}

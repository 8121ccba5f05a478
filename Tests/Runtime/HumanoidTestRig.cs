using System.Collections.Generic;
using UnityEngine;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>
    /// A humanoid built in code: the 15 bones a human Avatar requires (and toes) in a T-pose, a human Avatar from
    /// <see cref="AvatarBuilder.BuildHumanAvatar"/>, root motion on, playing <see cref="TestClipAssets.HumanWalk"/>.
    /// Every StylePlayer test before this one used a generic rig; the humanoid is the rig most NPCs have.
    /// </summary>
    sealed class HumanoidTestRig : System.IDisposable
    {
        public readonly GameObject Root;
        public readonly Animator Animator;
        public readonly StylePlayer Player;
        readonly List<(Transform bone, string human)> m_Bones = new List<(Transform, string)>();

        public HumanoidTestRig()
        {
            Root = new GameObject("Humanoid");
            Root.SetActive(false);
            Transform hips = Bone("Hips", Root.transform, new Vector3(0f, 1f, 0f), "Hips");
            Transform spine = Bone("Spine", hips, new Vector3(0f, 0.12f, 0f), "Spine");
            Transform chest = Bone("Chest", spine, new Vector3(0f, 0.15f, 0f), "Chest");
            Transform neck = Bone("Neck", chest, new Vector3(0f, 0.2f, 0f), "Neck");
            Bone("Head", neck, new Vector3(0f, 0.1f, 0f), "Head");
            foreach ((string side, float x) in new[] { ("Left", -1f), ("Right", 1f) })
            {
                Transform upperArm = Bone(side + "Arm", chest, new Vector3(0.18f * x, 0.15f, 0f), side + "UpperArm");
                Transform lowerArm = Bone(side + "ForeArm", upperArm, new Vector3(0.28f * x, 0f, 0f), side + "LowerArm");
                Bone(side + "Hand", lowerArm, new Vector3(0.25f * x, 0f, 0f), side + "Hand");
                Transform upperLeg = Bone(side + "UpLeg", hips, new Vector3(0.1f * x, -0.05f, 0f), side + "UpperLeg");
                Transform lowerLeg = Bone(side + "Leg", upperLeg, new Vector3(0f, -0.43f, 0.02f), side + "LowerLeg");
                Transform foot = Bone(side + "Foot", lowerLeg, new Vector3(0f, -0.43f, -0.02f), side + "Foot");
                Bone(side + "ToeBase", foot, new Vector3(0f, -0.07f, 0.12f), side + "Toes");
            }
            Animator = Root.AddComponent<Animator>();
            Animator.avatar = AvatarBuilder.BuildHumanAvatar(Root, Description());
            Animator.applyRootMotion = true;
            Player = Root.AddComponent<StylePlayer>();
            Player.NeutralClip = TestClipAssets.Load(TestClipAssets.HumanWalk);
            // The test walk glides: its legs keep their rest pose while the body travels, so the root skate removal would
            // take the travel out (StylePlayerRootSkateTests checks that); the travel tests measure the root motion alone.
            Player.RemoveRootSkate = false;
        }

        Transform Bone(string name, Transform parent, Vector3 localPosition, string human)
        {
            var t = new GameObject(name).transform;
            t.SetParent(parent, false);
            t.localPosition = localPosition;
            m_Bones.Add((t, human));
            return t;
        }

        HumanDescription Description()
        {
            var human = new HumanBone[m_Bones.Count];
            var skeleton = new SkeletonBone[m_Bones.Count + 1];
            skeleton[0] = new SkeletonBone { name = Root.name, position = Vector3.zero, rotation = Quaternion.identity, scale = Root.transform.localScale };
            for (int i = 0; i < m_Bones.Count; i++)
            {
                (Transform bone, string name) = m_Bones[i];
                human[i] = new HumanBone { boneName = bone.name, humanName = name };
                human[i].limit.useDefaultValues = true;
                skeleton[i + 1] = new SkeletonBone { name = bone.name, position = bone.localPosition, rotation = bone.localRotation, scale = bone.localScale };
            }
            return new HumanDescription { human = human, skeleton = skeleton };
        }

        public void Enable() => Root.SetActive(true);

        public void Dispose() => Object.Destroy(Root);
    }
}

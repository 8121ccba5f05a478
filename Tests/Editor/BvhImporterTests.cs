using System.IO;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Core.Motion;
using MotionStyle.Editor;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace MotionStyle.Tests
{
    /// <summary>EditMode tests of <see cref="BvhImporter"/> on a clip shipped with the package.</summary>
    public class BvhImporterTests
    {
        const string ClipFile = "dataset-2_walk_normal_001.bvh";
        // 273 frames at 30 Hz: 272 / 30 s; float keys.
        const float LengthTolerance = 1e-4f;

        // Unity resolves the virtual Packages/ path to wherever the package lives (embedded, local or cache).
        static string ShippedClip => Path.GetFullPath("Packages/com.motionstyle.features/Samples~/NpcWalkStyling/Clips/" + ClipFile);

        string m_AssetPath;

        [SetUp]
        public void SetUp()
        {
            string folder = EditorTestClips.CreateScratchFolder();
            m_AssetPath = folder + "/" + ClipFile;
            File.Copy(ShippedClip, Path.GetFullPath(m_AssetPath), true);
            AssetDatabase.ImportAsset(m_AssetPath);
        }

        [TearDown]
        public void TearDown() => EditorTestClips.DeleteScratchFolder();

        [Test]
        public void ShippedBvh_ImportsAClip_WithTheTakesLength_AndOneCurvePerAnimatedChannel()
        {
            var clip = AssetDatabase.LoadAssetAtPath<AnimationClip>(m_AssetPath);
            Assert.That(clip, Is.Not.Null, "the import made no clip");
            Assert.AreEqual("dataset-2_walk_normal_001", clip.name);
            Assert.AreEqual(30f, clip.frameRate, 1e-6f);
            Assert.AreEqual(272f / 30f, clip.length, LengthTolerance);
            Assert.That(clip.isLooping, "Loop Time is on by default");
            // Hips' positions (3) and the rotations of all 22 joints (4 each); Core says the same.
            BvhClipConversion expected = BvhClipConversion.Convert(BvhReader.ReadFile(ShippedClip));
            Assert.AreEqual(3 + 22 * 4, expected.CurveCount);
            Assert.AreEqual(expected.CurveCount, AnimationUtility.GetCurveBindings(clip).Length);
        }

        [Test]
        public void ShippedBvh_ImportsAHierarchy_WithAnAnimator_AndJointsAtTheirMirroredOffsets()
        {
            var root = AssetDatabase.LoadMainAssetAtPath(m_AssetPath) as GameObject;
            Assert.That(root, Is.Not.Null, "the main object is not a GameObject");
            Assert.That(root.GetComponent<Animator>(), Is.Not.Null);
            Transform hips = root.transform.Find("joint_Root/Hips");
            Assert.That(hips, Is.Not.Null);
            // OFFSET -0.726466 93.3139 -2.00062 cm -> (0.00726466, 0.933139, -0.0200062) m.
            Assert.AreEqual(0.00726466f, hips.localPosition.x, 1e-6f);
            Assert.AreEqual(0.933139f, hips.localPosition.y, 1e-6f);
            Assert.AreEqual(-0.0200062f, hips.localPosition.z, 1e-6f);
            Assert.That(root.transform.Find("joint_Root/Hips/UpperLeg_L/LowerLeg_L/Foot_L/Toes_L"), Is.Not.Null);
        }

        [Test]
        public void ShippedBvh_ImportsAGenericAvatar_TheAnimatorUses()
        {
            // Before the fix the prefab's Animator had no Avatar (the path the NPC sample drives, and no root motion).
            var root = AssetDatabase.LoadMainAssetAtPath(m_AssetPath) as GameObject;
            Avatar avatar = root.GetComponent<Animator>().avatar;
            Assert.That(avatar, Is.Not.Null, "the Animator has an Avatar");
            Assert.That(avatar.isValid, Is.True);
            Assert.That(avatar.isHuman, Is.False, "generic: the curves are Transform curves");
            Assert.AreEqual("dataset-2_walk_normal_001Avatar", avatar.name);
            Assert.AreSame(avatar, AssetDatabase.LoadAssetAtPath<Avatar>(m_AssetPath), "a sub-asset of the import, not a scene object");
        }
    }
}

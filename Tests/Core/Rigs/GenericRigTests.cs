#nullable enable
using System;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Core.Tests.Rigs
{
    public class GenericRigTests
    {
        const double Tight = 1e-12;
        const double Rotation = 1e-9; // quaternion algebra in doubles
        const double Degrees = 180 / Math.PI;

        [TestCase("", "", 0, null)]
        [TestCase("Hips", "Hips", 1, "")]
        [TestCase("Hips/Spine/Chest", "Chest", 3, "Hips/Spine")]
        public void BonePaths_SplitLikeTransformPaths(string path, string leaf, int depth, string? parent)
        {
            Assert.AreEqual(leaf, GenericBonePaths.LeafName(path));
            Assert.AreEqual(depth, GenericBonePaths.Depth(path));
            Assert.AreEqual(parent, GenericBonePaths.ParentPath(path));
        }

        [TestCase("Hips", "Hips/Spine", true)]
        [TestCase("", "Hips", true)]
        [TestCase("Hips", "Hips", false)]
        [TestCase("Hips", "HipsExtra/Spine", false)]
        public void Ancestry_RespectsSegments(string ancestor, string path, bool expected)
        {
            Assert.AreEqual(expected, GenericBonePaths.IsAncestorOf(ancestor, path));
        }

        [TestCase("Hips/Spine", 2, "Hips/Spine.rz")]
        [TestCase("", 0, "(root).rx")]
        public void DofNames_RoundTrip(string path, int component, string name)
        {
            Assert.AreEqual(name, GenericBonePaths.RotationDofName(path, component));
            Assert.That(GenericBonePaths.TryParseDofName(name, out string p, out int c), Is.True);
            Assert.AreEqual(path, p);
            Assert.AreEqual(component, c);
        }

        [Test]
        public void BonesWithDotsInTheirNames_ParseAtTheLastDot()
        {
            Assert.That(GenericBonePaths.TryParseDofName("Armature/thigh.L.height", out string p, out int c), Is.True);
            Assert.AreEqual("Armature/thigh.L", p);
            Assert.AreEqual(-1, c);
            Assert.That(GenericBonePaths.TryParseDofName("Left Arm Down-Up", out _, out _), Is.False);
        }

        [TestCase("m_LocalRotation.w", RotationFamily.Quaternion, 3)]
        [TestCase("localRotation.x", RotationFamily.Quaternion, 0)]
        [TestCase("localEulerAnglesRaw.z", RotationFamily.Euler, 2)]
        [TestCase("localEulerAnglesBaked.y", RotationFamily.Euler, 1)]
        public void RotationProperties_AreRecognised(string property, RotationFamily family, int component)
        {
            Assert.That(RotationCurves.TryParseProperty(property, out RotationFamily f, out int c), Is.True);
            Assert.AreEqual(family, f);
            Assert.AreEqual(component, c);
        }

        [TestCase("m_LocalPosition.x")]
        [TestCase("localEulerAnglesRaw.w")]
        [TestCase("m_LocalRotation")]
        [TestCase("blendShape.Smile")]
        public void OtherProperties_AreNotRotations(string property)
        {
            Assert.That(RotationCurves.TryParseProperty(property, out _, out _), Is.False);
        }

        [Test]
        public void Grouping_PutsParentsFirst_AndPrefersQuaternions()
        {
            var curves = new[]
            {
                new TransformCurve("Hips/Spine", "localEulerAnglesRaw.x"),
                new TransformCurve("Hips/Spine", "localEulerAnglesRaw.y"),
                new TransformCurve("Hips/Spine", "localEulerAnglesRaw.z"),
                new TransformCurve("Hips", "m_LocalRotation.x"),
                new TransformCurve("Hips", "m_LocalRotation.y"),
                new TransformCurve("Hips", "m_LocalRotation.z"),
                new TransformCurve("Hips", "m_LocalRotation.w"),
                new TransformCurve("Hips", "localEulerAnglesRaw.x"),
                new TransformCurve("Hips/LeftUpLeg", "m_LocalRotation.x"),
                new TransformCurve("Hips", "m_LocalPosition.y"),
            };
            BoneRotationCurves[] groups = RotationCurves.Group(curves);
            Assert.AreEqual(3, groups.Length);
            Assert.AreEqual("Hips", groups[0].Path);
            Assert.AreEqual(RotationFamily.Quaternion, groups[0].Family);
            Assert.That(groups[0].IsComplete, Is.True);
            Assert.AreEqual("Hips/LeftUpLeg", groups[1].Path);
            Assert.That(groups[1].IsComplete, Is.False);
            Assert.AreEqual("Hips/Spine", groups[2].Path);
            Assert.AreEqual(RotationFamily.Euler, groups[2].Family);
            Assert.AreEqual("Hips", RotationCurves.RootHeightPath(curves));
        }

        [Test]
        public void UnityEuler_AppliesZThenXThenY()
        {
            // Quaternion.Euler(0, 90, 0) * forward = right; Quaternion.Euler(90, 90, 0) * forward = down (x first, then y).
            AssertVector(new Vec3(1, 0, 0), RotationCurves.EulerToQuat(0, 90, 0).Rotate(new Vec3(0, 0, 1)));
            AssertVector(new Vec3(0, -1, 0), RotationCurves.EulerToQuat(90, 90, 0).Rotate(new Vec3(0, 0, 1)));
            // z before x: Euler(90, 0, 90) * right = z90 takes right to up, x90 takes up to forward.
            AssertVector(new Vec3(0, 0, 1), RotationCurves.EulerToQuat(90, 0, 90).Rotate(new Vec3(1, 0, 0)));
        }

        [Test]
        public void RotationVectors_AreContinuous_WhenQuaternionSignsFlip()
        {
            var q = new Quat[20];
            for (int f = 0; f < q.Length; f++)
            {
                Quat r = Quat.FromAxisAngle(new Vec3(0, 1, 0), 0.1 * f);
                q[f] = f % 2 == 0 ? r : r.Negated(); // same rotations, alternating signs, as curves often store them
            }
            double[][] v = GenericDofEncoding.ToRotationVectors(q, Quat.Identity);
            for (int f = 0; f < q.Length; f++)
            {
                Assert.AreEqual(0.1 * f * Degrees, v[1][f], Rotation, $"frame {f}");
                Assert.AreEqual(0.0, v[0][f], Rotation);
            }
        }

        [Test]
        public void RotationVectors_AreMeasuredFromTheReference()
        {
            Quat reference = RotationCurves.EulerToQuat(10, 20, 30);
            Quat offset = Quat.FromAxisAngle(new Vec3(1, 0, 0), 0.3);
            double[][] v = GenericDofEncoding.ToRotationVectors(new[] { reference * offset }, reference);
            Assert.AreEqual(0.3 * Degrees, v[0][0], Rotation);
            Assert.AreEqual(0.0, v[1][0], Rotation);
            Assert.AreEqual(0.0, v[2][0], Rotation);
        }

        [Test]
        public void EncodeThenDecode_GivesTheRotationsBack()
        {
            var rng = new Random(7);
            string[] bones = { "Hips", "Hips/LeftUpLeg", "Hips/Spine/LeftShoulder" };
            var rot = new Quat[bones.Length][];
            for (int b = 0; b < bones.Length; b++)
            {
                rot[b] = new Quat[30];
                for (int f = 0; f < 30; f++)
                    rot[b][f] = RotationCurves.EulerToQuat(40 * Math.Sin(0.2 * f + b), 170 * rng.NextDouble(), -30 + f);
            }
            var clip = new BoneRotationSet("c", 30, bones, rot, "Hips", new double[30]);
            var refs = GenericDofEncoding.FirstFrameRotations(clip);
            refs["Hips"] = RotationCurves.EulerToQuat(0, 90, 0);
            DofMatrix m = GenericDofEncoding.Encode(clip, refs, BodyPartWeights.Gait());
            Assert.AreEqual(3 * bones.Length + 1, m.DofCount);
            Assert.AreEqual("Hips.height", m.Names[m.DofCount - 1]);
            Assert.AreEqual(2.0, m.Weights[m.IndexOf("Hips/LeftUpLeg.rx")], 0.0, "thighs weigh 2");
            Assert.AreEqual(2.0, m.Weights[m.IndexOf("Hips/Spine/LeftShoulder.rz")], 0.0, "shoulders weigh 2");
            var back = GenericDofEncoding.Decode(m, refs, out var heights);
            Assert.That(heights.ContainsKey("Hips"), Is.True);
            for (int b = 0; b < bones.Length; b++)
                for (int f = 0; f < 30; f++)
                    Assert.AreEqual(0.0, Quat.AngleBetween(rot[b][f], back[bones[b]][f]), 1e-7, $"{bones[b]} frame {f}");
        }

        [Test]
        public void Skeleton_ListsBonesWithTheirNearestListedAncestor_AndReferences()
        {
            var refs = new System.Collections.Generic.Dictionary<string, Quat> { ["Hips"] = RotationCurves.EulerToQuat(0, 90, 0) };
            var s = GenericDofEncoding.Describe(new[] { "Hips", "Hips/Spine/Chest", "Hips/LeftUpLeg" }, refs, "Hips");
            CollectionAssert.AreEqual(new[] { -1, 0, 0 }, s.Parents, "Chest's parent Spine is not listed: Hips is its nearest listed ancestor");
            Assert.AreEqual(Math.Sqrt(0.5), s.Reference[0][0], 1e-12);
            CollectionAssert.AreEqual(new[] { 1.0, 0, 0, 0 }, s.Reference[1]);
            var back = GenericDofEncoding.ReferencesOf(s);
            Assert.AreEqual(0.0, Quat.AngleBetween(refs["Hips"], back["Hips"]), 1e-12);
            Assert.Throws<ArgumentException>(() => GenericDofEncoding.Describe(new[] { "Hips/Spine", "Hips" }, null, null));
        }

        [Test]
        public void BoneRotationSet_RejectsTracksOfDifferentLengths()
        {
            Assert.Throws<ArgumentException>(() => new BoneRotationSet("c", 30, new[] { "a", "b" }, new[] { new Quat[3], new Quat[4] }));
        }

        static void AssertVector(Vec3 expected, Vec3 actual)
        {
            Assert.AreEqual(expected.X, actual.X, Rotation, "x");
            Assert.AreEqual(expected.Y, actual.Y, Rotation, "y");
            Assert.AreEqual(expected.Z, actual.Z, Rotation, "z");
        }
    }
}

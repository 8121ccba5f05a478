using MotionStyle.Editor;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Tests
{
    /// <summary>EditMode: sampling generated clips gives their curve values back.</summary>
    public class ClipSamplingTests
    {
        const double FloatCurve = 1e-5; // curves hold floats
        const double Degrees = 1e-3;    // rotations through float quaternion curves

        AnimationClip m_Clip;

        [TearDown]
        public void TearDown()
        {
            if (m_Clip != null) Object.DestroyImmediate(m_Clip);
        }

        [Test]
        public void Humanoid_SamplingGivesTheMuscleCurvesBack_AtTheAnalysisRate()
        {
            m_Clip = new AnimationClip();
            AnimationUtility.SetEditorCurve(m_Clip, EditorCurveBinding.FloatCurve("", typeof(Animator), "Left Upper Leg Front-Back"), AnimationCurve.Linear(0, 0, 1, 0.5f));
            AnimationUtility.SetEditorCurve(m_Clip, EditorCurveBinding.FloatCurve("", typeof(Animator), "LeftHand.Index.1 Stretched"), AnimationCurve.Linear(0, -1, 1, 1));
            AnimationUtility.SetEditorCurve(m_Clip, EditorCurveBinding.FloatCurve("", typeof(Animator), "RootT.y"), AnimationCurve.Linear(0, 1, 1, 1));

            SampledClip s = ClipSampler.SampleHumanoid(m_Clip, ClipSampler.HumanoidLayout(BodyPartWeights.Gait(), true), 60);

            Assert.AreEqual(61, s.Dofs.FrameCount, "1 s at 60 Hz");
            Assert.AreEqual(HumanTrait.MuscleCount + 1, s.Dofs.DofCount, "every muscle Unity lists, plus the root height");
            int leg = s.Dofs.IndexOf("Left Upper Leg Front-Back");
            Assert.AreEqual(0.25, s.Dofs.Signals[leg][30], FloatCurve);
            Assert.AreEqual(0.5, s.Dofs.Signals[leg][60], FloatCurve);
            Assert.AreEqual(2.0, s.Dofs.Weights[leg], 0.0, "thighs weigh 2");
            int finger = s.Dofs.IndexOf("Left Index 1 Stretched");
            Assert.That(finger, Is.GreaterThanOrEqualTo(0), "the finger DOF carries HumanTrait's muscle name");
            Assert.AreEqual(0.0, s.Dofs.Signals[finger][30], FloatCurve, "read from the clip's 'LeftHand.Index.1 Stretched' curve");
            Assert.AreEqual(1.0, s.Dofs.Signals[finger][60], FloatCurve);
            Assert.AreEqual(0.0, s.Dofs.Weights[finger], 0.0, "fingers weigh 0");
            Assert.AreEqual(1.0, s.Dofs.Signals[s.Dofs.IndexOf("RootT.y")][45], FloatCurve);
        }

        [Test]
        public void Generic_SamplingGivesBoneRotationsBack_AsDegreesFromTheFirstFrame()
        {
            m_Clip = new AnimationClip();
            // Hips: quaternion curves turning 0 -> 90 degrees about y over 1 s (component-wise keys, normalised by the sampler).
            float s45 = (float)System.Math.Sqrt(0.5);
            SetRotation("Hips", "m_LocalRotation.x", 0, 0);
            SetRotation("Hips", "m_LocalRotation.y", 0, s45);
            SetRotation("Hips", "m_LocalRotation.z", 0, 0);
            SetRotation("Hips", "m_LocalRotation.w", 1, s45);
            // Spine: Euler curves 0 -> 30 degrees about x.
            SetRotation("Hips/Spine", "localEulerAnglesRaw.x", 0, 30);
            SetRotation("Hips/Spine", "localEulerAnglesRaw.y", 0, 0);
            SetRotation("Hips/Spine", "localEulerAnglesRaw.z", 0, 0);

            SampledClip s = ClipSampler.SampleGeneric(m_Clip, 60, BodyPartWeights.Gait(), true, null);

            Assert.AreEqual(6, s.Dofs.DofCount);
            Assert.AreEqual(0.0, s.Dofs.Signals[s.Dofs.IndexOf("Hips.ry")][0], Degrees);
            Assert.AreEqual(45.0, s.Dofs.Signals[s.Dofs.IndexOf("Hips.ry")][30], Degrees, "the normalised midpoint of the two keys");
            Assert.AreEqual(90.0, s.Dofs.Signals[s.Dofs.IndexOf("Hips.ry")][60], Degrees);
            Assert.AreEqual(30.0, s.Dofs.Signals[s.Dofs.IndexOf("Hips/Spine.rx")][60], Degrees);
            Assert.AreEqual(15.0, s.Dofs.Signals[s.Dofs.IndexOf("Hips/Spine.rx")][30], Degrees);
        }

        [Test]
        public void ClipWithoutMuscles_IsRejected_AsHumanoid()
        {
            m_Clip = EditorTestClips.Broken("Broken");
            var e = Assert.Throws<System.ArgumentException>(() => ClipSampler.SampleHumanoid(m_Clip, ClipSampler.HumanoidLayout(BodyPartWeights.Gait(), true), 60));
            StringAssert.Contains("no humanoid muscle curves", e.Message);
        }

        void SetRotation(string path, string property, float start, float end) =>
            AnimationUtility.SetEditorCurve(m_Clip, EditorCurveBinding.FloatCurve(path, typeof(Transform), property), AnimationCurve.Linear(0, start, 1, end));
    }
}

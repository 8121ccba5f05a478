using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Rigs;
using NUnit.Framework;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Core.Tests.Rigs
{
    public class GaitWeightPresetTests
    {
        // The paper's gait weights: thighs and shoulders 2, hands and feet 1, toes and fingers 0, others 1.
        [TestCase(BodyPart.UpperLeg, 2.0)]
        [TestCase(BodyPart.Shoulder, 2.0)]
        [TestCase(BodyPart.UpperArm, 2.0)]
        [TestCase(BodyPart.Hand, 1.0)]
        [TestCase(BodyPart.Foot, 1.0)]
        [TestCase(BodyPart.Toes, 0.0)]
        [TestCase(BodyPart.Fingers, 0.0)]
        [TestCase(BodyPart.Torso, 1.0)]
        [TestCase(BodyPart.LowerLeg, 1.0)]
        [TestCase(BodyPart.Forearm, 1.0)]
        [TestCase(BodyPart.Head, 1.0)]
        [TestCase(BodyPart.Root, 1.0)]
        public void GaitPreset_FollowsThePaper(BodyPart part, double expected)
        {
            Assert.AreEqual(expected, BodyPartWeights.Gait()[part], 0.0);
        }

        [TestCase("Left Upper Leg Front-Back", 2.0)]
        [TestCase("Left Shoulder Down-Up", 2.0)]
        [TestCase("Left Arm Down-Up", 2.0)]
        [TestCase("Left Hand Down-Up", 1.0)]
        [TestCase("Right Foot Twist In-Out", 1.0)]
        [TestCase("Left Toes Up-Down", 0.0)]
        [TestCase("Left Index 1 Stretched", 0.0)]
        [TestCase("Spine Front-Back", 1.0)]
        public void HumanoidLayout_WeighsMusclesByBodyPart(string muscle, double expected)
        {
            DofSpec[] specs = HumanoidDofLayout.Create(new[] { muscle }, BodyPartWeights.Gait(), includeRootHeight: false);
            Assert.AreEqual(1, specs.Length);
            Assert.AreEqual(expected, specs[0].Weight, 0.0);
        }

        [Test]
        public void HumanoidLayout_HasOneDofPerMuscleGivenPlusRootHeight_WhateverTheCount()
        {
            // The muscle list comes from HumanTrait at run time; its length is whatever Unity says.
            var muscles = new List<string> { "Spine Front-Back", "Left Upper Leg Front-Back", "Left Index 1 Stretched" };
            DofSpec[] specs = HumanoidDofLayout.Create(muscles, BodyPartWeights.Gait());
            Assert.AreEqual(muscles.Count + 1, specs.Length);
            Assert.AreEqual("Left Index 1 Stretched", specs[2].Name, "DOFs carry the muscle name the runtime binds");
            Assert.AreEqual("LeftHand.Index.1 Stretched", specs[2].Attribute, "finger curves are read by their clip attribute");
            Assert.AreEqual(HumanoidCurveNames.RootHeight, specs[3].Name);
            Assert.AreEqual(BodyPart.Root, specs[3].Part);
        }

        [TestCase("Left Index 1 Stretched", "LeftHand.Index.1 Stretched")]
        [TestCase("LeftHand.Index.1 Stretched", "LeftHand.Index.1 Stretched")]
        [TestCase("RootT.y", "RootT.y")]
        public void LayoutFromSetDofNames_ReadsTheClipAttribute(string dofName, string attribute)
        {
            Assert.AreEqual(attribute, HumanoidDofLayout.FromDofNames(new[] { dofName }, BodyPartWeights.Gait())[0].Attribute);
        }

        [Test]
        public void HumanoidLayout_RejectsRepeatedMuscles()
        {
            Assert.Throws<ArgumentException>(() => HumanoidDofLayout.Create(new[] { "Jaw Close", "Jaw Close" }, BodyPartWeights.Gait()));
        }

        [Test]
        public void EditedWeight_ReachesTheLayout()
        {
            BodyPartWeights w = BodyPartWeights.Gait();
            w[BodyPart.Fingers] = 0.5;
            DofSpec[] specs = HumanoidDofLayout.Create(new[] { "Right Little 3 Stretched" }, w, includeRootHeight: false);
            Assert.AreEqual(0.5, specs[0].Weight, 0.0);
            Assert.AreEqual(0.0, BodyPartWeights.Gait()[BodyPart.Fingers], 0.0, "the preset itself is not changed");
        }

        [Test]
        public void Weights_RoundTripThroughArray()
        {
            BodyPartWeights w = BodyPartWeights.Gait();
            w[BodyPart.Head] = 3;
            double[] a = w.ToArray();
            Assert.AreEqual(BodyPartWeights.PartCount, a.Length);
            Assert.That(BodyPartWeights.FromArray(a).SameAs(w), Is.True);
            Assert.That(BodyPartWeights.FromArray(a).SameAs(BodyPartWeights.Gait()), Is.False);
        }

        [TestCase(-1.0)]
        [TestCase(double.NaN)]
        [TestCase(double.PositiveInfinity)]
        public void Weights_RejectAbsurdValues(double value)
        {
            BodyPartWeights w = BodyPartWeights.Uniform();
            Assert.Throws<ArgumentOutOfRangeException>(() => w[BodyPart.Torso] = value);
        }

        [Test]
        public void Weights_FromArrayOfWrongLength_Throws()
        {
            var e = Assert.Throws<ArgumentException>(() => BodyPartWeights.FromArray(new double[3]));
            StringAssert.Contains(BodyPartWeights.PartCount.ToString(), e!.Message);
        }
    }
}

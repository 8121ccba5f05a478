using MotionStyle.Authoring.Rigs;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Rigs
{
    public class HumanoidCurveNamesTests
    {
        [TestCase("Left Index 1 Stretched", "LeftHand.Index.1 Stretched")]
        [TestCase("Left Index Spread", "LeftHand.Index.Spread")]
        [TestCase("Right Thumb 3 Stretched", "RightHand.Thumb.3 Stretched")]
        [TestCase("Right Little Spread", "RightHand.Little.Spread")]
        [TestCase("Left Upper Leg Front-Back", "Left Upper Leg Front-Back")]
        [TestCase("Left Hand Down-Up", "Left Hand Down-Up")]
        [TestCase("Jaw Close", "Jaw Close")]
        public void ClipAttribute_RewritesOnlyFingerMuscles(string muscle, string attribute)
        {
            Assert.AreEqual(attribute, HumanoidCurveNames.ClipAttributeOf(muscle));
        }

        [TestCase("LeftHand.Index.1 Stretched", "Left Index 1 Stretched")]
        [TestCase("LeftHand.Index.Spread", "Left Index Spread")]
        [TestCase("LeftHand.Index Spread", "Left Index Spread")]
        [TestCase("RightHand.Ring.2 Stretched", "Right Ring 2 Stretched")]
        [TestCase("Left Arm Front-Back", "Left Arm Front-Back")]
        [TestCase("RootT.y", "RootT.y")]
        public void MuscleName_IsTheInverse(string attribute, string muscle)
        {
            Assert.AreEqual(muscle, HumanoidCurveNames.MuscleNameOf(attribute));
        }

        [Test]
        public void EveryFingerMuscle_RoundTrips()
        {
            foreach (string side in new[] { "Left", "Right" })
            foreach (string finger in new[] { "Thumb", "Index", "Middle", "Ring", "Little" })
            foreach (string motion in new[] { "1 Stretched", "Spread", "2 Stretched", "3 Stretched" })
            {
                string muscle = side + " " + finger + " " + motion;
                string attribute = HumanoidCurveNames.ClipAttributeOf(muscle);
                StringAssert.StartsWith(side + "Hand." + finger + ".", attribute);
                Assert.AreEqual(muscle, HumanoidCurveNames.MuscleNameOf(attribute));
            }
        }

        [TestCase("RootT.y", true)]
        [TestCase("RootQ.w", true)]
        [TestCase("MotionT.x", true)]
        [TestCase("LeftFootT.y", true)]
        [TestCase("RightHandQ.z", true)]
        [TestCase("RootT.w", false)]
        [TestCase("Left Foot Up-Down", false)]
        [TestCase("LeftHand.Index.Spread", false)]
        [TestCase("HeadT.x", false)]
        public void RootAndGoalCurves_AreRecognised(string attribute, bool expected)
        {
            Assert.AreEqual(expected, HumanoidCurveNames.IsRootOrGoalCurve(attribute));
        }
    }
}

#nullable enable
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>The application model's direction rule, the tables it tabulates and the set's stored direction.</summary>
    public class DirectionRuleTests
    {
        [TestCase(TravelDirection.Forward, TravelDirection.Forward, DirectionTransfer.Full)]
        [TestCase(TravelDirection.Forward, TravelDirection.Backward, DirectionTransfer.PostureOnly)]
        [TestCase(TravelDirection.Backward, TravelDirection.Forward, DirectionTransfer.PostureOnly)]
        [TestCase(TravelDirection.Forward, TravelDirection.Left, DirectionTransfer.Full)]
        [TestCase(TravelDirection.Left, TravelDirection.Right, DirectionTransfer.PostureOnly)]
        [TestCase(TravelDirection.Forward, TravelDirection.InPlace, DirectionTransfer.Full)]
        public void Rule(TravelDirection style, TravelDirection target, DirectionTransfer expected)
        {
            Assert.AreEqual(expected, DirectionRule.For(style, target));
            Assert.AreEqual(expected == DirectionTransfer.Full, DirectionRule.Note(style, target) == null);
        }

        [Test]
        public void Note_SaysWhatWasLeftOut() =>
            Assert.AreEqual($"target walks backward; style from a forward walk: posture only ({MotionStyle.Core.Playback.DirectionRule.PostureOnlyWeight * 100:0} %)",
                DirectionRule.Note(TravelDirection.Forward, TravelDirection.Backward));

        // A 4-sample, 2-DOF cycle with known sums: posture + movement is (1, 10), (3, 10), (5, 10), (7, 10).
        static CycleForm Cycle() => new CycleForm
        {
            Posture = new[] { new[] { 1.0, 8 }, new[] { 2.0, 9 }, new[] { 3.0, 10 }, new[] { 4.0, 11 } },
            Movement = new[] { new[] { 0.0, 2 }, new[] { 1.0, 1 }, new[] { 2.0, 0 }, new[] { 3.0, -1 } },
        };

        [Test]
        public void Offsets_Full_ArePosturePlusScaledMovement()
        {
            double[][] o = DirectionRule.Offsets(Cycle(), DirectionTransfer.Full, 0.5);
            Assert.AreEqual(new[] { 1.0, 9 }, o[0]);
            Assert.AreEqual(new[] { 5.5, 10.5 }, o[3]);
        }

        [Test]
        public void Offsets_PostureOnly_AreTheWeightedPhaseMean_InEverySample()
        {
            double[][] o = DirectionRule.Offsets(Cycle(), DirectionTransfer.PostureOnly);
            // Means over the phase: (1 + 3 + 5 + 7) / 4 = 4 and 10; times the rule's weight.
            foreach (double[] row in o)
            {
                Assert.AreEqual(4 * DirectionRule.PostureOnlyWeight, row[0], 1e-12);
                Assert.AreEqual(10 * DirectionRule.PostureOnlyWeight, row[1], 1e-12);
            }
        }

        [Test]
        public void Tabulate_KeysTheTableToTheTargetsDirection()
        {
            var set = new SecondaryFeatureSet { Cycle = Cycle(), Dofs = new[] { new DofFeature("a", 0, 0), new DofFeature("b", 0, 0) } };
            StyleTable forward = StyleTable.Tabulate(set, new[] { 0, 1 }, 2, true);
            StyleTable backward = StyleTable.Tabulate(set, new[] { 0, 1 }, 2, true, targetTravel: TravelDirection.Backward);
            Assert.AreEqual(new[] { 1f, 10f, 3f, 10f, 5f, 10f, 7f, 10f }, forward.Values);
            // The phase means 4 and 10 at the rule's weight.
            Assert.AreEqual((float)(4 * DirectionRule.PostureOnlyWeight), backward.Values[0], 1e-6f);
            Assert.AreEqual((float)(4 * DirectionRule.PostureOnlyWeight), backward.Values[6], 1e-6f);
            Assert.AreEqual((float)(10 * DirectionRule.PostureOnlyWeight), backward.Values[7], 1e-6f);
        }

        // A backward set on a forward target keeps only its legs' mean pose, at the leg weight (DirectionRule's remarks):
        // the thigh DOF gets the leg weight x its mean, the spine none.
        [Test]
        public void BackwardSource_OnAForwardTarget_KeepsTheLegsMeanOnly()
        {
            var set = new SecondaryFeatureSet
            {
                Cycle = Cycle(),
                Source = { Travel = TravelDirection.Backward },
                Dofs = new[] { new DofFeature("UpperLeg_L.rx", 0, 0), new DofFeature("Spine.rx", 0, 0) },
            };
            double[][] o = DirectionRule.Offsets(set, TravelDirection.Forward);
            foreach (double[] row in o)
            {
                Assert.AreEqual(4 * DirectionRule.BackwardSourceLegWeight, row[0], 1e-12, "the thigh: its phase mean 4 at the leg weight");
                Assert.AreEqual(0, row[1], 1e-12, "the spine: nothing");
            }
            Assert.AreEqual("target walks forward; style from a backward walk: the legs' posture only (60 %)", DirectionRule.Note(TravelDirection.Backward, TravelDirection.Forward));
            Assert.AreEqual(new[] { 1.0, 10 }, DirectionRule.Offsets(set, TravelDirection.Backward)[0], "its own direction: the full form");
        }

        [TestCase("UpperLeg_L.rx", BodyPart.UpperLeg)]
        [TestCase("Hips.Xposition", BodyPart.Torso)]
        [TestCase("Toes_R.rz", BodyPart.Toes)]
        [TestCase("Left Upper Leg Front-Back", BodyPart.UpperLeg)]
        [TestCase("Left Arm Down-Up", BodyPart.UpperArm)]
        [TestCase("RootT.y", BodyPart.Root)]
        public void BodyPartOfDof_ReadsJointChannelsAndMuscles(string dof, BodyPart expected) => Assert.AreEqual(expected, BodyParts.OfDof(dof));

        [Test]
        public void SfSetJson_StoresTheDirection_OlderFilesReadForward()
        {
            string json = System.IO.File.ReadAllText(System.IO.Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly.sfset"));
            SecondaryFeatureSet old = SfSetJson.Read(json, "walk_elderly.sfset");
            Assert.AreEqual(TravelDirection.Forward, old.Source.Travel, "a file without the field");
            StringAssert.DoesNotContain("\"travel\"", SfSetJson.Write(old), "forward is left out");
            old.Source.Travel = TravelDirection.Backward;
            string written = SfSetJson.Write(old);
            Assert.AreEqual(TravelDirection.Backward, SfSetJson.Read(written, "back").Source.Travel);
            Assert.Throws<JsonException>(() => SfSetJson.Read(written.Replace("\"backward\"", "\"sideways\""), "bad"));
        }
    }
}

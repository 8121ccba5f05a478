#nullable enable
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>The application model's direction rule, the tables it bakes and the set's stored direction.</summary>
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
            Assert.AreEqual("target walks backward; style from a forward walk: posture only (40 %)",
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
            // Means over the phase: (1 + 3 + 5 + 7) / 4 = 4 and 10; times the rule's 0.4.
            foreach (double[] row in o)
            {
                Assert.AreEqual(4 * DirectionRule.PostureOnlyWeight, row[0], 1e-12);
                Assert.AreEqual(10 * DirectionRule.PostureOnlyWeight, row[1], 1e-12);
            }
        }

        [Test]
        public void Bake_KeysTheTableToTheTargetsDirection()
        {
            var set = new SecondaryFeatureSet { Cycle = Cycle(), Dofs = new[] { new DofFeature { Name = "a" }, new DofFeature { Name = "b" } } };
            StyleTable forward = StyleTable.Bake(set, new[] { 0, 1 }, 2, true);
            StyleTable backward = StyleTable.Bake(set, new[] { 0, 1 }, 2, true, targetTravel: TravelDirection.Backward);
            Assert.AreEqual(new[] { 1f, 10f, 3f, 10f, 5f, 10f, 7f, 10f }, forward.Values);
            Assert.AreEqual(1.6f, backward.Values[0], 1e-6f);
            Assert.AreEqual(1.6f, backward.Values[6], 1e-6f);
            Assert.AreEqual(4f, backward.Values[7], 1e-6f);
        }

        [Test]
        public void SfSetJson_StoresTheDirection_OlderFilesReadForward()
        {
            string json = System.IO.File.ReadAllText(System.IO.Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly.sfset"));
            SecondaryFeatureSet old = SfSetJson.Read(json, "walk_elderly.sfset");
            Assert.AreEqual(TravelDirection.Forward, old.Travel, "a file without the field");
            StringAssert.DoesNotContain("\"travel\"", SfSetJson.Write(old), "forward is left out");
            old.Travel = TravelDirection.Backward;
            string written = SfSetJson.Write(old);
            Assert.AreEqual(TravelDirection.Backward, SfSetJson.Read(written, "back").Travel);
            Assert.Throws<JsonException>(() => SfSetJson.Read(written.Replace("\"backward\"", "\"sideways\""), "bad"));
        }
    }
}

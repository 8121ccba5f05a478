#nullable enable
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class FootPlantRigTests
    {
        [Test]
        public void OptimizedHumanoid_PlantsFromTheGoals_AndSaysSoOnce()
        {
            // Before the fix a humanoid without bone Transforms had FootIk false and nothing was logged.
            Assert.That(FootPlantRig.Choose(true, false, true, out string? note), Is.EqualTo(LegSource.HumanGoals));
            Assert.That(note, Does.Contain("Optimize Game Objects"));
        }

        [TestCase(true, true, true, "Bones")]
        [TestCase(false, true, true, "Bones")]
        [TestCase(false, false, true, "None")]
        [TestCase(true, true, false, "None")]
        [TestCase(true, false, false, "None")]
        public void OtherRigs_KeepTheirSource_Silently(bool humanoid, bool bones, bool contacts, string expected)
        {
            Assert.That(FootPlantRig.Choose(humanoid, bones, contacts, out string? note), Is.EqualTo(System.Enum.Parse(typeof(LegSource), expected)));
            Assert.That(note, Is.Null);
        }

        [TestCase(0.95, 0.95)]
        [TestCase(0.0, 1.0)]
        [TestCase(double.NaN, 1.0)]
        public void GoalsLegLength_IsTheHumanScale_OrTheDefaultAvatars(double scale, double expected) =>
            Assert.That(FootPlantRig.GoalsLegLength(scale), Is.EqualTo(expected));
    }
}

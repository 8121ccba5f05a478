using MotionStyle.Authoring.Sampling;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Sampling
{
    public class GroundSpeedsTests
    {
        [Test]
        public void HorizontalSpeeds_InCentimetresPerSecond_TheirRatioIsTheSpeedRatio()
        {
            // A style walking 0.6 m/s along a 3-4-5 diagonal against neutrals at 1.0 and 0.8 m/s straight ahead; the
            // vertical part of averageSpeed never enters (x and z only are passed).
            Assert.IsTrue(GroundSpeeds.TryFromAverageVelocities((0.36, 0.48), new[] { (0.0, 1.0), (0.8, 0.0) }, out double style, out double[] neutrals));
            Assert.AreEqual(60, style, 1e-12);
            Assert.AreEqual(new[] { 100.0, 80.0 }, neutrals);
        }

        [TestCase(0.0, 0.0, 1.0, TestName = "StyleInPlace_GivesNoSpeeds")]
        [TestCase(0.5, 0.0, 0.0, TestName = "NeutralInPlace_GivesNoSpeeds")]
        [TestCase(double.NaN, 0.0, 1.0, TestName = "NotFinite_GivesNoSpeeds")]
        public void ClipsWithoutRootMotion_GiveNoSpeedRatio(double styleX, double styleZ, double neutralZ)
        {
            Assert.IsFalse(GroundSpeeds.TryFromAverageVelocities((styleX, styleZ), new[] { (0.0, neutralZ) }, out _, out double[] neutrals));
            Assert.IsEmpty(neutrals);
        }
    }
}

using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>Eq. 10 and Eq. 14 on hand-worked numbers.</summary>
    public class MovementAndTemporalFeatureTests
    {
        [Test]
        public void Movement_IsTheStyleMinusItsApproximation()
        {
            double[] movement = MovementFeature.Of(new[] { 1.0, 4, -2, 10 }, new[] { 0.5, 5, -2, 7 });
            CollectionAssert.AreEqual(new[] { 0.5, -1, 0, 3 }, movement);
            Assert.Throws<ArgumentException>(() => MovementFeature.Of(new double[3], new double[2]));
        }

        [Test]
        public void Temporal_LengthRatioIsEq14_CycleRatioOnlyForTwoGaits()
        {
            // A 12 s take against an 8 s one, steps of 1.1 s against 1.0 s.
            TemporalFeature both = TemporalFeature.Measure(TemporalRatio.Cycle, 12, 8, 1.1, 1.0);
            Assert.AreEqual(1.5, both.LengthRatio, 0);
            Assert.AreEqual(1.1, both.CycleRatio!.Value, 1e-15);
            Assert.IsTrue(both.UsesCycleRatio);
            Assert.AreEqual(both.CycleRatio.Value, both.Value, 0);

            TemporalFeature length = TemporalFeature.Measure(TemporalRatio.Length, 12, 8, 1.1, 1.0);
            Assert.IsFalse(length.UsesCycleRatio);
            Assert.AreEqual(1.5, length.Value, 0, "Eq. 14 on request, although both are gaits");

            TemporalFeature notAGait = TemporalFeature.Measure(TemporalRatio.Cycle, 12, 8, null, 1.0);
            Assert.IsNull(notAGait.CycleRatio);
            Assert.IsFalse(notAGait.UsesCycleRatio);
            Assert.AreEqual(1.5, notAGait.Value, 0, "no cycles: Eq. 14");
        }

        [Test]
        public void SpeedRatio_NeedsBothSpeedsAndTravel()
        {
            Assert.AreEqual(0.5, WalkingSpeed.Ratio(60, 120)!.Value, 0);
            Assert.IsNull(WalkingSpeed.Ratio(null, 120));
            Assert.IsNull(WalkingSpeed.Ratio(60, null));
            Assert.IsNull(WalkingSpeed.Ratio(4, 120), "the style stays in place");
            Assert.IsNull(WalkingSpeed.Ratio(60, WalkingSpeed.MinTravelCmPerSecond), "the neutral stays in place");
        }
    }
}

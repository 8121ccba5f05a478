#nullable enable
using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Rigs;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Rigs
{
    public class HumanoidGaitTests
    {
        [Test]
        public void GoalHeights_OfAWalk_GiveItsPeriod()
        {
            const int frames = 240; // 4 s at 60 Hz, a 1.2 s gait cycle
            var left = new double[frames];
            var right = new double[frames];
            for (int f = 0; f < frames; f++)
            {
                double t = f / 60.0;
                left[f] = 0.05 + 0.08 * Math.Max(0, Math.Sin(2 * Math.PI * t / 1.2));
                right[f] = 0.05 + 0.08 * Math.Max(0, -Math.Sin(2 * Math.PI * t / 1.2));
            }
            GaitPhase? phase = HumanoidGait.PhaseFromGoalHeights(left, right, 60);
            Assert.That(phase, Is.Not.Null);
            Assert.AreEqual(1.2, phase!.PeriodSeconds, 0.02);
        }

        [Test]
        public void StandingStill_IsNotAGait()
        {
            var feet = new double[240];
            for (int f = 0; f < feet.Length; f++) feet[f] = 0.05;
            Assert.That(HumanoidGait.PhaseFromGoalHeights(feet, feet, 60), Is.Null);
        }

        [Test]
        public void SignalsOfDifferentLengths_AreRejected()
        {
            Assert.Throws<ArgumentException>(() => HumanoidGait.PhaseFromGoalHeights(new double[10], new double[11], 60));
        }
    }
}

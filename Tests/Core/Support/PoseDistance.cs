#nullable enable
using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests
{
    /// <summary>How far apart two poses are: the largest distance between corresponding joint positions, cm.</summary>
    public static class PoseDistance
    {
        /// <summary>The largest distance between any joint of <paramref name="a"/> and the same joint of <paramref name="b"/> at the same frame, in world space (forward kinematics).</summary>
        public static double Largest(MotionClip a, MotionClip b) =>
            Largest(ForwardKinematics.WorldPositions(a), ForwardKinematics.WorldPositions(b));

        /// <summary>The largest distance between corresponding positions; both hold the same joints and frames.</summary>
        public static double Largest(Vec3[] a, Vec3[] b)
        {
            Assert.AreEqual(a.Length, b.Length, "the same joints and frames");
            double worst = 0;
            for (int i = 0; i < a.Length; i++) worst = Math.Max(worst, Vec3.Distance(a[i], b[i]));
            return worst;
        }
    }
}

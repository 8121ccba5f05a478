using System;
using MotionStyle.Core.Mathematics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Mathematics
{
    /// <summary>The one shortest-arc rotation (the foot IK's swing uses its unit-vector form).</summary>
    public class QuatFromToTests
    {
        const double Exact = 1e-12;

        static void AssertTakes(Quat q, Vec3 from, Vec3 to) =>
            Assert.AreEqual(0, Vec3.Distance(to.Normalized(), q.Rotate(from.Normalized())), Exact, $"{q} takes {from} to {to}");

        [Test]
        public void FromTo_TakesOneDirectionToTheOther_TheShortWay()
        {
            Quat q = Quat.FromTo(new Vec3(3, 0, 0), new Vec3(0, 0, 2));
            AssertTakes(q, new Vec3(1, 0, 0), new Vec3(0, 0, 1));
            Assert.AreEqual(Math.PI / 2, Quat.AngleBetween(Quat.Identity, q), Exact, "a quarter turn, not three");
            AssertTakes(q, new Vec3(0, 1, 0), new Vec3(0, 1, 0)); // about the axis perpendicular to both: Y stays
        }

        [Test]
        public void FromTo_OppositeDirections_TurnHalfACircle()
        {
            foreach (Vec3 from in new[] { new Vec3(0, 1, 0), new Vec3(1, 0, 0), new Vec3(1, 2, 3) })
            {
                Quat q = Quat.FromTo(from, -1 * from);
                AssertTakes(q, from, -1 * from);
                Assert.AreEqual(Math.PI, Quat.AngleBetween(Quat.Identity, q), 1e-9);
            }
        }
    }
}

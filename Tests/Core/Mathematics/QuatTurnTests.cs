using System;
using MotionStyle.Core.Mathematics;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Mathematics
{
    /// <summary>The foot plant's per-frame yaw: <c>Quat.TurnedAboutVertical</c> is <c>FromAxisAngle(Up, yaw) * q</c> on Trig.</summary>
    public class QuatTurnTests
    {
        // Trig's sine and cosine are within 1 ulp of Math's (TrigTests) and the product's terms are at most 1 in size:
        // a few units of 2^-53 per component (measured 2026-12-24: 2.2e-16). A wrong sign or half angle is off by 1e-2 or more.
        const double Rounding = 1e-15;

        [Test]
        public void TurnedAboutVertical_IsTheMemberComposition_ToRounding()
        {
            var random = new Random(20261224);
            double worst = 0;
            for (int i = 0; i < 2000; i++)
            {
                double yaw = (random.NextDouble() - 0.5) * 4 * Math.PI;
                Quat q = Quat.FromAxisAngle(new Vec3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5).Normalized(),
                    (random.NextDouble() - 0.5) * 2 * Math.PI);
                Quat expected = Quat.FromAxisAngle(Vec3.Up, yaw) * q, turned = Quat.TurnedAboutVertical(yaw, q);
                worst = Math.Max(worst, Math.Max(Math.Max(Math.Abs(expected.W - turned.W), Math.Abs(expected.X - turned.X)),
                    Math.Max(Math.Abs(expected.Y - turned.Y), Math.Abs(expected.Z - turned.Z))));
            }
            TestContext.WriteLine($"worst component difference {worst:R}");
            Assert.That(worst, Is.LessThanOrEqualTo(Rounding));
        }

        [Test]
        public void TurnedAboutVertical_AQuarterTurn_TakesXToMinusZ()
        {
            Vec3 x = Quat.TurnedAboutVertical(Math.PI / 2, Quat.Identity).Rotate(Vec3.UnitX);
            Assert.AreEqual(0, Vec3.Distance(new Vec3(0, 0, -1), x), 1e-15, "right-handed, Y up: +X turns to -Z");
            Quat none = Quat.TurnedAboutVertical(0, new Quat(0.5, 0.5, 0.5, 0.5));
            Assert.AreEqual(new Quat(0.5, 0.5, 0.5, 0.5), none, "no yaw: the rotation itself");
        }
    }
}

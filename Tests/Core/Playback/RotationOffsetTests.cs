using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class RotationOffsetTests
    {
        const double Tolerance = 1e-9;
        static readonly Quat Reference = Quat.FromAxisAngle(new Vec3(0.2, 0.9, -0.1).Normalized(), 0.6);
        static readonly Quat Local = Quat.FromAxisAngle(new Vec3(-0.4, 0.3, 0.8).Normalized(), 1.1);

        [Test]
        public void ZeroOffset_ReturnsTheRotationUnchanged()
        {
            Assert.AreEqual(Local, RotationOffset.Apply(Reference, Local, Vec3.Zero));
        }

        [TestCase(5.0, 0.0, 0.0)]
        [TestCase(-3.0, 12.0, 7.5)]
        public void Offset_AddsToTheLogMapDofs(double x, double y, double z)
        {
            var offset = new Vec3(x, y, z);
            Quat styled = RotationOffset.Apply(Reference, Local, offset);
            Vec3 before = (Reference.Conjugate() * Local).Log() * (180 / Math.PI);
            Vec3 after = (Reference.Conjugate() * styled).Log() * (180 / Math.PI);
            Assert.AreEqual(before.X + x, after.X, Tolerance);
            Assert.AreEqual(before.Y + y, after.Y, Tolerance);
            Assert.AreEqual(before.Z + z, after.Z, Tolerance);
            Assert.That(Quat.Dot(styled, Local), Is.GreaterThan(0), "same hemisphere as the input");
        }

        // Apply writes the Quat members out on doubles for Mono's JIT; it must stay their composition bit for bit
        // (the offline apply and the Unity job share it). Seeded rotations and offsets, plus the two small-angle branches.
        [Test]
        public void Apply_IsTheQuatComposition_BitForBit()
        {
            var random = new Random(20261224);
            int checkedCount = 0;
            for (int i = 0; i < 2000; i++)
            {
                Quat reference = Quat.FromAxisAngle(RandomUnit(random), 4 * random.NextDouble() - 2);
                Quat local = i % 7 == 0 ? reference : Quat.FromAxisAngle(RandomUnit(random), 8 * random.NextDouble() - 4);
                if (i % 5 == 0) local = local.Negated();
                double scale = i % 11 == 0 ? 1e-12 : 40;
                var offset = new Vec3(scale * (random.NextDouble() - 0.5), scale * (random.NextDouble() - 0.5), scale * (random.NextDouble() - 0.5));
                Quat styled = RotationOffset.Apply(reference, local, offset);
                Quat composed = reference * Quat.Exp((reference.Conjugate() * local).Log() + offset * (Math.PI / 180));
                if (Quat.Dot(composed, local) < 0) composed = composed.Negated();
                Assert.AreEqual(Bits(composed), Bits(styled), $"case {i}");
                checkedCount++;
            }
            Assert.AreEqual(2000, checkedCount);
        }

        static Vec3 RandomUnit(Random random) =>
            new Vec3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5 + 1e-3).Normalized();

        static string Bits(Quat q) => $"{BitConverter.DoubleToInt64Bits(q.W):X} {BitConverter.DoubleToInt64Bits(q.X):X} {BitConverter.DoubleToInt64Bits(q.Y):X} {BitConverter.DoubleToInt64Bits(q.Z):X}";
    }
}

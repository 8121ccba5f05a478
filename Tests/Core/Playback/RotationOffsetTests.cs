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

        // Apply writes the Quat members out on doubles for Mono's JIT, with Trig's atan2, sin and cos for Math's: it must
        // stay their composition to a few ulp (the offline apply and the Unity job share it). Seeded rotations and
        // offsets, plus the two small-angle branches. 1e-15 per component is ~4 ulp of a component near 1: the log's angle
        // (up to 2 pi, ulp 8.9e-16) may round one ulp apart, and half of it moves the exponential's components;
        // measured worst: 6.9e-16.
        const double CompositionTolerance = 1e-15;

        [Test]
        public void Apply_IsTheQuatComposition_ToAFewUlp()
        {
            var random = new Random(20261224);
            int checkedCount = 0;
            double worst = 0;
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
                double difference = Math.Max(Math.Max(Math.Abs(composed.W - styled.W), Math.Abs(composed.X - styled.X)),
                    Math.Max(Math.Abs(composed.Y - styled.Y), Math.Abs(composed.Z - styled.Z)));
                worst = Math.Max(worst, difference);
                Assert.That(difference, Is.LessThanOrEqualTo(CompositionTolerance), $"case {i}: {Bits(composed)} vs {Bits(styled)}");
                checkedCount++;
            }
            Assert.AreEqual(2000, checkedCount);
            TestContext.WriteLine($"worst component difference {worst:R}"); // 6.9e-16 (CoreCLR)
        }

        // Apply's branches: the log's second half-angle step (beyond 94.5 degrees), the exponential past pi, and |q| by its
        // series (components rounded to float, as Unity's quaternions are: |q| - 1 ~ 1e-7) or by the square root (1e-4 off).
        [TestCase(0.3, 1e-12, true)]
        [TestCase(2.0, 1e-12, true)]
        [TestCase(3.1, 1e-12, true)]
        [TestCase(3.1, 1e-4, false)]
        [TestCase(1.0, 1e-4, false)]
        public void Apply_EveryBranch_IsTheQuatComposition_ToAFewUlp(double maxAngle, double normError, bool asFloat)
        {
            var random = new Random(5);
            for (int i = 0; i < 500; i++)
            {
                Quat reference = Quat.FromAxisAngle(RandomUnit(random), 0.5 * random.NextDouble());
                Quat exact = reference * Quat.FromAxisAngle(RandomUnit(random), maxAngle * (0.5 + 0.5 * random.NextDouble()));
                double scale = 1 + normError * (2 * random.NextDouble() - 1);
                Quat local = asFloat
                    ? new Quat((float)exact.W, (float)exact.X, (float)exact.Y, (float)exact.Z)
                    : new Quat(exact.W * scale, exact.X * scale, exact.Y * scale, exact.Z * scale);
                var offset = new Vec3(30 * (random.NextDouble() - 0.5), 30 * (random.NextDouble() - 0.5), 30 * (random.NextDouble() - 0.5));
                Quat styled = RotationOffset.Apply(reference, local, offset);
                Quat composed = reference * Quat.Exp((reference.Conjugate() * local).Log() + offset * (Math.PI / 180));
                if (Quat.Dot(composed, local) < 0) composed = composed.Negated();
                Assert.AreEqual(composed.W, styled.W, CompositionTolerance, $"case {i}");
                Assert.AreEqual(composed.X, styled.X, CompositionTolerance, $"case {i}");
                Assert.AreEqual(composed.Y, styled.Y, CompositionTolerance, $"case {i}");
                Assert.AreEqual(composed.Z, styled.Z, CompositionTolerance, $"case {i}");
            }
        }

        static Vec3 RandomUnit(Random random) =>
            new Vec3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5 + 1e-3).Normalized();

        static string Bits(Quat q) => $"{BitConverter.DoubleToInt64Bits(q.W):X} {BitConverter.DoubleToInt64Bits(q.X):X} {BitConverter.DoubleToInt64Bits(q.Y):X} {BitConverter.DoubleToInt64Bits(q.Z):X}";
    }
}

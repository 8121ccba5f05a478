using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class StyleBlendTests
    {
        const double FloatTolerance = 1e-5; // tables are floats: about 7 significant digits on values of order 1
        const int Dofs = 3;

        static StyleMixer TwoSets(out SecondaryFeatureSet a, out SecondaryFeatureSet b)
        {
            a = PlaybackTestData.Cyclic(Dofs, 0, 1, 1.2);
            b = PlaybackTestData.Cyclic(Dofs, 5, -2, 0.8);
            int[] map = PlaybackTestData.Identity(Dofs);
            return new StyleMixer(new[] { StyleTable.Tabulate(a, map, Dofs, true), StyleTable.Tabulate(b, map, Dofs, true) });
        }

        static double Expected(SecondaryFeatureSet set, int dof, double phase) =>
            CycleFolding.Sample(set.Cycle!.Posture, dof, phase) + CycleFolding.Sample(set.Cycle.Movement, dof, phase);

        [TestCase(0.0, 1.0f)]
        [TestCase(0.37, 1.0f)]
        [TestCase(0.37, 2.5f)]
        public void Mix_WeightZero_GivesExactlyZeroOffset(double phase, float intensity)
        {
            StyleMixer mixer = TwoSets(out _, out _);
            var output = new float[Dofs];
            for (int d = 0; d < Dofs; d++) output[d] = 123f; // stale values must be overwritten
            mixer.Evaluate(phase, 0.5, new[] { 0f, 0f }, intensity, output);
            for (int d = 0; d < Dofs; d++) Assert.AreEqual(0f, output[d], 0.0, $"DOF {d}");
        }

        [Test]
        public void Mix_IntensityZero_GivesExactlyZeroOffset()
        {
            StyleMixer mixer = TwoSets(out _, out _);
            var output = new float[Dofs];
            mixer.Evaluate(0.6, 0.5, new[] { 1f, 0.3f }, 0f, output);
            for (int d = 0; d < Dofs; d++) Assert.AreEqual(0f, output[d], 0.0);
        }

        [TestCase(0.0)]
        [TestCase(0.123)]
        [TestCase(0.5)]
        [TestCase(2.871)]
        public void Mix_OneSetAtWeightOne_IsTheSetAsExtracted(double phase)
        {
            StyleMixer mixer = TwoSets(out SecondaryFeatureSet a, out _);
            var output = new float[Dofs];
            mixer.Evaluate(phase, 0, new[] { 1f, 0f }, 1f, output);
            for (int d = 0; d < Dofs; d++) Assert.AreEqual(Expected(a, d, phase), output[d], FloatTolerance, $"DOF {d}");
        }

        [TestCase(0.0)]
        [TestCase(0.3)]
        [TestCase(0.77)]
        public void Mix_TwoSetsAtHalf_IsTheirMean(double phase)
        {
            StyleMixer mixer = TwoSets(out SecondaryFeatureSet a, out SecondaryFeatureSet b);
            var output = new float[Dofs];
            mixer.Evaluate(phase, 0, new[] { 0.5f, 0.5f }, 1f, output);
            for (int d = 0; d < Dofs; d++)
                Assert.AreEqual(0.5 * (Expected(a, d, phase) + Expected(b, d, phase)), output[d], FloatTolerance, $"DOF {d}");
        }

        [Test]
        public void Mix_Intensity_ScalesTheOffsetLinearly()
        {
            StyleMixer mixer = TwoSets(out _, out _);
            var one = new float[Dofs];
            var two = new float[Dofs];
            mixer.Evaluate(0.4, 0, new[] { 0.7f, 0.2f }, 1f, one);
            mixer.Evaluate(0.4, 0, new[] { 0.7f, 0.2f }, 2f, two);
            for (int d = 0; d < Dofs; d++) Assert.AreEqual(2 * one[d], two[d], FloatTolerance);
        }

        [TestCase(0.999, 0.001)]
        [TestCase(0.999, 1.001)]
        [TestCase(2.9995, 3.0005)]
        public void Mix_PhaseWrap_HasNoJump(double before, double after)
        {
            StyleMixer mixer = TwoSets(out SecondaryFeatureSet a, out _);
            var x = new float[Dofs];
            var y = new float[Dofs];
            mixer.Evaluate(before, 0, new[] { 1f, 0f }, 1f, x);
            mixer.Evaluate(after, 0, new[] { 1f, 0f }, 1f, y);
            // The change over the gap may not exceed the table's steepest slope times the phase gap (0.002 cycles).
            double gap = Math.Abs((after - Math.Floor(after)) - (before - Math.Floor(before)));
            gap = Math.Min(gap, 1 - gap);
            for (int d = 0; d < Dofs; d++)
            {
                double slope = 2 * Math.PI * (1 + 0.1 * (d + 1)); // |d/dphase (sin + 0.1 (d+1) cos)| <= 2 pi (1 + 0.1 (d + 1))
                Assert.That(Math.Abs(x[d] - y[d]), Is.LessThanOrEqualTo(slope * gap + FloatTolerance), $"DOF {d}");
                Assert.AreEqual(Expected(a, d, after), y[d], FloatTolerance);
            }
        }

        [Test]
        public void Mix_ClipTimeTable_ClampsOutsideTheClip()
        {
            SecondaryFeatureSet set = PlaybackTestData.Timeline(Dofs, 31, 1);
            var mixer = new StyleMixer(new[] { StyleTable.Tabulate(set, PlaybackTestData.Identity(Dofs), Dofs, looped: false) });
            var early = new float[Dofs];
            var late = new float[Dofs];
            var mid = new float[Dofs];
            mixer.Evaluate(0.9, -0.5, new[] { 1f }, 1f, early);
            mixer.Evaluate(0.9, 1.5, new[] { 1f }, 1f, late);
            mixer.Evaluate(0.9, 0.25, new[] { 1f }, 1f, mid);
            for (int d = 0; d < Dofs; d++)
            {
                Assert.AreEqual(d, early[d], FloatTolerance);
                Assert.AreEqual(d + 1, late[d], FloatTolerance);
                Assert.AreEqual(d + 0.25, mid[d], FloatTolerance); // posture rises linearly over the clip
            }
        }

        [Test]
        public void Tabulate_UnmappedDofs_AreDropped_AndMappedOnesLandOnTheirChannel()
        {
            SecondaryFeatureSet set = PlaybackTestData.Cyclic(Dofs, 0, 1, 1);
            // DOF 0 -> channel 1, DOF 1 dropped, DOF 2 -> channel 0.
            StyleTable table = StyleTable.Tabulate(set, new[] { 1, -1, 0 }, 2, true);
            var mixer = new StyleMixer(new[] { table });
            var output = new float[2];
            mixer.Evaluate(0.2, 0, new[] { 1f }, 1f, output);
            Assert.AreEqual(Expected(set, 2, 0.2), output[0], FloatTolerance);
            Assert.AreEqual(Expected(set, 0, 0.2), output[1], FloatTolerance);
        }

        [Test]
        public void Mixer_RejectsTablesOfDifferentChannelCounts()
        {
            SecondaryFeatureSet set = PlaybackTestData.Cyclic(Dofs, 0, 1, 1);
            StyleTable three = StyleTable.Tabulate(set, PlaybackTestData.Identity(Dofs), Dofs, true);
            StyleTable four = StyleTable.Tabulate(set, PlaybackTestData.Identity(Dofs), 4, true);
            Assert.Throws<ArgumentException>(() => new StyleMixer(new[] { three, four }));
        }
    }
}

using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class SeamBlendTests
    {
        const double FloatTolerance = 1e-5;

        // A ramp 0..1 over 41 samples: looped as is it would snap from 1 back to 0.
        static float[] Ramp(int samples, int channels)
        {
            var values = new float[samples * channels];
            for (int k = 0; k < samples; k++)
                for (int c = 0; c < channels; c++) values[k * channels + c] = (float)(c + k / (double)(samples - 1));
            return values;
        }

        [Test]
        public void MakePeriodic_MeetsItselfAtTheSeam()
        {
            const int samples = 41, channels = 2;
            float[] looped = SeamBlend.MakePeriodic(Ramp(samples, channels), samples, channels, 4);
            Assert.AreEqual(40 * channels, looped.Length);
            var slot = new StyleSlot(0, samples - 1, true, TableCoordinate.ClipTime);
            for (int c = 0; c < channels; c++)
            {
                float before = TableSampling.Sample(slot, new ArrayBuffer<float>(looped), channels, c, 0.9999);
                float after = TableSampling.Sample(slot, new ArrayBuffer<float>(looped), channels, c, 0.0001);
                // Half the mismatch (0.5) is added at the start and taken off the end: both meet at c + 0.5.
                Assert.AreEqual(c + 0.5, TableSampling.Sample(slot, new ArrayBuffer<float>(looped), channels, c, 0.0), FloatTolerance);
                Assert.That(Math.Abs(before - after), Is.LessThan(0.01), $"channel {c}");
            }
        }

        [Test]
        public void MakePeriodic_LeavesTheInteriorUntouched()
        {
            const int samples = 41, channels = 1, window = 4;
            float[] open = Ramp(samples, channels);
            float[] looped = SeamBlend.MakePeriodic(open, samples, channels, window);
            for (int k = window; k < samples - 1 - window; k++) Assert.AreEqual(open[k], looped[k], 0.0, $"sample {k}");
        }

        [Test]
        public void MakePeriodic_RejectsMismatchedSizes()
        {
            Assert.Throws<ArgumentException>(() => SeamBlend.MakePeriodic(new float[5], 3, 2, 1));
            Assert.Throws<ArgumentException>(() => SeamBlend.MakePeriodic(new float[1], 1, 1, 1));
        }

        [Test]
        public void TimelineOnLoopedClip_IsSeamless_AndOnOpenClip_KeepsItsEnds()
        {
            SecondaryFeatureSet set = PlaybackTestData.Timeline(2, 61, 1);
            int[] map = PlaybackTestData.Identity(2);
            StyleTable looped = StyleTable.Tabulate(set, map, 2, looped: true);
            StyleTable open = StyleTable.Tabulate(set, map, 2, looped: false);
            Assert.That(looped.Periodic, Is.True);
            Assert.AreEqual(60, looped.Samples);
            Assert.That(open.Periodic, Is.False);
            var mixer = new StyleMixer(new[] { looped, open });
            var a = new float[2];
            var b = new float[2];
            mixer.Evaluate(0, 0.999, new[] { 1f, 0f }, 1f, a);
            mixer.Evaluate(0, 0.001, new[] { 1f, 0f }, 1f, b);
            Assert.AreEqual(a[0], b[0], 0.01);
            mixer.Evaluate(0, 1.0, new[] { 0f, 1f }, 1f, a);
            Assert.AreEqual(1.0, a[0], FloatTolerance, "the open table ends where the features end");
        }
    }
}

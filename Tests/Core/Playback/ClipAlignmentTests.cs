using System;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class ClipAlignmentTests
    {
        [Test]
        public void Invert_OfALinearMap_IsItsInverse()
        {
            // f(x) = 2x + 1 for x = 0..10; f^-1(v) = (v - 1) / 2, clamped to 0..10.
            var f = new double[11];
            for (int x = 0; x < f.Length; x++) f[x] = 2 * x + 1;
            double[] inverse = ClipAlignment.Invert(f, 25);
            Assert.AreEqual(0.0, inverse[0], 0.0);
            Assert.AreEqual(0.0, inverse[1], 1e-12);
            Assert.AreEqual(2.0, inverse[5], 1e-12);
            Assert.AreEqual(4.5, inverse[10], 1e-12);
            Assert.AreEqual(10.0, inverse[24], 0.0);
        }

        [Test]
        public void Invert_FlatStretch_MapsToItsStart()
        {
            double[] inverse = ClipAlignment.Invert(new[] { 0.0, 1.0, 1.0, 1.0, 2.0 }, 3);
            CollectionAssert.AreEqual(new[] { 0.0, 1.0, 4.0 }, inverse);
        }

        // The set's own neutral bound as the clip: CoTW finds the identity, so style frame = clip frame.
        [Test]
        public void OwnNeutral_AlignsFrameForFrame()
        {
            const int frames = 120, dofs = 2;
            SecondaryFeatureSet set = PlaybackTestData.Timeline(dofs, frames, 1);
            set.NeutralFrameCount = frames;
            set.WarpPath = new double[frames];
            set.NeutralSignals = new double[frames][];
            var clip = new double[dofs][];
            for (int d = 0; d < dofs; d++) clip[d] = new double[frames];
            for (int f = 0; f < frames; f++)
            {
                set.WarpPath[f] = f;
                set.NeutralSignals[f] = new double[dofs];
                for (int d = 0; d < dofs; d++)
                {
                    double v = Math.Sin(2 * Math.PI * (d + 1) * f / 50.0) + 0.3 * Math.Sin(2 * Math.PI * f / 17.0);
                    set.NeutralSignals[f][d] = v;
                    clip[d][f] = v;
                }
            }
            double[] styleFrames = ClipAlignment.StyleFramesOfClipFrames(set, clip);
            Assert.AreEqual(frames, styleFrames.Length);
            for (int f = 0; f < frames; f++) Assert.AreEqual(f, styleFrames[f], 1e-6, $"frame {f}");
        }
    }
}

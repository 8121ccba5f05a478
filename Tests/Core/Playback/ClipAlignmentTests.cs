using System;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class ClipAlignmentTests
    {
        // The set's own neutral bound as the clip: CoTW finds the identity, so clip frame = style frame.
        [Test]
        public void OwnNeutral_AlignsFrameForFrame()
        {
            const int frames = 120, dofs = 2;
            SecondaryFeatureSet set = PlaybackTestData.Timeline(dofs, frames, 1);
            set.Neutral.FrameCount = frames;
            set.Neutral.WarpPath = new double[frames];
            set.Neutral.Signals = new double[frames][];
            var clip = new double[dofs][];
            for (int d = 0; d < dofs; d++) clip[d] = new double[frames];
            for (int f = 0; f < frames; f++)
            {
                set.Neutral.WarpPath[f] = f;
                set.Neutral.Signals[f] = new double[dofs];
                for (int d = 0; d < dofs; d++)
                {
                    double v = Math.Sin(2 * Math.PI * (d + 1) * f / 50.0) + 0.3 * Math.Sin(2 * Math.PI * f / 17.0);
                    set.Neutral.Signals[f][d] = v;
                    clip[d][f] = v;
                }
            }
            double[] clipFrames = ClipAlignment.TargetFramesOfStyleFrames(set, clip);
            Assert.AreEqual(frames, clipFrames.Length);
            for (int f = 0; f < frames; f++) Assert.AreEqual(f, clipFrames[f], 1e-6, $"frame {f}");
        }
    }
}

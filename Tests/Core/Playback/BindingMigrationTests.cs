using MotionStyle.Core.Playback;
using MotionStyle.Core.Signal;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    public class BindingMigrationTests
    {
        [Test]
        public void Version1Alignment_PlaysAsTheVersion1PlayerTurnedIt()
        {
            // A version-1 binding's map: the set's frame for each of 5 clip frames (the set runs 0..3 over the clip,
            // pausing at set frame 1 for two clip frames). The version-1 player turned it forward with FrameOf per set
            // frame; the migration must give those very numbers, not an even stretch (0, 4/3, 8/3, 4).
            double[] styleFrameOfClipFrame = { 0, 1, 1, 2, 3 };
            double[] forward = BindingMigration.ClipFramesOfVersion1(styleFrameOfClipFrame, 4);
            Assert.AreEqual(4, forward.Length);
            for (int y = 0; y < 4; y++)
                Assert.AreEqual(LinearInterpolation.FrameOf(styleFrameOfClipFrame, y), forward[y], 0.0);
            // A held stretch maps to its last frame (the one convention): set frame 1 is at clip frame 2.
            CollectionAssert.AreEqual(new[] { 0.0, 2.0, 3.0, 4.0 }, forward);
        }

        [Test]
        public void Version1Alignment_ThatIsEmptyOrTooShort_IsRefused()
        {
            Assert.Throws<System.ArgumentException>(() => BindingMigration.ClipFramesOfVersion1(new double[0], 4));
            Assert.Throws<System.ArgumentException>(() => BindingMigration.ClipFramesOfVersion1(new[] { 0.0, 1.0 }, 1));
        }
    }
}

using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>The causal root skate correction (<see cref="RootSkateCorrection"/>) on precisely constructed feet.</summary>
    public class RootSkateCorrectionTests
    {
        const double Dt = 1.0 / 30;
        const double Tolerance = 1e-12;

        // A body gliding 1.5 cm a frame with both feet locked (the feet move with it: their skate is the glide plus whatever
        // the root was given). The root is given nothing until the skate was measured, then -1.5 cm every frame from the
        // stance's third frame on: the feet, and the body, stand still from then (the skate is taken one frame late).
        [Test]
        public void GlidingStance_TheRootTakesTheSkate_OneFrameLate()
        {
            const double glide = 1.5;
            var state = new RootSkateState();
            FootLockState left = default, right = default;
            for (int f = 0; f < 12; f++)
            {
                Vec3 change = RootSkateCorrection.Take(ref state, f > 0 ? Dt : 0);
                double expected = f >= 2 ? -glide : 0;
                Assert.AreEqual(expected, change.X, Tolerance, $"frame {f}: the root's extra step");
                Assert.AreEqual(0.0, change.Y, 0.0, "horizontal only");
                Measured(ref left, f > 0, glide + change.X);
                Measured(ref right, f > 0, glide + change.X);
                RootSkateCorrection.Measure(ref state, left, right, 1);
            }
            Assert.AreEqual(-glide * 10, RootSkateCorrection.Offset(state).X, 1e-9, "the offset so far: ten frames' glide");
        }

        // One foot locked and sliding 1 cm a frame, the other free, at half the IK's weight: the root takes half the
        // locked foot's skate; a frame without a locked foot leaves the offset where it is (no jump back between stances).
        [Test]
        public void SingleSupport_AtHalfWeight_TakesHalf_AndHoldsBetweenStances()
        {
            var state = new RootSkateState();
            FootLockState locked = default, free = default;
            Measured(ref locked, true, 1.0);
            RootSkateCorrection.Measure(ref state, locked, free, 0.5);
            Assert.AreEqual(-0.5, RootSkateCorrection.Take(ref state, Dt).X, Tolerance, "half of the 1 cm skate");
            Measured(ref locked, false, 0);
            RootSkateCorrection.Measure(ref state, locked, free, 0.5);
            Assert.AreEqual(0.0, RootSkateCorrection.Take(ref state, Dt).X, Tolerance, "no stance: nothing more");
            Assert.AreEqual(-0.5, RootSkateCorrection.Offset(state).X, Tolerance, "the offset held");
            RootSkateCorrection.Reset(ref state);
            Assert.AreEqual(0.0, RootSkateCorrection.Offset(state).X, 0.0, "a rebind forgets it");
        }

        static void Measured(ref FootLockState foot, bool stepped, double x)
        {
            foot.HasContactStep = stepped ? 1 : 0;
            foot.ContactStepX = x;
            foot.ContactStepZ = 0;
        }
    }
}

using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>
    /// The per-frame direction follower on constructed velocities (cm/s in the heading frame, 60 Hz steps): which table
    /// each set plays, the cross-fade between them, and that standing keeps the last direction.
    /// </summary>
    public class DirectionFollowerTests
    {
        const double Dt = 1.0 / 60;
        const double WalkCmPerSecond = 120;

        static void Walk(DirectionFollower follower, double seconds, double forward, double left)
        {
            for (int i = 0; i < (int)System.Math.Round(seconds / Dt); i++) follower.Step(Dt, forward, left);
        }

        [Test]
        public void ForwardSet_WalkingBackward_FadesToPostureOnly_AndStandingKeepsIt()
        {
            var follower = new DirectionFollower(new[] { TravelDirection.Forward }, TravelDirection.Forward);
            Walk(follower, 1, WalkCmPerSecond, 0);
            Assert.AreEqual(0, follower.PostureOnlyShare(0), "walking forward: the full table");
            Walk(follower, 3, -WalkCmPerSecond, 0);
            Assert.AreEqual(TravelDirection.Backward, follower.Direction);
            Assert.AreEqual(1, follower.PostureOnlyShare(0), "walking backward, the fade done: the posture-only table");
            Walk(follower, 2, 0, 0);
            Assert.AreEqual(TravelDirection.Backward, follower.Direction, "standing keeps the last direction");
            Assert.AreEqual(1, follower.PostureOnlyShare(0));
        }

        // Fade length: the share rises monotonically from 0 to 1 over exactly DefaultFadeSeconds after the switch.
        [Test]
        public void Switch_CrossFadesOverTheFadeTime()
        {
            var follower = new DirectionFollower(new[] { TravelDirection.Forward }, TravelDirection.Forward);
            int steps = 0;
            while (follower.Direction == TravelDirection.Forward && steps < 600) { follower.Step(Dt, -WalkCmPerSecond, 0); steps++; }
            Assert.Less(steps, 60, "the smoothed velocity (0.5 s) turns past the backward sector's edge within a second");
            double previous = follower.PostureOnlyShare(0);
            Assert.That(previous, Is.GreaterThan(0).And.LessThan(0.05), "the fade starts at the switch");
            int fadeSteps = 1;
            while (follower.PostureOnlyShare(0) < 1 && fadeSteps < 600)
            {
                follower.Step(Dt, -WalkCmPerSecond, 0);
                Assert.GreaterOrEqual(follower.PostureOnlyShare(0), previous, "monotone");
                previous = follower.PostureOnlyShare(0);
                fadeSteps++;
            }
            Assert.AreEqual(DirectionFollower.DefaultFadeSeconds / Dt, fadeSteps, 1, "steps until the share is 1");
        }

        // Sideways travel is a quarter turn: the forward set stays on its full table (DirectionRule), exactly.
        [TestCase(WalkCmPerSecond, TravelDirection.Left)]
        [TestCase(-WalkCmPerSecond, TravelDirection.Right)]
        public void ForwardSet_Strafing_KeepsTheFullTable(double left, TravelDirection expected)
        {
            var follower = new DirectionFollower(new[] { TravelDirection.Forward }, TravelDirection.Forward);
            Walk(follower, 3, 0, left);
            Assert.AreEqual(expected, follower.Direction);
            Assert.AreEqual(0, follower.PostureOnlyShare(0));
            Assert.IsFalse(follower.IsFading, "no fade was started");
        }

        // Two sets from opposite directions on a backward walk: the forward set plays its posture, the backward set whole;
        // the split puts each set's weight on its full slot (i) and its posture-only slot (n + i).
        [Test]
        public void Split_PutsEachSetsWeightOnItsSlots()
        {
            var follower = new DirectionFollower(new[] { TravelDirection.Forward, TravelDirection.Backward }, TravelDirection.Backward);
            var slots = new float[DirectionFollower.SlotCount(2)];
            follower.Split(new ArrayBuffer<float>(new[] { 0.25f, 0.75f }), new ArrayBuffer<float>(slots));
            CollectionAssert.AreEqual(new[] { 0f, 0.75f, 0.25f, 0f }, slots);
        }
    }
}

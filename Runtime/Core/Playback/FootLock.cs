using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>One foot's lock between frames. Plain, blittable fields, so a Unity job can keep it in a native array.</summary>
    public struct FootLockState
    {
        /// <summary>Where the ankle is held, horizontally (world units; Y unused): the styled ankle's place when the stance locked.</summary>
        public Vec3 Anchor;
        /// <summary>1 while the foot is locked (from full contact until its weight has faded to 0), else 0.</summary>
        public int Locked;
    }

    /// <summary>
    /// Where a styled foot is planted, frame by frame (contact state made explicit, as in motion-matching
    /// controllers: lock on contact, hold, release): when the neutral's contact weight reaches full, the styled ankle's
    /// horizontal place is locked in world space and held while the stance lasts, at the neutral ankle's height (the
    /// neutral's floor). Before the lock the goal tracks the styled foot (so only the height is corrected while the
    /// weight eases in); after it the place is held while the weight eases out. Held in world space rather than
    /// following the neutral's foot because the style changes the stride: root motion scaled to the style's speed
    /// (elderly: 0.63 of the neutral's stride) would drag a foot that follows the neutral's by the difference.
    /// Feed the goal to <see cref="FootPlantSolver"/> or to a humanoid IK goal. Allocation-free.
    /// </summary>
    public static class FootLock
    {
        /// <summary>Contact weight at or above which a foot counts as fully planted and locks.</summary>
        public const double LockWeight = 0.999;

        /// <summary>Advances one foot by one frame and returns its plant goal.</summary>
        /// <param name="state">The foot's lock, updated.</param>
        /// <param name="contactWeight">The neutral's contact weight now, 0..1 (<see cref="ContactTable"/>).</param>
        /// <param name="neutralAnkle">The ankle's world position in the neutral pose now (its height is the floor's).</param>
        /// <param name="styledAnkle">The ankle's world position in the styled pose now.</param>
        /// <param name="ikWeight">Overall weight of the correction, 0..1.</param>
        public static FootPlantGoal Step(ref FootLockState state, double contactWeight, Vec3 neutralAnkle, Vec3 styledAnkle, double ikWeight)
        {
            double w = contactWeight > 0 ? (contactWeight < 1 ? contactWeight : 1) : 0;
            if (w <= 0) state.Locked = 0;
            if (state.Locked == 0)
            {
                state.Anchor = new Vec3(styledAnkle.X, 0, styledAnkle.Z);
                if (w >= LockWeight) state.Locked = 1;
            }
            double k = ikWeight > 0 ? (ikWeight < 1 ? ikWeight : 1) : 0;
            return new FootPlantGoal { AnkleTarget = new Vec3(state.Anchor.X, neutralAnkle.Y, state.Anchor.Z), ContactWeight = w * k };
        }
    }
}

using System;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// Step 1 of <c>FootPlantCorrection</c>, Etemad and Arya's remedy: the skate trajectory of the stance
    /// foot over its stance is subtracted from the root's horizontal path.
    /// </summary>
    /// <remarks>
    /// The skate is taken frame by frame (the planted point's horizontal step) and accumulated, so within a stance
    /// the root offset is minus that stance's skate trajectory and between stances it holds its last value: snapping
    /// back to zero when a stance ends would put a jump in the root path (an optional decay lets the offset relax
    /// toward the original path instead, see <c>CorrectionOptions.RootOffsetDecaySeconds</c>). Only steps
    /// within a contact count; a touch-down frame's step is the landing. In double support the feet's steps are
    /// averaged. Each frame's change is limited so that the corrected root never steps further in one frame than
    /// the uncorrected root's largest step; what is held back is applied in the next frames.
    /// </remarks>
    internal static class RootSkateCorrection
    {
        /// <summary>Adds the root offsets to <paramref name="values"/> (the clip's channels, frame-major) in place.</summary>
        public static void Apply(double[] values, MotionClip clip, int root, FootTrajectories paths, FootContacts contacts, double weight, double decaySeconds)
        {
            int frames = clip.FrameCount;
            if (frames < 2 || weight <= 0) return;
            double maxStep = 0;
            for (int f = 1; f < frames; f++) maxStep = Math.Max(maxStep, Vec3.Distance(paths.Root[f], paths.Root[f - 1]));

            var offsets = new Vec3[frames];
            Vec3 desired = Vec3.Zero, applied = Vec3.Zero;
            double keep = decaySeconds > 0 ? Math.Exp(-1.0 / (decaySeconds * clip.FrameRate)) : 1.0;
            for (int f = 1; f < frames; f++)
            {
                desired *= keep;
                Vec3 sum = Vec3.Zero;
                int planted = 0;
                for (int leg = 0; leg < contacts.Count; leg++)
                {
                    bool[] on = contacts[leg].InContact;
                    if (!on[f] || !on[f - 1]) continue;
                    sum += paths.SlideStep(leg, f, contacts.AnkleFloorCm, contacts.ToeFloorCm);
                    planted++;
                }
                if (planted > 0) desired -= sum * (weight / planted);
                Vec3 wanted = desired - applied;
                applied += wanted * StepShare(paths.Root[f] - paths.Root[f - 1], wanted, maxStep);
                offsets[f] = applied;
            }

            Skeleton skeleton = clip.Skeleton;
            int cx = skeleton.PositionChannel(root, 0), cy = skeleton.PositionChannel(root, 1), cz = skeleton.PositionChannel(root, 2);
            int channels = skeleton.ChannelCount;
            for (int f = 1; f < frames; f++)
            {
                // Offsets are world-space; the root's position channels live in its parent's frame. A component
                // along an axis without a position channel cannot be expressed and is dropped.
                Vec3 local = paths.RootParentRotation[f].Conjugate().Rotate(offsets[f]);
                int b = f * channels;
                if (cx >= 0) values[b + cx] += local.X;
                if (cy >= 0) values[b + cy] += local.Y;
                if (cz >= 0) values[b + cz] += local.Z;
            }
        }

        // Largest s in [0, 1] with |step + s * change| <= limit (given |step| <= limit): the share of the wanted
        // change that keeps this frame's root step within the uncorrected path's largest.
        static double StepShare(Vec3 step, Vec3 change, double limit)
        {
            double cc = change.LengthSquared;
            if (cc == 0 || (step + change).LengthSquared <= limit * limit) return 1;
            double sc = Vec3.Dot(step, change);
            double disc = sc * sc - cc * (step.LengthSquared - limit * limit);
            double s = (-sc + Math.Sqrt(Math.Max(0, disc))) / cc;
            return s < 0 ? 0 : s > 1 ? 1 : s;
        }
    }
}

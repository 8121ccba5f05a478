using System;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// Per frame of one foot: how strongly it is planted (0..1) and the world offset from its animated ankle to its
    /// planted ankle. Built once per clip so the per-frame solve only reads two arrays.
    /// </summary>
    /// <remarks>
    /// The planted position is where the foot was at the contact's start, held per point in contact: the offset is
    /// minus the horizontal distance the point in contact (heel, later toe) has slid since the contact began, so
    /// each point stays still while it carries the foot and the foot still rolls from heel to toe. Shifting the
    /// ankle by the offset moves the toe with it because the foot's world rotation is kept. After the contact the
    /// last offset is held while the weight fades, so the released foot eases back to its animation; before it the
    /// offset is zero and only the soft limit fades in. Outside the contacts a foot below the floor is lifted onto it.
    /// </remarks>
    internal sealed class PlantSchedule
    {
        PlantSchedule(double[] weight, Vec3[] offset, double[] footYaw)
        {
            Weight = weight;
            Offset = offset;
            FootYaw = footYaw;
        }

        /// <summary>Contact weight per frame, 0..1.</summary>
        public double[] Weight { get; }
        /// <summary>Planted minus animated ankle position per frame, world cm.</summary>
        public Vec3[] Offset { get; }
        /// <summary>
        /// Turn of the foot about the world vertical per frame, radians (applied before the IK weight): while the toe carries
        /// the foot and the heel is down too, the foot is turned about the pinned toe so the heel stays where it came down.
        /// </summary>
        public double[] FootYaw { get; }

        public static PlantSchedule Build(FootTrajectories paths, FootContacts contacts, int leg, int blendInFrames, int blendOutFrames, bool liftOutOfFloor)
        {
            int frames = contacts.FrameCount;
            var weight = new double[frames];
            var offset = new Vec3[frames];
            var yaw = new double[frames];
            foreach (ContactInterval contact in contacts[leg].Intervals)
            {
                var stance = new StanceState();
                for (int f = contact.StartFrame; f <= contact.EndFrame; f++)
                {
                    Vec3 ankle = paths.Ankle[leg][f], toe = paths.Toe[leg][f];
                    int before = f > 0 ? f - 1 : f;
                    double lift = liftOutOfFloor ? paths.Penetration(leg, f, contacts.AnkleFloorCm, contacts.ToeFloorCm) : 0;
                    StanceStep.Step(ref stance, ankle, toe, paths.Ankle[leg][before], paths.Toe[leg][before], f > 0,
                        contacts.AnkleFloorCm, contacts.ToeFloorCm, paths.ToeDownCm, lift, out offset[f], out yaw[f]);
                    weight[f] = 1;
                }
                for (int k = 1; k <= blendInFrames; k++)
                {
                    int f = contact.StartFrame - k;
                    if (f < 0) break;
                    // An earlier contact's fade-out may already hold this frame; keep the stronger claim.
                    double w = Ease(1.0 - (double)k / (blendInFrames + 1));
                    if (w > weight[f]) { offset[f] = offset[f] * (weight[f] / w); weight[f] = w; }
                }
                Vec3 last = offset[contact.EndFrame];
                double lastYaw = yaw[contact.EndFrame];
                for (int k = 1; k <= blendOutFrames; k++)
                {
                    int f = contact.EndFrame + k;
                    if (f >= frames) break;
                    double w = Ease(1.0 - (double)k / (blendOutFrames + 1));
                    if (w > weight[f]) { offset[f] = last; yaw[f] = lastYaw; weight[f] = w; }
                }
            }
            if (liftOutOfFloor) LiftFreeFrames(paths, contacts, leg, weight, offset);
            return new PlantSchedule(weight, offset, yaw);
        }

        /// <summary>
        /// Raises the foot out of the floor on frames outside the contacts too. A styled leg often reaches the floor a few
        /// frames before the neutral's contact starts (heel strike), and sank there by up to 1.7 cm (elderly on dataset-2
        /// neutrals). A free frame gets weight 1 and a pure lift. A fading frame is solved at full weight toward where
        /// its fade was heading (its offset scaled by its weight) plus the lift: the IK blends rotations, not positions, so
        /// at a low weight a lift divided by the weight (5-11 cm at weight 0.16) left the foot up to 0.8 cm in the floor.
        /// The lift is the penetration itself, so it is 0 where the foot crosses the floor level and the correction starts
        /// and stops without a step.
        /// </summary>
        static void LiftFreeFrames(FootTrajectories paths, FootContacts contacts, int leg, double[] weight, Vec3[] offset)
        {
            FootContactTrack track = contacts[leg];
            for (int f = 0; f < weight.Length; f++)
            {
                if (track.InContact[f]) continue; // lifted above
                double lift = paths.Penetration(leg, f, contacts.AnkleFloorCm, contacts.ToeFloorCm);
                if (!(lift > 0)) continue;
                Vec3 fading = offset[f] * weight[f];
                if (fading.Y >= lift) continue;
                weight[f] = 1;
                offset[f] = new Vec3(fading.X, lift, fading.Z);
            }
        }

        static double Ease(double t) => StanceStep.Ease(t);
    }
}

#nullable enable
using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Feet
{
    /// <summary>
    /// Foot-plant cleanup of a whole clip, frame by frame with the runtime's own steps (one implementation offline and at
    /// run time): (1) the root takes the stance feet's skate out of its path (Etemad and Arya's correction,
    /// <see cref="RootSkateCorrection"/>), (2) each leg is planted by <see cref="FootLock"/> and solved by two-bone IK. The
    /// result is written back to the BVH channels.
    /// </summary>
    /// <remarks>
    /// <para>The root is the first joint whose position channels vary (<see cref="MotionRoot.Find"/>). The contacts'
    /// flags become weights eased over the blend times (as the player's contact table is baked), and their floor levels
    /// stand in for the neutral's feet in <see cref="FootLock"/>: while a contact holds, the point in contact (heel, then
    /// toe) stays where the foot touched down, raised out of the floor if it sank below; at the contact's end the lock's
    /// offset is released from rest and decays onto the animation (inertialised), so neither a lock nor a release pops.</para>
    /// <para>Only the root joint's position channels and the hip, knee and ankle rotation channels change, so every bone
    /// keeps its length. Rotations are decoded to Euler angles in each joint's channel order, each frame nearest to
    /// the previous output frame: those channels come out unwrapped (no 360 degree jumps), even where the input
    /// wrapped. The ankle's local rotation is recomputed so the foot keeps its animated world orientation; toes and
    /// everything else keep their local channels.</para>
    /// <para>The knee keeps its animated side (the pole is the animated knee's direction across the hip-ankle line,
    /// nudged toward the toes so a straight leg still has one), and a soft limit keeps it from snapping straight.</para>
    /// </remarks>
    public static class FootPlantCorrection
    {
        /// <summary>Corrects <paramref name="clip"/> and returns the corrected copy (the input is not changed).</summary>
        /// <param name="clip">The motion to clean up.</param>
        /// <param name="legs">Its legs.</param>
        /// <param name="contacts">When the feet are planted: detected on this clip, or on the neutral it was made from.</param>
        /// <param name="options">Settings, or null for <see cref="CorrectionOptions.Default"/>.</param>
        /// <exception cref="ArgumentException">Contacts of another length; a hip, knee or ankle without three rotation
        /// channels; or an option out of range.</exception>
        public static MotionClip Apply(MotionClip clip, LegRig legs, FootContacts contacts, CorrectionOptions? options = null)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (legs == null) throw new ArgumentNullException(nameof(legs));
            if (contacts == null) throw new ArgumentNullException(nameof(contacts));
            options ??= CorrectionOptions.Default;
            options.Validate();
            if (contacts.FrameCount != clip.FrameCount)
                throw new ArgumentException($"The contacts cover {contacts.FrameCount} frames, the clip '{clip.Name}' has {clip.FrameCount}.", nameof(contacts));
            Skeleton skeleton = clip.Skeleton;
            for (int leg = 0; leg < legs.Count; leg++)
            {
                RequireEuler(skeleton, legs[leg].Hip);
                RequireEuler(skeleton, legs[leg].Knee);
                RequireEuler(skeleton, legs[leg].Ankle);
            }

            var values = (double[])clip.Values.Clone();
            int blendIn = (int)Math.Round(options.BlendInSeconds * clip.FrameRate);
            int blendOut = (int)Math.Round(options.BlendOutSeconds * clip.FrameRate);
            var weights = new double[legs.Count][];
            for (int leg = 0; leg < legs.Count; leg++) weights[leg] = EasedWeights(contacts[leg].InContact, blendIn, blendOut);

            // The runtime's plant (FootLock) and root correction (RootSkateCorrection), stepped over the clip: the contacts'
            // floors stand in for the neutral's feet.
            var settings = new FootPlantSettings { SoftFraction = options.SoftFraction, KneeForwardBiasFraction = options.KneeForwardBiasFraction };
            var plant = new BvhFootPlant(legs, settings, options.CorrectRoot ? MotionRoot.Find(clip) : -1, options.RootCorrectionWeight, options.RootOffsetDecaySeconds);
            var positions = new Vec3[skeleton.JointCount];
            var rotations = new Quat[skeleton.JointCount];
            var ankleFloor = new double[legs.Count];
            var toeFloor = new double[legs.Count];
            var weightNow = new double[legs.Count];
            for (int leg = 0; leg < legs.Count; leg++) { ankleFloor[leg] = contacts.AnkleFloorCm; toeFloor[leg] = contacts.ToeFloorCm; }
            double dt = 1.0 / clip.FrameRate;
            for (int f = 0; f < clip.FrameCount; f++)
            {
                // This frame is still the input here; only earlier frames hold output yet.
                ForwardKinematics.World(skeleton, clip.Frame(f), positions, rotations);
                for (int leg = 0; leg < legs.Count; leg++) weightNow[leg] = weights[leg][f];
                plant.Step(values, clip, f, positions, rotations, weightNow, ankleFloor, toeFloor, f > 0 ? dt : 0, 1);
            }
            return new MotionClip(clip.Name, skeleton, clip.FrameRate, clip.FrameCount, values);
        }

        /// <summary>
        /// Contact weights per frame: 1 in contact, eased to 0 over <paramref name="blendIn"/> frames before each contact and
        /// <paramref name="blendOut"/> after it (smoothstep, as <see cref="MotionStyle.Core.Playback.ContactTable"/> bakes them for the player).
        /// </summary>
        internal static double[] EasedWeights(bool[] inContact, int blendIn, int blendOut)
        {
            int frames = inContact.Length;
            var weight = new double[frames];
            for (int f = 0; f < frames; f++)
            {
                if (inContact[f]) { weight[f] = 1; continue; }
                double w = 0;
                for (int k = 1; k <= blendOut && f - k >= 0; k++)
                    if (inContact[f - k]) { w = StanceStep.Ease(1.0 - (double)k / (blendOut + 1)); break; }
                for (int k = 1; k <= blendIn && f + k < frames; k++)
                    if (inContact[f + k]) { w = Math.Max(w, StanceStep.Ease(1.0 - (double)k / (blendIn + 1))); break; }
                weight[f] = w;
            }
            return weight;
        }

        /// <summary>
        /// Solves one leg of frame <paramref name="f"/> toward <paramref name="goal"/> and writes the hip, knee and ankle
        /// channels into <paramref name="values"/> (the foot keeps its world orientation, turned by
        /// <paramref name="footYaw"/> radians about the vertical before the solve); <paramref name="positions"/> and
        /// <paramref name="rotations"/> are the frame's world pose. Shared by this whole-clip correction and the runtime's
        /// per-frame plant on BVH.
        /// </summary>
        internal static void SolveLegFrame(double[] values, MotionClip clip, int f, LegJoints leg, in FootPlantGoal goal, in FootPlantSettings settings,
            Vec3[] positions, Quat[] rotations, double footYaw = 0)
        {
            // The player turns the planted foot the same way (HumanFoot.Turned, StyleJob).
            Quat footRotation = footYaw != 0 ? Quat.TurnedAboutVertical(footYaw, rotations[leg.Ankle]) : rotations[leg.Ankle];
            var pose = new LegPose
            {
                HipPosition = positions[leg.Hip],
                KneePosition = positions[leg.Knee],
                AnklePosition = positions[leg.Ankle],
                ToePosition = leg.HasToe ? positions[leg.Toe] : positions[leg.Ankle],
                HipRotation = rotations[leg.Hip],
                KneeRotation = rotations[leg.Knee],
                AnkleRotation = footRotation,
            };
            FootPlantSolver.Solve(pose, goal, settings, out LegCorrection solved);

            // A change of a joint's world rotation turns its whole subtree, so the parents of knee and ankle (the
            // hip and knee themselves, or twist joints between) are their old world rotations turned by that change.
            Skeleton skeleton = clip.Skeleton;
            Quat hipDelta = solved.HipRotation * pose.HipRotation.Conjugate();
            Quat kneeDelta = solved.KneeRotation * pose.KneeRotation.Conjugate();
            Quat hipLocal = FootPlantSolver.ToLocal(ParentWorld(skeleton, rotations, leg.Hip), solved.HipRotation);
            Quat kneeLocal = FootPlantSolver.ToLocal(hipDelta * ParentWorld(skeleton, rotations, leg.Knee), solved.KneeRotation);
            Quat ankleLocal = FootPlantSolver.ToLocal(kneeDelta * ParentWorld(skeleton, rotations, leg.Ankle), pose.AnkleRotation);
            WriteEuler(values, clip, f, leg.Hip, hipLocal);
            WriteEuler(values, clip, f, leg.Knee, kneeLocal);
            WriteEuler(values, clip, f, leg.Ankle, ankleLocal);
        }

        static Quat ParentWorld(Skeleton skeleton, Quat[] rotations, int joint)
        {
            int parent = skeleton.Joints[joint].Parent;
            return parent >= 0 ? rotations[parent] : Quat.Identity;
        }

        static void WriteEuler(double[] values, MotionClip clip, int f, int joint, Quat local)
        {
            Skeleton skeleton = clip.Skeleton;
            ReadOnlySpan<int> channels = skeleton.RotationChannels(joint);
            int channelCount = skeleton.ChannelCount;
            // Frame 0 decodes nearest to its own input angles, later frames nearest to the previous output frame.
            int previousBase = (f > 0 ? f - 1 : 0) * channelCount;
            Span<double> previous = stackalloc double[3];
            Span<double> angles = stackalloc double[3];
            for (int i = 0; i < 3; i++) previous[i] = values[previousBase + channels[i]];
            Euler.FromQuat(local, skeleton.RotationAxes(joint), previous, angles);
            for (int i = 0; i < 3; i++) values[f * channelCount + channels[i]] = angles[i];
        }

        static void RequireEuler(Skeleton skeleton, int joint)
        {
            if (skeleton.RotationAxes(joint).Length != 3)
                throw new ArgumentException(
                    $"Joint '{skeleton.Joints[joint].Name}' has {skeleton.RotationAxes(joint).Length} rotation channels; foot-plant correction writes three.",
                    nameof(skeleton));
        }
    }
}

using System;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// The bound neutral's foot contacts tabulated for playback: a two-channel table (0 left, 1 right, as in
    /// <see cref="LegRig"/>) of contact weights 0..1, 1 in stance and eased to 0 over a blend time on each side with a
    /// smoothstep, so the IK fades in and out without a kink. Sampled with <see cref="TableSampling"/> like a style
    /// table. Built once at bind time.
    /// </summary>
    public static class ContactTable
    {
        /// <summary>Channels per sample: one per foot.</summary>
        public const int Channels = 2;
        /// <summary>Stance share of a walk's cycle assumed when no contacts were measured (about 60 % at normal speed).</summary>
        public const double DefaultStanceFraction = 0.6;
        /// <summary>Blend on each side of a stance, in cycles, when contacts are assumed from the phase.</summary>
        public const double DefaultBlendCycles = 0.05;
        /// <summary>
        /// Ease time of measured contacts' weights before and after each stance, seconds (3 frames at 30 fps): the one value
        /// the player (<see cref="FootContactChoice"/>), <c>apply --runtime</c> and the offline correction's defaults use.
        /// </summary>
        internal const double DefaultBlendSeconds = 0.1;

        /// <summary>
        /// Weights from measured contacts, one sample per frame on the neutral clip's normalised time. For a looped
        /// clip the table is periodic (the last frame, which repeats the first, is dropped) and the ramps wrap across
        /// the seam.
        /// </summary>
        /// <param name="contacts">The neutral clip's contacts.</param>
        /// <param name="blendSeconds">Ease time before and after each stance, seconds (<see cref="DefaultBlendSeconds"/> everywhere the package calls it).</param>
        /// <param name="looped">Whether the clip loops.</param>
        /// <param name="slot">Receives the table's slot (start 0, coordinate clip time).</param>
        /// <exception cref="ArgumentException">Fewer than 2 frames.</exception>
        public static float[] FromContacts(FootContacts contacts, double blendSeconds, bool looped, out StyleSlot slot)
        {
            if (contacts == null) throw new ArgumentNullException(nameof(contacts));
            int frames = contacts.FrameCount;
            if (frames < 2) throw new ArgumentException($"Contacts cover {frames} frame(s); at least 2 are needed.", nameof(contacts));
            int samples = looped ? frames - 1 : frames;
            int blend = Math.Max(0, (int)Math.Round(blendSeconds * contacts.FrameRate));
            var values = new float[samples * Channels];
            for (int foot = 0; foot < Channels; foot++)
            {
                bool[] on = contacts[foot].InContact;
                for (int k = 0; k < samples; k++)
                {
                    double w = 0;
                    for (int j = -blend; j <= blend && w < 1; j++)
                    {
                        int f = k + j;
                        if (looped) f = ((f % samples) + samples) % samples;
                        else if (f < 0 || f >= frames) continue;
                        if (!on[f]) continue;
                        double candidate = Ease(1.0 - Math.Abs(j) / (double)(blend + 1));
                        if (candidate > w) w = candidate;
                    }
                    values[k * Channels + foot] = (float)w;
                }
            }
            slot = new StyleSlot(0, samples, looped, TableCoordinate.ClipTime);
            return values;
        }

        /// <summary>
        /// Weights assumed from the gait phase alone, for a neutral walk whose contacts were not measured: phase 0 is
        /// the left foot's mid-swing, so the left foot stands around phase 0.5 and the right around 0.
        /// </summary>
        /// <param name="samples">Phase samples, at least 4.</param>
        /// <param name="stanceFraction">Share of a cycle each foot stands, 0..1.</param>
        /// <param name="blendCycles">Ease time on each side of a stance, cycles.</param>
        /// <param name="slot">Receives the table's slot (start 0, periodic, coordinate gait phase).</param>
        public static float[] FromGaitPhase(int samples, double stanceFraction, double blendCycles, out StyleSlot slot)
        {
            if (samples < 4) throw new ArgumentOutOfRangeException(nameof(samples), samples, "At least 4 phase samples are needed.");
            if (!(stanceFraction >= 0 && stanceFraction <= 1)) throw new ArgumentOutOfRangeException(nameof(stanceFraction), stanceFraction, "Stance fraction must be 0..1.");
            if (!(blendCycles >= 0 && blendCycles < 0.5)) throw new ArgumentOutOfRangeException(nameof(blendCycles), blendCycles, "Blend must be 0..0.5 cycles.");
            var values = new float[samples * Channels];
            double halfStance = 0.5 * stanceFraction;
            for (int k = 0; k < samples; k++)
            {
                double phase = k / (double)samples;
                values[k * Channels + LegRig.LeftIndex] = (float)StanceWeight(CyclicDistance(phase, 0.5), halfStance, blendCycles);
                values[k * Channels + LegRig.RightIndex] = (float)StanceWeight(CyclicDistance(phase, 0.0), halfStance, blendCycles);
            }
            slot = new StyleSlot(0, samples, true, TableCoordinate.GaitPhase);
            return values;
        }

        static double StanceWeight(double distance, double halfStance, double blend)
        {
            if (distance <= halfStance) return 1;
            if (blend <= 0) return 0;
            return Ease(1.0 - (distance - halfStance) / blend);
        }

        static double CyclicDistance(double a, double b)
        {
            double d = Math.Abs(a - b) % 1.0;
            return d > 0.5 ? 1.0 - d : d;
        }

        // The plant's one smoothstep (zero slope at both ends), as the offline correction eases its contacts.
        static double Ease(double t) => StanceStep.Ease(t);
    }
}

using System;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Feet
{
    /// <summary>
    /// Measures foot skate: how far a planted foot slides over the floor, and how deep it sinks below it.
    /// </summary>
    /// <remarks>
    /// The point measured at each contact frame is the one in contact, whichever of ankle and toe is nearer its
    /// floor (see <see cref="FootContacts.AnkleFloorCm"/>): at heel strike the heel pivots and the toe legitimately
    /// sweeps forward, at push-off the reverse, so measuring a fixed point would count a rolling foot as skating.
    /// A slide sample is the horizontal step of that point from the previous frame, taken only when the previous
    /// frame belongs to the same contact.
    /// </remarks>
    public static class SkateMetric
    {
        /// <summary>Measures <paramref name="clip"/>'s skate during <paramref name="contacts"/>.</summary>
        /// <param name="clip">The motion.</param>
        /// <param name="legs">Its legs.</param>
        /// <param name="contacts">Contacts, usually detected on this clip or on the neutral it was made from; their
        /// floor levels are the reference for penetration.</param>
        /// <exception cref="ArgumentException">The contacts cover a different number of frames than the clip.</exception>
        public static SkateReport Measure(MotionClip clip, LegRig legs, FootContacts contacts)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (legs == null) throw new ArgumentNullException(nameof(legs));
            if (contacts == null) throw new ArgumentNullException(nameof(contacts));
            if (contacts.FrameCount != clip.FrameCount)
                throw new ArgumentException($"The contacts cover {contacts.FrameCount} frames, the clip '{clip.Name}' has {clip.FrameCount}.", nameof(contacts));
            FootTrajectories paths = FootTrajectories.Compute(clip, legs);
            var feet = new Accumulator[legs.Count];
            var all = new Accumulator();
            for (int leg = 0; leg < legs.Count; leg++)
            {
                bool[] on = contacts[leg].InContact;
                var acc = new Accumulator();
                for (int f = 0; f < clip.FrameCount; f++)
                {
                    if (!on[f]) continue;
                    double depth = paths.Penetration(leg, f, contacts.AnkleFloorCm, contacts.ToeFloorCm);
                    acc.AddContactFrame(depth);
                    all.AddContactFrame(depth);
                    if (f > 0 && on[f - 1])
                    {
                        double slide = FootTrajectories.Horizontal(paths.SlideStep(leg, f, contacts.AnkleFloorCm, contacts.ToeFloorCm));
                        acc.AddSlide(slide);
                        all.AddSlide(slide);
                    }
                }
                feet[leg] = acc;
            }
            double rate = clip.FrameRate;
            return new SkateReport(feet[0].ToSkate(clip.FrameCount, rate), feet[1].ToSkate(clip.FrameCount, rate),
                all.ToSkate(clip.FrameCount * legs.Count, rate));
        }

        struct Accumulator
        {
            int _contactFrames, _slides;
            double _slideSum, _slideMax, _depthSum, _depthMax;

            public void AddContactFrame(double depth)
            {
                _contactFrames++;
                _depthSum += depth;
                _depthMax = Math.Max(_depthMax, depth);
            }

            public void AddSlide(double slide)
            {
                _slides++;
                _slideSum += slide;
                _slideMax = Math.Max(_slideMax, slide);
            }

            public FootSkate ToSkate(int frameCount, double rate) => new FootSkate(frameCount, _contactFrames, _slides,
                _slides > 0 ? _slideSum / _slides : 0, _slideMax, rate,
                _contactFrames > 0 ? _depthSum / _contactFrames : 0, _depthMax);
        }
    }
}

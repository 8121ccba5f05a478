using System.Globalization;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Authoring.Feet
{
    /// <summary>Foot skate of one foot (or of both, pooled) over a clip.</summary>
    public sealed class FootSkate
    {
        internal FootSkate(int frameCount, int contactFrames, int slideSamples, double meanSlideCmPerFrame, double maxSlideCmPerFrame,
            double frameRate, double meanPenetrationCm, double maxPenetrationCm)
        {
            FrameCount = frameCount;
            ContactFrames = contactFrames;
            SlideSamples = slideSamples;
            MeanSlideCmPerFrame = meanSlideCmPerFrame;
            MaxSlideCmPerFrame = maxSlideCmPerFrame;
            MeanSlideCmPerSecond = meanSlideCmPerFrame * frameRate;
            MaxSlideCmPerSecond = maxSlideCmPerFrame * frameRate;
            MeanPenetrationCm = meanPenetrationCm;
            MaxPenetrationCm = maxPenetrationCm;
        }

        /// <summary>Frames considered (per foot; twice the clip's frames for the pooled figure).</summary>
        public int FrameCount { get; }
        /// <summary>Frames in contact.</summary>
        public int ContactFrames { get; }
        /// <summary>Share of frames in contact, 0..1 (0 for an empty clip).</summary>
        public double ContactShare => FrameCount > 0 ? (double)ContactFrames / FrameCount : 0;
        /// <summary>Frame-to-frame steps measured: contact frames that follow another frame of the same contact.</summary>
        public int SlideSamples { get; }
        /// <summary>Mean horizontal slide of the planted point per contact frame, cm/frame (0 without samples).</summary>
        public double MeanSlideCmPerFrame { get; }
        /// <summary>Largest horizontal slide in one contact frame, cm/frame.</summary>
        public double MaxSlideCmPerFrame { get; }
        /// <summary>Mean slide speed, cm/s.</summary>
        public double MeanSlideCmPerSecond { get; }
        /// <summary>Largest slide speed, cm/s.</summary>
        public double MaxSlideCmPerSecond { get; }
        /// <summary>Mean depth below the floor level over contact frames, cm (frames above the floor count as 0).</summary>
        public double MeanPenetrationCm { get; }
        /// <summary>Largest depth below the floor level in any contact frame, cm.</summary>
        public double MaxPenetrationCm { get; }

        /// <inheritdoc />
        public override string ToString() => string.Format(CultureInfo.InvariantCulture,
            "contact {0}/{1} frames ({2:P0}); slide mean {3:F3} cm/frame ({4:F2} cm/s), max {5:F3} cm/frame ({6:F2} cm/s); penetration mean {7:F3} cm, max {8:F3} cm",
            ContactFrames, FrameCount, ContactShare, MeanSlideCmPerFrame, MeanSlideCmPerSecond, MaxSlideCmPerFrame, MaxSlideCmPerSecond,
            MeanPenetrationCm, MaxPenetrationCm);
    }

    /// <summary>Foot skate per foot and for both feet together, from <see cref="SkateMetric.Measure"/>.</summary>
    public sealed class SkateReport
    {
        readonly FootSkate[] _feet;

        internal SkateReport(FootSkate left, FootSkate right, FootSkate overall)
        {
            _feet = new[] { left, right };
            Overall = overall;
        }

        /// <summary>The left foot.</summary>
        public FootSkate Left => _feet[LegRig.LeftIndex];
        /// <summary>The right foot.</summary>
        public FootSkate Right => _feet[LegRig.RightIndex];
        /// <summary>Foot <paramref name="index"/>: 0 left, 1 right.</summary>
        public FootSkate this[int index] => _feet[index];
        /// <summary>Both feet pooled: every contact frame of either foot is one sample.</summary>
        public FootSkate Overall { get; }

        /// <inheritdoc />
        public override string ToString() => $"left: {Left}\nright: {Right}\noverall: {Overall}";
    }
}

using System;
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// The figures of a planted foot (issue 12): median horizontal speed of the toe while it is down (within 1 cm of
    /// its floor) and of the heel (ankle) while it is down, cm/s, and the deepest either goes below its floor, cm.
    /// </summary>
    readonly struct StanceFootMeasure
    {
        /// <summary>Stance, as in the issue: within 1 cm of the point's floor level.</summary>
        public const double DownCm = 1.0;

        public StanceFootMeasure(int toeFrames, double toeSlide, int heelFrames, double heelSlide, double deepest)
        {
            ToeFrames = toeFrames;
            ToeSlideCmPerSecond = toeSlide;
            HeelFrames = heelFrames;
            HeelSlideCmPerSecond = heelSlide;
            DeepestCm = deepest;
        }

        public int ToeFrames { get; }
        public double ToeSlideCmPerSecond { get; }
        public int HeelFrames { get; }
        public double HeelSlideCmPerSecond { get; }
        public double DeepestCm { get; }

        /// <summary>Measures <paramref name="clip"/> against the floors <paramref name="ankleFloorCm"/> and <paramref name="toeFloorCm"/>.</summary>
        public static StanceFootMeasure Of(MotionClip clip, double ankleFloorCm, double toeFloorCm)
        {
            LegRig legs = LegDetection.Detect(clip.Skeleton);
            Vec3[] world = ForwardKinematics.WorldPositions(clip);
            int joints = clip.Skeleton.JointCount;
            var toeSpeeds = new List<double>();
            var heelSpeeds = new List<double>();
            double deepest = 0;
            for (int leg = 0; leg < legs.Count; leg++)
                for (int f = 0; f < clip.FrameCount; f++)
                {
                    Vec3 toe = world[f * joints + legs[leg].Toe], ankle = world[f * joints + legs[leg].Ankle];
                    deepest = Math.Max(deepest, Math.Max(toeFloorCm - toe.Y, ankleFloorCm - ankle.Y));
                    if (ankle.Y - ankleFloorCm < DownCm) heelSpeeds.Add(Speed(world, joints, legs[leg].Ankle, f, clip));
                    if (toe.Y - toeFloorCm < DownCm) toeSpeeds.Add(Speed(world, joints, legs[leg].Toe, f, clip));
                }
            return new StanceFootMeasure(toeSpeeds.Count, Median(toeSpeeds), heelSpeeds.Count, Median(heelSpeeds), deepest);
        }

        public override string ToString() =>
            $"toe down {ToeFrames} frames, median slide {ToeSlideCmPerSecond:F2} cm/s; heel down {HeelFrames} frames, median {HeelSlideCmPerSecond:F2} cm/s; deepest {DeepestCm:F2} cm below the floor";

        static double Median(List<double> values)
        {
            if (values.Count == 0) return 0;
            values.Sort();
            return values[values.Count / 2];
        }

        // Central difference of the horizontal position (one-sided at the clip's ends).
        static double Speed(Vec3[] world, int joints, int joint, int f, MotionClip clip)
        {
            int a = Math.Max(0, f - 1), b = Math.Min(clip.FrameCount - 1, f + 1);
            Vec3 d = world[b * joints + joint] - world[a * joints + joint];
            return Math.Sqrt(d.X * d.X + d.Z * d.Z) * clip.FrameRate / (b - a);
        }
    }
}

using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Features;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    /// <summary>
    /// The slow, shuffling elderly walk applied to a neutral (shipped clips): the corrected stance toe must slide no more
    /// than real mocap's, and the feet must not sink into the floor.
    /// </summary>
    public class ShufflingGaitFootPlantTests
    {
        // Stance, as in the issue: the toe within 1 cm of its floor level. Real takes' median stance toe speed on
        // dataset 2 (measured 2026-12-17): neutral 1.1-1.2 cm/s, elderly 1.4-1.6 cm/s; the corrected output may not exceed the neutral's.
        const double StanceToeHeightCm = 1.0;
        const double RealNeutralToeSlideCmPerSecond = 1.2;
        // Real takes never go below their floor by more than 0.1 cm; before lifting free frames the output sank 1.7 cm.
        // 0.5 cm leaves room for the IK's soft limit near full extension (measured up to 0.3 cm on this pair).
        const double MaxPenetrationCm = 0.5;
        const double MaxHeelSlideCmPerSecond = 7.5;

        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        [Test]
        public void ElderlyOnANeutral_StanceToeHoldsStill_AndStaysOutOfTheFloor()
        {
            SecondaryFeatureSet set = FeatureExtractor.Extract(Clip("elderly_001"), new[] { Clip("normal_001"), Clip("normal_003") }).Set;
            TranslationResult result = StyleTranslator.Apply(set, Clip("normal_002"));
            Assert.That(result.Contacts, Is.Not.Null, "a gait gets foot correction");
            MotionClip clip = result.Clip;
            LegRig legs = LegDetection.Detect(clip.Skeleton);
            Vec3[] world = ForwardKinematics.WorldPositions(clip);
            int joints = clip.Skeleton.JointCount;
            double toeFloor = result.Contacts!.ToeFloorCm, ankleFloor = result.Contacts.AnkleFloorCm;
            var toeSpeeds = new List<double>();
            var heelSpeeds = new List<double>();
            double deepest = 0;
            for (int leg = 0; leg < 2; leg++)
                for (int f = 0; f < clip.FrameCount; f++)
                {
                    Vec3 toe = world[f * joints + legs[leg].Toe], ankle = world[f * joints + legs[leg].Ankle];
                    deepest = Math.Max(deepest, Math.Max(toeFloor - toe.Y, ankleFloor - ankle.Y));
                    if (ankle.Y - ankleFloor < StanceToeHeightCm) heelSpeeds.Add(Speed(world, joints, legs[leg].Ankle, f, clip));
                    if (toe.Y - toeFloor < StanceToeHeightCm) toeSpeeds.Add(Speed(world, joints, legs[leg].Toe, f, clip));
                }
            toeSpeeds.Sort();
            heelSpeeds.Sort();
            double median = toeSpeeds[toeSpeeds.Count / 2], heel = heelSpeeds[heelSpeeds.Count / 2];
            TestContext.WriteLine($"stance toe frames {toeSpeeds.Count}, median slide {median:F2} cm/s; heel down {heelSpeeds.Count} frames, median {heel:F2} cm/s; deepest {deepest:F2} cm below the floor");
            Assert.That(toeSpeeds.Count, Is.GreaterThan(clip.FrameCount / 2), "both feet stand for a good share of a slow walk");
            Assert.That(median, Is.LessThanOrEqualTo(RealNeutralToeSlideCmPerSecond));
            Assert.That(deepest, Is.LessThanOrEqualTo(MaxPenetrationCm));
            // Pinning the toe hands part of the slide to the heel (ankle within 1 cm of its floor): on this pair its median
            // went 5.7 -> 7.1 cm/s (real elderly takes 4.6-4.8) while the toe's went 4.6 -> 0.0 (measured 2026-12-17).
            // Turning the foot about the pinned toe removes the sideways part; the part along the foot (its animated roll)
            // remains. The bound keeps that cost from growing.
            Assert.That(heel, Is.LessThanOrEqualTo(MaxHeelSlideCmPerSecond));
        }

        static double Speed(Vec3[] world, int joints, int joint, int f, MotionClip clip)
        {
            int a = Math.Max(0, f - 1), b = Math.Min(clip.FrameCount - 1, f + 1);
            Vec3 d = world[b * joints + joint] - world[a * joints + joint];
            return Math.Sqrt(d.X * d.X + d.Z * d.Z) * clip.FrameRate / (b - a);
        }
    }
}

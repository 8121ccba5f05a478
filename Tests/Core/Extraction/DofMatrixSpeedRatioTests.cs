using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>Extraction from DOF matrices (the Unity editor's path) gets a speed ratio when ground speeds are given.</summary>
    public class DofMatrixSpeedRatioTests
    {
        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        [Test]
        public void DofMatrixExtraction_WithGroundSpeeds_HasTheBvhPathsSpeedRatio()
        {
            MotionClip style = Clip("elderly_001"), neutral = Clip("normal_001");
            SecondaryFeatureSet reference = FeatureExtractor.Extract(style, new[] { neutral }).Set;
            DofLayout layout = DofLayout.Create(new[] { style, neutral }, RotationMode.LogMap);
            EncodedMotion s = DofEncoder.Encode(style, layout), n = DofEncoder.Encode(neutral, layout);
            // The same measurement the BVH path makes: mean speed over a gait cycle's window.
            double styleSpeed = WalkingSpeed.MeanCmPerSecond(s.Root, style.FrameRate, GaitAnalysis.TryPhase(style)!.PeriodSeconds);
            double neutralSpeed = WalkingSpeed.MeanCmPerSecond(n.Root, neutral.FrameRate, GaitAnalysis.TryPhase(neutral)!.PeriodSeconds);
            SecondaryFeatureSet set = FeatureExtractor.Extract(s.Dofs, new[] { n.Dofs }, null, style.Name, new[] { neutral.Name },
                GaitAnalysis.TryPhase(style), new[] { GaitAnalysis.TryPhase(neutral) }, styleSpeed, new[] { neutralSpeed }).Set;
            TestContext.WriteLine($"speed ratio: DOF-matrix path {set.Temporal.SpeedRatio:F4}, BVH path {reference.Temporal.SpeedRatio:F4}");
            Assert.AreEqual(reference.Temporal.SpeedRatio!.Value, set.Temporal.SpeedRatio!.Value, 1e-9);

            SecondaryFeatureSet without = FeatureExtractor.Extract(s.Dofs, new[] { n.Dofs }, null, style.Name, new[] { neutral.Name },
                GaitAnalysis.TryPhase(style), new[] { GaitAnalysis.TryPhase(neutral) }).Set;
            Assert.IsNull(without.Temporal.SpeedRatio, "no speeds given, none invented");
        }
    }
}

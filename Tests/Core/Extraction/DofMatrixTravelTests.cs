using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// Extraction from DOF matrices (the Unity editor's clip-sampling path) measures the set's direction of travel as
    /// the BVH path (the CLI) does. Before, only the BVH overload set it: a backward walk extracted in the editor said
    /// "forward" and applied its full cycle form to forward targets (README: 12.92 cm against the neutral's 9.67).
    /// </summary>
    public class DofMatrixTravelTests
    {
        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        // The shipped walk played backward: the body faces the same way and travels away from its facing.
        static MotionClip Backward(MotionClip clip)
        {
            var values = new double[clip.Values.Length];
            int c = clip.ChannelCount;
            for (int f = 0; f < clip.FrameCount; f++) Array.Copy(clip.Values, (clip.FrameCount - 1 - f) * c, values, f * c, c);
            return new MotionClip(clip.Name + "_backward", clip.Skeleton, clip.FrameRate, clip.FrameCount, values);
        }

        // What Unity hands the extraction: the body's path and facing per frame (here from the BVH clip's hips, the body
        // Unity's humanoid rig would sample).
        static TravelSamples SamplesOf(MotionClip clip)
        {
            LegRig legs = LegDetection.Detect(clip.Skeleton);
            Vec3[] world = ForwardKinematics.WorldPositions(clip);
            int joints = clip.Skeleton.JointCount, root = MotionRoot.Find(clip);
            var path = new Vec3[clip.FrameCount];
            var facing = new Vec3[clip.FrameCount];
            var left = new Vec3[clip.FrameCount];
            for (int f = 0; f < clip.FrameCount; f++)
            {
                path[f] = world[f * joints + root];
                left[f] = world[f * joints + legs.Left.Hip] - world[f * joints + legs.Right.Hip];
                facing[f] = new Vec3(-left[f].Z, 0, left[f].X); // right-handed, Y up: left x up
            }
            return new TravelSamples(path, facing, left, clip.DurationSeconds);
        }

        [TestCase(false, TravelDirection.Forward)]
        [TestCase(true, TravelDirection.Backward)]
        public void DofMatrixExtraction_MeasuresTheTravelTheBvhPathMeasures(bool backward, TravelDirection expected)
        {
            MotionClip style = Clip("elderly_001"), neutral = Clip("normal_001");
            if (backward) style = Backward(style);
            SecondaryFeatureSet cli = FeatureExtractor.Extract(style, new[] { neutral }).Set;
            DofLayout layout = DofLayout.Create(new[] { style, neutral }, RotationMode.LogMap);
            EncodedMotion s = DofEncoder.Encode(style, layout), n = DofEncoder.Encode(neutral, layout);
            ExtractionResult editor = FeatureExtractor.Extract(s.Dofs, new[] { n.Dofs }, null, style.Name, new[] { neutral.Name },
                GaitAnalysis.TryPhase(style), new[] { GaitAnalysis.TryPhase(neutral) }, styleTravel: SamplesOf(style));
            Assert.AreEqual(expected, cli.Source.Travel, "the CLI's (BVH) travel");
            Assert.AreEqual(cli.Source.Travel, editor.Set.Source.Travel, "the clip-sampling path's");
            Assert.AreEqual(0, editor.Warnings.Length);
        }

        [Test]
        public void WithoutABodyPath_TheSetSaysForward_AndAWarningSaysItWasNotMeasured()
        {
            MotionClip style = Backward(Clip("elderly_001")), neutral = Clip("normal_001");
            DofLayout layout = DofLayout.Create(new[] { style, neutral }, RotationMode.LogMap);
            ExtractionResult r = FeatureExtractor.Extract(DofEncoder.Encode(style, layout).Dofs, new[] { DofEncoder.Encode(neutral, layout).Dofs }, null,
                style.Name, new[] { neutral.Name }, GaitAnalysis.TryPhase(style), new[] { GaitAnalysis.TryPhase(neutral) });
            Assert.AreEqual(TravelDirection.Forward, r.Set.Source.Travel);
            StringAssert.Contains("direction of travel was not measured", r.Warnings[0]);
        }
    }
}

using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// Unusable clips are reported as <see cref="MotionDataException"/> naming the clip (a batch reports it and goes on);
    /// caller mistakes stay <see cref="ArgumentException"/>s naming the parameter.
    /// </summary>
    public class ExtractionDataErrorTests
    {
        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        static MotionClip FirstFrames(MotionClip clip, int frames, string name)
        {
            var values = new double[frames * clip.ChannelCount];
            Array.Copy(clip.Values, values, values.Length);
            return new MotionClip(name, clip.Skeleton, clip.FrameRate, frames, values);
        }

        static DofMatrix Wave(int frames, double phase)
        {
            var signals = new double[2][];
            for (int d = 0; d < 2; d++)
            {
                signals[d] = new double[frames];
                for (int f = 0; f < frames; f++) signals[d][f] = 10 * Math.Sin(2 * Math.PI * f / 60.0 + phase + d);
            }
            return new DofMatrix(new[] { "A.rx", "B.rx" }, new[] { 1.0, 1.0 }, 60, signals);
        }

        [Test]
        public void TooShortStyleOrNeutral_NamesThatClip()
        {
            MotionClip style = Clip("elderly_001"), neutral = Clip("normal_001");
            // 5 frames at 30 Hz: 0.133 s, under the 0.25 s the extraction needs.
            var e = Assert.Throws<MotionDataException>(() => FeatureExtractor.Extract(FirstFrames(style, 5, "stub"), new[] { neutral }))!;
            Assert.AreEqual("stub", e.Clip);
            StringAssert.Contains("too short", e.Message);
            e = Assert.Throws<MotionDataException>(() => FeatureExtractor.Extract(style, new[] { neutral, FirstFrames(neutral, 5, "shortNeutral") }))!;
            Assert.AreEqual("shortNeutral", e.Clip);

            e = Assert.Throws<MotionDataException>(() => FeatureExtractor.Extract(Wave(120, 0), new[] { Wave(120, 1), Wave(10, 1) }, null, "s", new[] { "n1", "n2" }))!;
            Assert.AreEqual("n2", e.Clip, "the DOF-matrix form names the neutral by the name it was given");
        }

        [Test]
        public void PhaseAlignmentOfAClipThatIsNotAGait_NamesTheClip()
        {
            var options = new ExtractionOptions { Alignment = AlignmentMode.Phase };
            var e = Assert.Throws<MotionDataException>(() => FeatureExtractor.Extract(Wave(240, 0), new[] { Wave(240, 1) }, options, "wave", new[] { "n" }))!;
            Assert.AreEqual("wave", e.Clip);
            StringAssert.Contains("alternating steps", e.Message);
            Assert.DoesNotThrow(() => FeatureExtractor.Extract(Wave(240, 0), new[] { Wave(240, 1) }, new ExtractionOptions(), "wave", new[] { "n" }), "Auto aligns it by CoTW");
        }

        [Test]
        public void CallerMistakes_StayArgumentExceptionsNamingTheParameter()
        {
            var e = Assert.Throws<ArgumentException>(() => FeatureExtractor.Extract(Clip("elderly_001"), new MotionClip[0]))!;
            Assert.AreEqual("neutrals", e.ParamName);
            e = Assert.Throws<ArgumentException>(() => FeatureExtractor.Extract(Wave(120, 0), new[] { Wave(120, 1) }, null, "s", new[] { "a", "b" }))!;
            Assert.AreEqual("neutralNames", e.ParamName);
        }

        [Test]
        public void LegsThatCannotBeFound_MeanNoGait_NotAnError()
        {
            MotionClip tiny = BvhReader.Parse(Tests.Motion.TinyBvh.Text, "tiny.bvh");
            Assert.IsNull(LegDetection.TryDetect(tiny.Skeleton));
            Assert.Throws<LegJointNotFoundException>(() => LegDetection.Detect(tiny.Skeleton));
            Assert.IsNull(GaitAnalysis.TryPhase(tiny));
            MotionClip walk = Clip("normal_001");
            Assert.IsNotNull(LegDetection.TryDetect(walk.Skeleton));
            Assert.IsNotNull(GaitAnalysis.TryPhase(walk));
        }
    }
}

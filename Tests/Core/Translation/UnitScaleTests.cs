using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Translation
{
    /// <summary>
    /// Units never decide a rule: the shipped elderly walk and its neutrals written in metres, inches and centimetres
    /// (through <see cref="BvhWriter"/> and back, as a user's exporter would hand them over) give the same set and, up to
    /// the scale, the same styled walk. Before the thresholds scaled with the legs, the metre clips lost the speed ratio
    /// (null), travelled "inPlace" and applied to 266 frames instead of 421.
    /// </summary>
    public class UnitScaleTests
    {
        static MotionClip Clip(string name, double factor)
        {
            MotionClip cm = BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
            return factor == 1 ? cm : BvhReader.Parse(BvhWriter.Write(ClipUnits.Scaled(cm, factor)), name + ".bvh", cm.Name);
        }

        sealed class Run
        {
            public SecondaryFeatureSet Set = null!;
            public TranslationResult Applied = null!;
        }

        static Run RunIn(double factor)
        {
            SecondaryFeatureSet set = FeatureExtractor.Extract(Clip("elderly_001", factor), new[] { Clip("normal_001", factor), Clip("normal_002", factor) }).Set;
            return new Run { Set = set, Applied = StyleTranslator.Apply(set, Clip("normal_003", factor)) };
        }

        static readonly Lazy<Run> Centimetres = new Lazy<Run>(() => RunIn(1));

        // Metres and inches: the units users' Mixamo and CMU conversions come in.
        [TestCase(0.01, TestName = "Metres_GiveTheCentimetreSetAndWalk")]
        [TestCase(1 / 2.54, TestName = "Inches_GiveTheCentimetreSetAndWalk")]
        public void OtherUnits_GiveTheSameSet_AndTheSameWalkUpToTheScale(double factor)
        {
            Run cm = Centimetres.Value, other = RunIn(factor);
            // The shipped set's own figures (README): speed ratio 0.664, forward, 421 frames on normal_003.
            Assert.AreEqual(0.664, cm.Set.Temporal.SpeedRatio!.Value, 0.0005, "the centimetre set's speed ratio");
            Assert.AreEqual(421, cm.Applied.Clip.FrameCount, "the centimetre walk's frames");
            Assert.IsNotNull(other.Set.Temporal.SpeedRatio, "a speed ratio in this unit too");
            // The clips differ only by the rounding of their lengths' last bits: ratios agree far inside 1e-6.
            Assert.AreEqual(cm.Set.Temporal.SpeedRatio!.Value, other.Set.Temporal.SpeedRatio!.Value, 1e-6, "speed ratio");
            Assert.AreEqual(cm.Set.Temporal.Ratio, other.Set.Temporal.Ratio, 1e-6, "temporal ratio");
            Assert.AreEqual(cm.Set.Neutral.Name, other.Set.Neutral.Name, "chosen neutral");
            Assert.AreEqual(TravelDirection.Forward, other.Set.Source.Travel, "travel");
            Assert.AreEqual(cm.Applied.Clip.FrameCount, other.Applied.Clip.FrameCount, "styled frames");
            Assert.AreEqual(cm.Applied.TimeScale, other.Applied.TimeScale, 1e-6, "time scale");
            Assert.AreEqual(cm.Applied.Travel, other.Applied.Travel, "target travel");
            // Every channel of every frame: positions divided by the factor, rotations as they are.
            double position = 0, rotation = 0;
            MotionClip a = cm.Applied.Clip, b = other.Applied.Clip;
            for (int f = 0; f < a.FrameCount; f++)
                for (int c = 0; c < a.ChannelCount; c++)
                {
                    bool isRotation = a.Skeleton.ChannelName(c).EndsWith("rotation", StringComparison.Ordinal);
                    double d = Math.Abs(a[f, c] - (isRotation ? b[f, c] : b[f, c] / factor));
                    if (isRotation) rotation = Math.Max(rotation, d); else position = Math.Max(position, d);
                }
            TestContext.WriteLine($"largest difference: {position:E2} cm, {rotation:E2} degrees");
            Assert.Less(position, 1e-3, "cm: a thousandth of a millimetre, far below any visible change");
            Assert.Less(rotation, 1e-3, "degrees");
        }
    }
}

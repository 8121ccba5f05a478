using System.Collections.Generic;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Authoring.Reports;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Reports
{
    public class SfSetReportTests
    {
        internal static SecondaryFeatureSet ValidSet(int frames = 10, int dofs = 2)
        {
            var movement = new double[frames][];
            var posture = new double[frames][];
            var neutral = new double[frames][];
            var warp = new double[frames];
            for (int f = 0; f < frames; f++)
            {
                movement[f] = new double[dofs];
                posture[f] = new double[dofs];
                neutral[f] = new double[dofs];
                warp[f] = f;
                for (int d = 0; d < dofs; d++) neutral[f][d] = System.Math.Sin(0.3 * f + d);
            }
            var features = new DofFeature[dofs];
            for (int d = 0; d < dofs; d++) features[d] = new DofFeature("dof" + d, 1, 2 + d);
            return new SecondaryFeatureSet
            {
                Source = { FrameRate = 60, FrameCount = frames, StyleClip = "Sad" },
                Temporal = { Ratio = 1.2, LengthRatio = 1.2, RatioSource = TemporalRatio.Length },
                Dofs = features,
                Timeline = { Movement = movement, Posture = posture, PostureAverage = new double[dofs] },
                Neutral =
                {
                    Name = "N2",
                    Similarity = new[] { new NeutralScore("N1", 0.7), new NeutralScore("N2", 0.9) },
                    WarpPath = warp,
                    FrameCount = frames,
                    Signals = neutral,
                },
            };
        }

        [Test]
        public void ValidSet_HasNoErrorsOrWarnings()
        {
            List<ValidationMessage> m = SfSetReport.Validate(ValidSet());
            Assert.That(SfSetReport.Worst(m), Is.EqualTo(Severity.Info), string.Join("\n", m));
        }

        [Test]
        public void RowCountMismatch_IsAnError()
        {
            SecondaryFeatureSet s = ValidSet();
            s.Timeline.Movement = new double[3][];
            List<ValidationMessage> m = SfSetReport.Validate(s);
            Assert.AreEqual(Severity.Error, SfSetReport.Worst(m));
            Assert.That(m.Exists(x => x.Text == "Movement has 3 frames, expected 10."), Is.True, string.Join("\n", m));
        }

        [Test]
        public void NonFiniteValue_IsAnError_NamingWhere()
        {
            SecondaryFeatureSet s = ValidSet();
            s.Timeline.Posture[4][1] = double.NaN;
            List<ValidationMessage> m = SfSetReport.Validate(s);
            Assert.That(m.Exists(x => x.Severity == Severity.Error && x.Text == "Posture is not finite at frame 4, DOF 1."), Is.True, string.Join("\n", m));
        }

        [TestCase(0.3, Severity.Warning)]
        [TestCase(0.6, Severity.Info)]
        public void WeakNeutralMatch_IsAWarning(double score, Severity expected)
        {
            SecondaryFeatureSet s = ValidSet();
            s.Neutral.Similarity[1] = new NeutralScore(s.Neutral.Similarity[1].Neutral, score);
            Assert.AreEqual(expected, SfSetReport.Worst(SfSetReport.Validate(s)));
        }

        [TestCase(5.0, Severity.Warning)]
        [TestCase(0.0, Severity.Error)]
        public void OddTemporal_IsReported(double temporal, Severity expected)
        {
            SecondaryFeatureSet s = ValidSet();
            s.Temporal.Ratio = temporal;
            Assert.AreEqual(expected, SfSetReport.Worst(SfSetReport.Validate(s)));
        }

        [Test]
        public void Candidates_AreRankedByScore()
        {
            NeutralScore[] r = SfSetReport.RankedCandidates(ValidSet());
            Assert.AreEqual("N2", r[0].Neutral);
            Assert.AreEqual("N1", r[1].Neutral);
        }

        [Test]
        public void Summary_NamesNeutralScoreAndTemporal()
        {
            string all = string.Join("\n", SfSetReport.Summarize(ValidSet()));
            StringAssert.Contains("Neutral: N2 (G = 0.900, best of 2)", all);
            StringAssert.Contains("Temporal: 1.200 (length", all);
            StringAssert.Contains("Omega: 2 .. 3 Hz", all);
        }
    }
}

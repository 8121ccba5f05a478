using System;
using System.Linq;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// The paper's own forms, each with a known answer: Euler-channel DOFs (the paper's joint angles), one omega for
    /// the whole sequence (J_seq) and the per-segment posture of Eq. 12 under an offset that varies in time.
    /// </summary>
    public class PaperFormsTests
    {
        const double Rate = 60;

        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        /// <summary>A copy of <paramref name="clip"/> with <paramref name="degrees"/> added to one Euler channel.</summary>
        static MotionClip WithChannelOffset(MotionClip clip, string channelName, double degrees)
        {
            int channel = Enumerable.Range(0, clip.ChannelCount).First(c => clip.Skeleton.ChannelName(c) == channelName);
            var values = (double[])clip.Values.Clone();
            for (int f = 0; f < clip.FrameCount; f++) values[f * clip.ChannelCount + channel] += degrees;
            return new MotionClip(clip.Name + "_offset", clip.Skeleton, clip.FrameRate, clip.FrameCount, values);
        }

        [Test]
        public void EulerDofs_RecoverAChannelOffset_AsPosture_AndNothingElse()
        {
            // The style is the neutral take itself with +10 degrees on one shoulder channel: in the paper's Euler DOFs
            // the posture feature of exactly that channel is +10 and every other channel's is 0 (same timing, so the
            // alignment is the identity and the neutral chosen is the take itself).
            const double OffsetDeg = 10;
            const string Channel = "UpperArm_L.Zrotation";
            MotionClip neutral = Clip("normal_001");
            MotionClip style = WithChannelOffset(neutral, Channel, OffsetDeg);
            var options = new ExtractionOptions { RotationMode = RotationMode.Euler };
            SecondaryFeatureSet set = FeatureExtractor.Extract(style, new[] { neutral, Clip("normal_002") }, options).Set;

            Assert.AreEqual("dataset-2_walk_normal_001", set.Neutral.Name, "the unchanged take is the closest neutral (Eq. 3)");
            Assert.AreEqual(1.0, set.Temporal.Ratio, 1e-9, "same timing: Eq. 14 (or the cycle ratio) is exactly 1");
            int dof = Array.FindIndex(set.Dofs, d => d.Name == Channel);
            Assert.GreaterOrEqual(dof, 0, "Euler mode keeps the BVH channel as its DOF");
            // Tolerance: Y_approx is a least-squares spline of the style, N~ the neutral itself; their difference on
            // the offset channel is the offset plus the spline's residual of the walk (under 0.3 degrees on this take).
            Assert.AreEqual(OffsetDeg, set.Timeline.PostureAverage[dof], 0.3, "Eq. 11 on the offset channel");
            for (int d = 0; d < set.DofCount; d++)
            {
                if (d == dof) continue;
                Assert.AreEqual(0, set.Timeline.PostureAverage[d], 0.3, $"Eq. 11 on {set.Dofs[d].Name}, which was not offset");
            }
        }

        [Test]
        public void SequenceOmega_GivesEveryDofTheArgmaxOfJSeq_AndStillSeparatesTheWiggle()
        {
            // Y = N + 8 Hz wiggle on every DOF: J_seq (weighted mean of the per-DOF J) peaks at a cue rate that keeps
            // the walk (<= 1.8 Hz here) and drops the wiggle, so the cue rate lies between the two frequencies'
            // Nyquist rates for the spline (2 x 1.8 = 3.6 Hz and 2 x 8 = 16 Hz) and the movement is the wiggle.
            const int Dofs = 4, Frames = 480;
            const double WiggleHz = 8, WiggleDeg = 1.5;
            var n = new double[Dofs][];
            var y = new double[Dofs][];
            var wiggle = new double[Frames];
            for (int f = 0; f < Frames; f++) wiggle[f] = WiggleDeg * Math.Sin(2 * Math.PI * WiggleHz * f / Rate);
            for (int d = 0; d < Dofs; d++)
            {
                n[d] = new double[Frames];
                y[d] = new double[Frames];
                for (int f = 0; f < Frames; f++)
                {
                    double t = f / Rate;
                    n[d][f] = 20 * Math.Sin(2 * Math.PI * 0.9 * t + d) + 6 * Math.Sin(2 * Math.PI * 1.8 * t + 0.5 * d);
                    y[d][f] = n[d][f] + wiggle[f];
                }
            }
            string[] names = Enumerable.Range(0, Dofs).Select(d => $"J{d}.rx").ToArray();
            double[] weights = { 2, 1, 1, 0.5 };
            var style = new DofMatrix(names, weights, Rate, y);
            var neutral = new DofMatrix(names, (double[])weights.Clone(), Rate, n);
            SecondaryFeatureSet set = FeatureExtractor.Extract(style, new[] { neutral },
                new ExtractionOptions { OmegaMode = OmegaMode.Sequence }, "style", new[] { "neutral" }).Set;

            double[] jSeq = set.Omega!.JSeq;
            double best = set.Omega.OmegaHz[Array.IndexOf(jSeq, jSeq.Max())];
            TestContext.WriteLine($"J_seq argmax {best} Hz");
            foreach (DofFeature d in set.Dofs) Assert.AreEqual(best, d.Omega, 0, $"{d.Name}: one omega for the sequence");
            Assert.That(best, Is.InRange(3.6, 16.0), "the cue rate keeps the walk and drops the wiggle");
            for (int d = 0; d < Dofs; d++)
            {
                double[] movement = set.Timeline.Movement.Select(frame => frame[d]).ToArray();
                Assert.Greater(Correlation.Pearson(movement, wiggle), 0.9, $"DOF {d}: movement (Eq. 10) is the wiggle");
            }
        }

        [Test]
        public void Eq12_SegmentMeans_FollowALinearRampOffset_Exactly()
        {
            // Y_approx - N~ = 0.05 * frame: the mean over segment [a, b) is 0.05 * (a + b - 1) / 2, exactly; the last
            // segment runs to the end. A constant offset (the older test) cannot tell this from Eq. 11.
            const int Frames = 121;
            const double Slope = 0.05;
            var approx = new double[Frames];
            var neutral = new double[Frames];
            for (int f = 0; f < Frames; f++) { neutral[f] = Math.Sin(f * 0.1); approx[f] = neutral[f] + Slope * f; }
            int[] cues = { 0, 30, 60, 90, 120 };
            double[] segments = PostureFeature.Segments(approx, neutral, cues);
            for (int p = 0; p < cues.Length - 1; p++)
            {
                int start = cues[p], end = p == cues.Length - 2 ? Frames : cues[p + 1];
                double expected = Slope * (start + end - 1) / 2.0;
                for (int f = start; f < end; f++) Assert.AreEqual(expected, segments[f], 1e-12, $"segment {p}, frame {f}");
            }
            Assert.AreEqual(Slope * (Frames - 1) / 2.0, PostureFeature.Average(approx, neutral), 1e-12, "Eq. 11 is the ramp's mean");
        }
    }
}

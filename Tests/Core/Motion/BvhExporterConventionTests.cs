using System;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Signal;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Motion
{
    /// <summary>
    /// Conventions of exporters other readers accept (Blender's importer, three.js), from the wild-file study, and
    /// <c>convert --fps</c> on the clips it used to fail on or smear.
    /// </summary>
    public class BvhExporterConventionTests
    {
        // Classic Mac line ends: before, the whole file was one line and the reader said "file ends after 0 of 3 frames".
        [Test]
        public void CrOnlyLineEnds_ReadAsTheLfFile()
        {
            MotionClip lf = BvhReader.Parse(TinyBvh.Text.Replace("\r\n", "\n"), "lf.bvh");
            MotionClip cr = BvhReader.Parse(TinyBvh.Text.Replace("\r\n", "\n").Replace('\n', '\r'), "cr.bvh");
            CollectionAssert.AreEqual(lf.Values, cr.Values);
            Assert.AreEqual(lf.Skeleton.Joints[1].EndSite, cr.Skeleton.Joints[1].EndSite);
            // And line numbers still count lines: a bad value on the 5th frame line is reported there.
            string bad = TinyBvh.Text.Replace("\r\n", "\n").Replace("1 2 3 0 0 90 0 90 0", "1 2 3 0 0 x 0 90 0").Replace('\n', '\r');
            var e = Assert.Throws<MotionFormatException>(() => BvhReader.Parse(bad, "cr.bvh"));
            StringAssert.StartsWith("cr.bvh:21:", e!.Message);
        }

        // "End Site Head_end": Blender ignores the name; so does the reader (before: "expected '{', found 'Head_end'").
        [TestCase("End Site Child_end")]
        [TestCase("End Site Child_end {")]
        [TestCase("End Site {")]
        public void ANameAfterEndSite_IsIgnored(string line)
        {
            string text = TinyBvh.Text.Replace("\r\n", "\n");
            string named = line.EndsWith("{") ? text.Replace("End Site\n    {", line) : text.Replace("End Site", line);
            MotionClip clip = BvhReader.Parse(named, "named.bvh");
            Assert.AreEqual(new MotionStyle.Core.Mathematics.Vec3(0, 5, 0), clip.Skeleton.Joints[1].EndSite);
        }

        // A second End Site in one joint was read and the first silently dropped on write: refused, naming joint and line.
        [Test]
        public void ASecondEndSiteInOneJoint_IsRefused()
        {
            string text = TinyBvh.Text.Replace("\r\n", "\n").Replace("    End Site\n    {\n      OFFSET 0 5 0\n    }\n",
                "    End Site\n    {\n      OFFSET 0 5 0\n    }\n    End Site\n    {\n      OFFSET 0 7 0\n    }\n");
            var e = Assert.Throws<MotionFormatException>(() => BvhReader.Parse(text, "two.bvh"));
            StringAssert.StartsWith("two.bvh:", e!.Message);
            StringAssert.Contains("joint 'Child' has a second End Site", e.Message);
        }

        // convert --fps on a pose (one frame): before, "Root track has 1 frames, DOFs 0".
        [Test]
        public void OneFrameClip_Resamples_ToOneFrameAtTheNewRate()
        {
            MotionClip tiny = BvhReader.Parse(TinyBvh.Text, "tiny.bvh");
            var pose = new MotionClip("pose", tiny.Skeleton, tiny.FrameRate, 1, tiny.Frame(1).ToArray());
            MotionClip at25 = ClipResampling.Resample(pose, 25);
            Assert.AreEqual(1, at25.FrameCount);
            Assert.AreEqual(25, at25.FrameRate);
            CollectionAssert.AreEqual(pose.Values, at25.Values);
        }

        // A root-only clip (one joint, no legs): the path and turn resample; 4 frames at 30 Hz (0.1 s) are 3 at 25 Hz (0.08 s,
        // round(3 x 25 / 30) + 1: the duration to within half an output frame).
        [Test]
        public void RootOnlyClip_Resamples()
        {
            const string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                + "End Site\n{\nOFFSET 0 10 0\n}\n}\nMOTION\nFrames: 4\nFrame Time: 0.0333333\n0 90 0 0 0 0\n3 90 0 0 0 0\n6 90 0 0 0 0\n9 90 0 0 0 0\n";
            MotionClip at25 = ClipResampling.Resample(BvhReader.Parse(text, "root.bvh"), 25);
            Assert.AreEqual(3, at25.FrameCount);
            // X moves 3 cm a 30 Hz frame: 90 cm/s, so 3.6 cm at 25 Hz.
            Assert.AreEqual(3.6, at25[1, 0], 1e-9);
            Assert.AreEqual(7.2, at25[2, 0], 1e-9);
        }

        // One glitched sample of 40 in a still signal: the natural cubic swings to -10.7 beside it (27 % of the glitch, the
        // other way) and rings on, 2.9 two samples on; bounded, every value stays within its four neighbours: no swing
        // below the still level, and the still stretch beyond the glitch's neighbours is exactly still.
        [Test]
        public void AGlitchedFrame_DoesNotRing()
        {
            var signal = new double[30];
            signal[15] = 40;
            var frames = new double[(30 - 1) * 5 + 1];
            for (int k = 0; k < frames.Length; k++) frames[k] = k / 5.0;
            var spline = new UniformCubicSpline(signal.Length);
            var plain = new double[frames.Length];
            spline.Evaluate(signal, frames, plain);
            double[] bounded = ClipResampling.Bounded(spline, signal, frames);
            double plainMin = double.MaxValue, plainFar = 0, boundedFar = 0, boundedMin = double.MaxValue;
            for (int k = 0; k < frames.Length; k++)
            {
                plainMin = Math.Min(plainMin, plain[k]);
                boundedMin = Math.Min(boundedMin, bounded[k]);
                if (Math.Abs(frames[k] - 15) >= 2)
                {
                    plainFar = Math.Max(plainFar, Math.Abs(plain[k]));
                    boundedFar = Math.Max(boundedFar, Math.Abs(bounded[k]));
                }
            }
            TestContext.WriteLine($"plain: min {plainMin:F2}, beyond 2 samples {plainFar:F2}; bounded: min {boundedMin:F2}, beyond {boundedFar:F2}");
            Assert.Less(plainMin, -5, "the plain cubic's swing (the reason for the bound)");
            Assert.Greater(plainFar, 1, "and its ringing");
            Assert.AreEqual(0, boundedMin, "no swing below the still level");
            Assert.AreEqual(0, boundedFar, "still beyond the glitch's neighbours");
            Assert.AreEqual(40, bounded[15 * 5], "the glitch itself is data, kept");
        }
    }
}

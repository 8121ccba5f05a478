using System;
using System.IO;
using System.Linq;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Motion
{
    /// <summary>
    /// Values no motion can have (issue 25): from about 3e307 the resampler wrote NaN and Infinity that the reader then
    /// refused. The reader refuses magnitudes past <see cref="BvhReader.MaxMagnitude"/> where it reads them, and the
    /// writer never writes what the reader would refuse.
    /// </summary>
    public class BvhValueRangeTests
    {
        const string Header = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n" +
                              "JOINT Leg\n{\nOFFSET 0 -40 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -40 0\n}\n}\n}\n";

        static string Clip(params string[] rows) =>
            Header + $"MOTION\nFrames: {rows.Length}\nFrame Time: 0.0333333\n" + string.Join("\n", rows) + "\n";

        [TestCase("3e307")]
        [TestCase("-1.7976931348623157e308")]
        [TestCase("2e20")]
        public void ChannelValuePastTheBound_IsRefused_NamingLineFrameAndChannel(string value)
        {
            string text = Clip("0 90 0 0 0 0 0 0 0", $"0 90 0 0 {value} 0 0 0 0");
            var e = Assert.Throws<MotionFormatException>(() => BvhReader.Parse(text, "big.bvh"));
            StringAssert.StartsWith("big.bvh:", e!.Message);
            StringAssert.Contains("frame 1, channel 4", e.Message);
            Assert.AreEqual(20, e.Line, "the second frame's line");
        }

        [Test]
        public void ValuesAtTheBound_AreRead()
        {
            MotionClip clip = BvhReader.Parse(Clip("1e20 90 -1e20 0 0 0 0 0 0", "0 90 0 1e20 -1e20 0 0 0 0"), "edge.bvh");
            Assert.AreEqual(1e20, clip.Values[0]);
            Assert.AreEqual(-1e20, clip.Values[9 + 4]);
        }

        [TestCase("OFFSET 0 -40 0\nCHANNELS 3", "OFFSET 0 -1e308 0\nCHANNELS 3")]
        [TestCase("End Site\n{\nOFFSET 0 -40 0", "End Site\n{\nOFFSET 0 -4e20 0")]
        public void OffsetPastTheBound_IsRefused_NamingTheJoint(string from, string to)
        {
            string text = Clip("0 90 0 0 0 0 0 0 0").Replace(from, to);
            var e = Assert.Throws<MotionFormatException>(() => BvhReader.Parse(text, "offset.bvh"));
            StringAssert.Contains("joint 'Leg'", e!.Message);
        }

        [Test]
        public void ResamplingValuesAtTheBound_StaysFinite_AndWhatIsWrittenReadsBack()
        {
            // Root positions at +-1e20 (the bound) every other frame, resampled from 30 to 60 Hz through the log-map path:
            // before, 3e307 became Infinity and NaN. Every value stays finite and the written file reads back.
            MotionClip clip = BvhReader.Parse(Clip(Enumerable.Range(0, 8).Select(f => $"{(f % 2 == 0 ? "1e20" : "-1e20")} 90 0 0 {10 * f} 0 0 {5 * f} 0").ToArray()), "edge.bvh");
            MotionClip resampled = ClipResampling.Resample(clip, 60);
            Assert.IsTrue(resampled.Values.All(double.IsFinite));
            string path = Path.Combine(Path.GetTempPath(), $"ms-edge-{Guid.NewGuid():N}.bvh");
            try
            {
                BvhWriter.WriteFile(resampled, path);
                Assert.AreEqual(resampled.FrameCount, BvhReader.ReadFile(path).FrameCount);
            }
            finally { File.Delete(path); }
        }

        [Test]
        public void WritingAValueTheReaderWouldRefuse_ThrowsNamingTheFile_AndWritesNothing()
        {
            MotionClip clip = BvhReader.Parse(Clip("0 90 0 0 0 0 0 0 0", "0 90 0 0 0 0 0 0 0"), "c.bvh");
            clip.Values[9 + 3] = 2e20;
            string path = Path.Combine(Path.GetTempPath(), $"ms-unreadable-{Guid.NewGuid():N}.bvh");
            var e = Assert.Throws<MotionFormatException>(() => BvhWriter.WriteFile(clip, path));
            StringAssert.StartsWith(path, e!.Message);
            StringAssert.Contains("frame 1, channel 3", e.Message);
            Assert.IsFalse(File.Exists(path));
            clip.Values[9 + 3] = double.NaN;
            Assert.Throws<MotionFormatException>(() => BvhWriter.WriteFile(clip, path));
        }
    }
}

using System;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Motion
{
    public class BvhReaderTests
    {
        [Test]
        public void Parse_TinyChain_ReadsHierarchyChannelsAndRate()
        {
            MotionClip clip = BvhReader.Parse(TinyBvh.Text, "tiny.bvh");
            Assert.AreEqual(2, clip.Skeleton.JointCount);
            Assert.AreEqual(9, clip.ChannelCount);
            Assert.AreEqual(3, clip.FrameCount);
            Assert.AreEqual(30.0, clip.FrameRate, 0.0, "0.0333333 s rounds to exactly 30 Hz");
            Assert.AreEqual("Child", clip.Skeleton.Joints[1].Name);
            Assert.AreEqual(0, clip.Skeleton.Joints[1].Parent);
            Assert.AreEqual(ChannelKind.Zrotation, clip.Skeleton.Joints[1].Channels[0]);
            Assert.AreEqual(5.0, clip.Skeleton.Joints[1].EndSite!.Value.Y, 0.0);
            Assert.AreEqual(90.0, clip[1, 3], 0.0);
        }

        /// <summary>
        /// ReadFile decodes the file's bytes itself (one piece, no reader chunks): it must read what File.ReadAllText reads,
        /// with or without a UTF-8 byte order mark and in UTF-16 / UTF-32 with theirs.
        /// </summary>
        [TestCase("utf-8")]
        [TestCase("utf-8 bom")]
        [TestCase("utf-16le")]
        [TestCase("utf-16be")]
        [TestCase("utf-32le")]
        public void ReadFile_ReadsWhatReadAllTextReads(string encoding)
        {
            System.Text.Encoding e = encoding switch
            {
                "utf-8" => new System.Text.UTF8Encoding(false),
                "utf-8 bom" => new System.Text.UTF8Encoding(true),
                "utf-16le" => new System.Text.UnicodeEncoding(false, true),
                "utf-16be" => new System.Text.UnicodeEncoding(true, true),
                _ => new System.Text.UTF32Encoding(false, true),
            };
            string path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), $"motionstyle-bom-{Guid.NewGuid():N}.bvh");
            try
            {
                System.IO.File.WriteAllBytes(path, Concat(e.GetPreamble(), e.GetBytes(TinyBvh.Text)));
                MotionClip read = BvhReader.ReadFile(path);
                MotionClip expected = BvhReader.Parse(System.IO.File.ReadAllText(path), path, read.Name);
                CollectionAssert.AreEqual(expected.Values, read.Values);
                Assert.AreEqual(90.0, read[1, 3], 0.0);
                Assert.AreEqual("Child", read.Skeleton.Joints[1].Name);
            }
            finally { System.IO.File.Delete(path); }
        }

        static byte[] Concat(byte[] a, byte[] b)
        {
            var all = new byte[a.Length + b.Length];
            a.CopyTo(all, 0);
            b.CopyTo(all, a.Length);
            return all;
        }

        static MotionFormatException ParseError(string text) =>
            Assert.Throws<MotionFormatException>(() => BvhReader.Parse(text, "bad.bvh"))!;

        [Test]
        public void Parse_TruncatedMotion_NamesFileLineAndFrameCount()
        {
            string text = TinyBvh.Text.Substring(0, TinyBvh.Text.LastIndexOf("1 2 3 0 0 90", StringComparison.Ordinal));
            MotionFormatException e = ParseError(text);
            StringAssert.Contains("bad.bvh", e.Message);
            StringAssert.Contains("2 of 3 frames", e.Message);
            Assert.Greater(e.Line, 15);
        }

        [Test]
        public void Parse_WrongValueCount_NamesTheFrameAndLine()
        {
            MotionFormatException e = ParseError(TinyBvh.Text.Replace("1 2 3 90 0 0 0 0 0", "1 2 3 90 0 0 0 0"));
            StringAssert.Contains("frame 1 has 8 values, expected 9", e.Message);
            Assert.AreEqual(20, e.Line);
        }

        [TestCase("1 2 3 90 0 0 0 0 abc", "is not a number")]
        [TestCase("1 2 3 90 0 0 0 0 NaN", "not finite")]
        [TestCase("1 2 3 90 0 0 0 0 Infinity", "not finite")]
        [TestCase("1 2 3 90 0 0 0 0 1e999", "not")]
        public void Parse_BadValue_IsRejectedWithLine(string line, string expected)
        {
            MotionFormatException e = ParseError(TinyBvh.Text.Replace("1 2 3 90 0 0 0 0 0", line));
            StringAssert.Contains(expected, e.Message);
            Assert.AreEqual(20, e.Line);
        }

        [TestCase("Frames: 3", "Frames: 0", "zero frames")]
        [TestCase("Frames: 3", "Frames: -2", "non-negative integer")]
        [TestCase("Frame Time: 0.0333333", "Frame Time: 0", "outside")]
        [TestCase("Frame Time: 0.0333333", "Frame Time: 1000", "outside")]
        [TestCase("JOINT Child", "JOINT Root", "duplicate joint name 'Root'")]
        [TestCase("CHANNELS 3 Zrotation", "CHANNELS 3 Wrotation", "unknown channel 'Wrotation'")]
        [TestCase("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Zrotation Yrotation", "twice")]
        [TestCase("CHANNELS 3 Zrotation", "CHANNELS 9 Zrotation", "0..6")]
        [TestCase("HIERARCHY", "HIERARCH", "expected 'HIERARCHY'")]
        [TestCase("MOTION", "MOTON", "expected MOTION")]
        public void Parse_StructuralProblem_IsTypedAndExplained(string from, string to, string expected)
        {
            MotionFormatException e = ParseError(TinyBvh.Text.Replace(from, to));
            StringAssert.Contains(expected, e.Message);
            StringAssert.StartsWith("bad.bvh:", e.Message);
        }

        [Test]
        public void Parse_ExtraFrameLines_AreRejected()
        {
            StringAssert.Contains("after the 3 frames", ParseError(TinyBvh.Text + "1 2 3 0 0 0 0 0 0\n").Message);
        }

        [Test]
        public void Parse_DeepHierarchy_IsRejectedWithoutStackOverflow()
        {
            var sb = new System.Text.StringBuilder("HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n");
            int depth = 5000;
            for (int i = 1; i < depth; i++) sb.Append("JOINT J").Append(i).Append("\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n");
            for (int i = 0; i < depth; i++) sb.Append("}\n");
            sb.Append("MOTION\nFrames: 1\nFrame Time: 0.1\n").Append(string.Join(" ", new string[depth].Replace("0"))).Append('\n');
            StringAssert.Contains("deeper than", ParseError(sb.ToString()).Message);
        }

        [Test]
        public void Parse_EmptyText_IsTyped()
        {
            StringAssert.Contains("HIERARCHY", ParseError("").Message);
        }
    }

    static class ArrayFill
    {
        public static string[] Replace(this string[] a, string value)
        {
            for (int i = 0; i < a.Length; i++) a[i] = value;
            return a;
        }
    }
}

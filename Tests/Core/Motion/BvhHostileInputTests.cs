using System;
using System.Text;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Motion
{
    /// <summary>
    /// Headers that claim more than the file holds cost only what the file holds, and are refused with one line naming
    /// the file and line; names the writer cannot write back are refused on read.
    /// </summary>
    public class BvhHostileInputTests
    {
        /// <summary>What reading may allocate beyond the text itself: the parser's bookkeeping, not the header's claim.</summary>
        const long AllocationSlackBytes = 1 << 20;

        /// <summary>A skeleton of <paramref name="joints"/> six-channel joints whose header claims <paramref name="frames"/> frames, followed by <paramref name="rows"/> real frame lines.</summary>
        public static string Header(int joints, long frames, int rows)
        {
            var sb = new StringBuilder("HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
            for (int j = 1; j < joints; j++)
                sb.Append("JOINT J").Append(j).Append("\n{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
            for (int j = 0; j < joints; j++) sb.Append("}\n");
            sb.Append("MOTION\nFrames: ").Append(frames).Append("\nFrame Time: 0.0333333\n");
            for (int r = 0; r < rows; r++)
            {
                for (int c = 0; c < 6 * joints; c++) sb.Append(c == 0 ? "" : " ").Append(r % 10);
                sb.Append('\n');
            }
            return sb.ToString();
        }

        // The 190-byte file of issue 15 (3e6 frames x 6 channels: 144 MB before), up to claims the limits refuse outright.
        [TestCase(1, 3_000_000L, 1, "file ends after 1 of 3000000 frames", TestName = "Frames3e6_OneJoint_190Bytes")]
        [TestCase(1, 1_000_000L, 0, "file ends after 0 of 1000000 frames", TestName = "Frames1e6_NoFrameLines")]
        [TestCase(8, 10_000_000L, 2, "file ends after 2 of 10000000 frames", TestName = "Frames1e7_48Channels_3.8GB")]
        [TestCase(3, 9_999_999L, 5, "can hold at most", TestName = "Frames1e7_18Channels_SaysWhatTheTextHolds")]
        [TestCase(8, 1_000_000_000L, 1, "exceeds the limit", TestName = "Frames1e9_OverTheFrameLimit")]
        [TestCase(8, 3_000_000_000L, 1, "non-negative integer", TestName = "Frames3e9_NotAnInt")]
        public void HostileFrameClaim_IsOneLineTypedError_AndAllocatesOnlyWhatTheFileHolds(int joints, long frames, int rows, string expected)
        {
            string text = Header(joints, frames, rows);
            long before = GC.GetAllocatedBytesForCurrentThread();
            var e = Assert.Throws<MotionFormatException>(() => BvhReader.Parse(text, "hostile.bvh"))!;
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            StringAssert.Contains(expected, e.Message);
            StringAssert.StartsWith("hostile.bvh:", e.Message);
            Assert.Greater(e.Line, 0, "the message names a line");
            Assert.IsFalse(e.Message.Contains("\n"), "one line");
            Assert.Less(allocated, AllocationSlackBytes + 64L * text.Length, $"{text.Length}-character file allocated {allocated} bytes");
        }

        [Test]
        public void FramesBeyondTheFirstBuffer_AreAllRead()
        {
            // 3000 frames: the buffer starts at 1024 and grows twice; every value must land in its frame.
            const int frames = 3000;
            var sb = new StringBuilder(TinyBvh.Text.Substring(0, TinyBvh.Text.IndexOf("Frames:", StringComparison.Ordinal)));
            sb.Append("Frames: ").Append(frames).Append("\nFrame Time: 0.0333333\n");
            for (int f = 0; f < frames; f++) sb.Append(f).Append(" 0 0 0 0 0 0 0 ").Append(-f).Append('\n');
            MotionClip clip = BvhReader.Parse(sb.ToString(), "long.bvh");
            Assert.AreEqual(frames, clip.FrameCount);
            Assert.AreEqual(frames * 9, clip.Values.Length, "the buffer is trimmed to the frames read");
            Assert.AreEqual(1024.0, clip[1024, 0], 0.0);
            Assert.AreEqual(-2999.0, clip[2999, 8], 0.0);
        }

        [TestCase("JOINT Child", "JOINT Child{{", TestName = "NameEndingInBrace")]
        [TestCase("JOINT Child", "JOINT Ch}ild", TestName = "NameWithClosingBrace")]
        [TestCase("JOINT Child", "JOINT Ch\u0001ild", TestName = "NameWithControlCharacter")]
        public void UnwritableJointName_IsRejectedOnRead(string from, string to)
        {
            var e = Assert.Throws<MotionFormatException>(() => BvhReader.Parse(TinyBvh.Text.Replace(from, to), "names.bvh"))!;
            StringAssert.Contains("BVH files cannot hold", e.Message);
            Assert.AreEqual(6, e.Line, "the line of the joint");
        }

        [Test]
        public void JointNamesThatRead_WriteBackAndReadAgain_Unchanged()
        {
            // A brace on the name line is BVH syntax, not part of the name; inner spaces belong to the name.
            string text = TinyBvh.Text.Replace("ROOT Root\n{", "ROOT Root {").Replace("JOINT Child", "JOINT Left Upper  Arm");
            MotionClip clip = BvhReader.Parse(text.Replace("\r\n", "\n"), "spaces.bvh");
            Assert.AreEqual("Left Upper  Arm", clip.Skeleton.Joints[1].Name);
            MotionClip back = BvhReader.Parse(BvhWriter.Write(clip), "written.bvh");
            Assert.AreEqual(new[] { "Root", "Left Upper  Arm" }, new[] { back.Skeleton.Joints[0].Name, back.Skeleton.Joints[1].Name });
            Assert.AreEqual(clip.Values, back.Values);
        }

        [TestCase("Child{", TestName = "Writer_NameEndingInBrace")]
        [TestCase(" Child", TestName = "Writer_LeadingSpace")]
        [TestCase("", TestName = "Writer_EmptyName")]
        public void NameTheReaderWouldNotReadBack_IsRefusedByTheWriter(string name)
        {
            MotionClip clip = BvhReader.Parse(TinyBvh.Text, "tiny.bvh");
            var joints = new[] { clip.Skeleton.Joints[0], new Joint(name, 0, clip.Skeleton.Joints[1].Offset, clip.Skeleton.Joints[1].Channels) };
            var renamed = new MotionClip("renamed", new Skeleton(joints), clip.FrameRate, clip.FrameCount, clip.Values);
            var e = Assert.Throws<ArgumentException>(() => BvhWriter.Write(renamed))!;
            StringAssert.Contains("cannot be written to BVH", e.Message);
        }

        [Test]
        public void HugeToken_IsCutInTheMessage()
        {
            string channel = new string('W', 1_000_000);
            var e = Assert.Throws<MotionFormatException>(() => BvhReader.Parse(TinyBvh.Text.Replace("CHANNELS 3 Zrotation", "CHANNELS 3 " + channel), "long.bvh"))!;
            StringAssert.Contains("unknown channel 'WWWW", e.Message);
            Assert.LessOrEqual(e.Message.Length, 200);
        }
    }
}

using System;
using System.IO;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Motion
{
    /// <summary>
    /// One frame-rate range everywhere (issue 25): the reader took 10 kHz (which apply then refused) and convert wrote
    /// Frame Time 1000 (0.001 Hz), which info refused. Now 1..1000 Hz for the reader, the writer, sets and resampling.
    /// </summary>
    public class FrameRateRangeTests
    {
        const string Header = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n" +
                              "JOINT Leg\n{\nOFFSET 0 -40 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -40 0\n}\n}\n}\n";

        static string Clip(string frameTime) => Header + $"MOTION\nFrames: 2\nFrame Time: {frameTime}\n0 90 0 0 0 0 0 0 0\n1 90 0 0 10 0 5 0 0\n";

        [TestCase("0.0001", TestName = "FrameTime_10kHz_IsRefused")]
        [TestCase("0.0009", TestName = "FrameTime_1111Hz_IsRefused")]
        [TestCase("1000", TestName = "FrameTime_0p001Hz_IsRefused")]
        [TestCase("1.5", TestName = "FrameTime_0p67Hz_IsRefused")]
        public void FrameTimeOutsideTheRange_IsRefused_NamingTheLine(string frameTime)
        {
            var e = Assert.Throws<MotionFormatException>(() => BvhReader.Parse(Clip(frameTime), "rate.bvh"));
            StringAssert.StartsWith("rate.bvh:18:", e!.Message);
            StringAssert.Contains("1..1000 Hz", e.Message);
        }

        [TestCase("0.001", 1000.0)]
        [TestCase("1", 1.0)]
        [TestCase("0.0333333", 30.0)]
        public void FrameTimeInsideTheRange_IsRead(string frameTime, double hz)
        {
            Assert.AreEqual(hz, BvhReader.Parse(Clip(frameTime), "rate.bvh").FrameRate);
        }

        [TestCase(1.0)]
        [TestCase(1000.0)]
        [TestCase(999.5)]
        public void WhatTheWriterWritesAtTheEnds_ReadsBack(double hz)
        {
            MotionClip clip = ClipResampling.Resample(BvhReader.Parse(Clip("0.0333333"), "c.bvh"), hz);
            Assert.AreEqual(hz, BvhReader.Parse(BvhWriter.Write(clip), "back.bvh").FrameRate, 1e-9 * hz);
        }

        [Test]
        public void ResamplingAndSets_UseTheSameRange()
        {
            MotionClip clip = BvhReader.Parse(Clip("0.0333333"), "c.bvh");
            Assert.Throws<ArgumentOutOfRangeException>(() => ClipResampling.Resample(clip, 0.001));
            Assert.Throws<ArgumentOutOfRangeException>(() => ClipResampling.Resample(clip, 1000.5));
            Assert.AreEqual(MotionClip.MinFrameRate, SfSetValidation.MinFrameRate);
            Assert.AreEqual(MotionClip.MaxFrameRate, SfSetValidation.MaxFrameRate);
            Assert.AreEqual(1 / MotionClip.MaxFrameRate, BvhReader.MinFrameTime);
        }

        [Test]
        public void WritingAClipOutsideTheRange_IsRefused_AndWritesNothing()
        {
            MotionClip clip = BvhReader.Parse(Clip("0.0333333"), "c.bvh");
            var slow = new MotionClip("slow", clip.Skeleton, 0.001, clip.FrameCount, clip.Values);
            string path = Path.Combine(Path.GetTempPath(), $"ms-rate-{Guid.NewGuid():N}.bvh");
            var e = Assert.Throws<MotionFormatException>(() => BvhWriter.WriteFile(slow, path));
            StringAssert.Contains("1..1000 Hz", e!.Message);
            Assert.IsFalse(File.Exists(path));
        }
    }
}

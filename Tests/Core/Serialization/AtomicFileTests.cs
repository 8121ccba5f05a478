using System;
using System.IO;
using MotionStyle.Authoring.Files;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    public class AtomicFileTests
    {
        [TestCase("walk.bvh.0123abcd.tmp", true, "walk.bvh", TestName = "TemporaryName_OfOurOwnNaming")]
        [TestCase("a__on__b.bvh.ffffffff.tmp", true, "a__on__b.bvh", TestName = "TemporaryName_OfABatchResult")]
        [TestCase("walk.bvh.0123ABCD.tmp", false, "", TestName = "TemporaryName_UppercaseTagIsNotOurs")]
        [TestCase("walk.bvh.0123abc.tmp", false, "", TestName = "TemporaryName_ShortTagIsNotOurs")]
        [TestCase("walk.bvh-0123abcd.tmp", false, "", TestName = "TemporaryName_NoDotBeforeTag")]
        [TestCase("notes.tmp", false, "", TestName = "TemporaryName_PlainTmpIsNotOurs")]
        [TestCase(".0123abcd.tmp", false, "", TestName = "TemporaryName_NoTarget")]
        public void IsTemporaryOf_RecognisesExactlyItsOwnNames(string name, bool expected, string target)
        {
            Assert.AreEqual(expected, AtomicFile.IsTemporaryOf(name, out string actual));
            Assert.AreEqual(target, actual);
        }

        [Test]
        public void WriteAllText_ReplacesTheFile_AndLeavesNoTemporary()
        {
            string dir = Path.Combine(Path.GetTempPath(), "ms-atomic-" + Guid.NewGuid().ToString("N"));
            try
            {
                string path = Path.Combine(dir, "set.sfset.json");
                AtomicFile.WriteAllText(path, "{}");
                AtomicFile.WriteAllText(path, "{\"a\": 1}");
                Assert.AreEqual("{\"a\": 1}", File.ReadAllText(path));
                Assert.AreEqual(1, Directory.GetFiles(dir).Length, "no temporary left behind");
            }
            finally { if (Directory.Exists(dir)) Directory.Delete(dir, true); }
        }
    }
}

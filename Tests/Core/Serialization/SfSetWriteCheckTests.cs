using System;
using System.IO;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    /// <summary>
    /// Nothing we write may fail our own reader (issue 25): <see cref="SfSetJson.WriteFile(SecondaryFeatureSet, string)"/>
    /// runs the reader's checks first. Before, a set holding Infinity failed with "Infinity cannot be written: JSON has no
    /// NaN or Infinity. (Parameter 'value')", naming no file, and one holding 1e300 was written and then refused on read.
    /// </summary>
    public class SfSetWriteCheckTests
    {
        static SecondaryFeatureSet Sample() => SfSetJson.Read(SfSetValidationTests.FullV1SampleText(), "sample.sfset.json");

        [TestCase(double.PositiveInfinity)]
        [TestCase(double.NaN)]
        [TestCase(1e300)]
        public void AValueTheReaderRefuses_IsNotWritten_AndTheErrorNamesTheFileAndJsonPath(double value)
        {
            SecondaryFeatureSet set = Sample();
            set.Timeline.Movement[5][3] = value;
            string path = Path.Combine(Path.GetTempPath(), $"ms-write-{Guid.NewGuid():N}.sfset");
            var e = Assert.Throws<JsonException>(() => SfSetJson.WriteFile(set, path));
            StringAssert.StartsWith(path, e!.Message);
            Assert.AreEqual("$.movement[5][3]", e.JsonPath);
            StringAssert.Contains("not written", e.Message);
            StringAssert.DoesNotContain("(Parameter", e.Message);
            Assert.IsFalse(File.Exists(path));
        }

        [Test]
        public void AValidSet_IsWrittenAndReadsBack()
        {
            string path = Path.Combine(Path.GetTempPath(), $"ms-write-{Guid.NewGuid():N}.sfset");
            try
            {
                SfSetJson.WriteFile(Sample(), path);
                Assert.AreEqual(Sample().Source.FrameCount, SfSetJson.ReadFile(path).Source.FrameCount);
            }
            finally { File.Delete(path); }
        }
    }
}

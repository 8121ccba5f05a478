#nullable enable
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Linq;
using System.Text;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    /// <summary>
    /// Every set the package ships (Samples~/*/Styles/*.sfset, written compact) and the full-precision fixture read and
    /// write back to the same bytes: the file format does not depend on how <see cref="SecondaryFeatureSet"/> groups its
    /// members in code. The format-version-1 fixture is the previous writer's output (no omitted defaults then), so it is
    /// held to a second read-and-write being stable instead.
    /// </summary>
    public class ShippedSetBytesTests
    {
        static string DataFolder => Path.Combine(TestData.PackageRoot, "Tests", "Core", "Serialization", "Data");

        public static IEnumerable<TestCaseData> ShippedSets() =>
            Directory.GetFiles(Path.Combine(TestData.PackageRoot, "Samples~"), "*" + SfSetJson.FileExtension, SearchOption.AllDirectories)
                .OrderBy(p => p, System.StringComparer.Ordinal)
                .Select(p => new TestCaseData(p).SetName("Shipped_" + Path.GetFileNameWithoutExtension(p)));

        [Test]
        public void The_package_ships_sets() => Assert.That(ShippedSets().Count(), Is.GreaterThanOrEqualTo(2));

        [TestCaseSource(nameof(ShippedSets))]
        public void A_shipped_set_writes_back_compact_to_its_own_bytes(string path)
        {
            string text = File.ReadAllText(path);
            SecondaryFeatureSet set = SfSetJson.Read(text, path);
            Assert.AreEqual(text, SfSetJson.Write(set, SfSetWriteOptions.Compact));
        }

        [Test]
        public void The_full_fixture_writes_back_full_to_its_own_bytes()
        {
            string text = Gunzip("walk_feminine_full.sfset.json.gz");
            Assert.AreEqual(text, SfSetJson.Write(SfSetJson.Read(text, "walk_feminine_full.sfset.json")));
        }

        [Test]
        public void The_version_1_fixture_writes_to_stable_bytes()
        {
            string once = SfSetJson.Write(SfSetJson.Read(Gunzip("walk_feminine_v1.sfset.json.gz"), "walk_feminine_v1.sfset.json"));
            Assert.AreEqual(once, SfSetJson.Write(SfSetJson.Read(once, "once.sfset.json")));
        }

        static string Gunzip(string name)
        {
            using var gz = new GZipStream(File.OpenRead(Path.Combine(DataFolder, name)), CompressionMode.Decompress);
            using var reader = new StreamReader(gz, Encoding.UTF8);
            return reader.ReadToEnd();
        }
    }
}

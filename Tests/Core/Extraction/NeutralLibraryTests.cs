using System;
using System.Linq;
using System.Threading.Tasks;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// A batch prepares its neutral library once and extracts every clip against it: each result must be the one the
    /// clips themselves give, to the byte, also when several extractions share the library at once.
    /// </summary>
    public class NeutralLibraryTests
    {
        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
        static readonly string[] Styles = { "elderly_001", "active_001", "feminine_001", "masculine_001" };

        [Test]
        public void OneLibraryForManyStyles_GivesTheBytesOfExtractingAgainstTheClips()
        {
            MotionClip[] neutrals = { Clip("normal_001"), Clip("normal_002"), Clip("normal_003") };
            var library = new NeutralLibrary(neutrals);
            foreach (string name in Styles.Take(2))
            {
                MotionClip style = Clip(name);
                string expected = SfSetWriter.Write(FeatureExtractor.Extract(style, neutrals).Set);
                string actual = SfSetWriter.Write(FeatureExtractor.Extract(style, library).Set);
                Assert.AreEqual(expected, actual, name);
            }
        }

        [Test]
        public void ParallelExtractions_ShareOneLibrary()
        {
            var library = new NeutralLibrary(new[] { Clip("normal_001"), Clip("normal_003") });
            MotionClip[] styles = Styles.Select(Clip).ToArray();
            string[] sequential = styles.Select(s => SfSetWriter.Write(FeatureExtractor.Extract(s, library).Set)).ToArray();
            var parallel = new string[styles.Length];
            Parallel.For(0, styles.Length, i => parallel[i] = SfSetWriter.Write(FeatureExtractor.Extract(styles[i], library).Set));
            CollectionAssert.AreEqual(sequential, parallel);
            Assert.AreEqual(4, sequential.Distinct().Count(), "four styles, four different sets");
        }

        [Test]
        public void AnEmptyLibrary_IsRefused()
        {
            Assert.Throws<ArgumentException>(() => new NeutralLibrary(Array.Empty<MotionClip>()));
        }
    }
}

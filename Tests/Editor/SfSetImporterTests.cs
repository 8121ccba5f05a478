using System.IO;
using MotionStyle.Core.Serialization;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace MotionStyle.Tests
{
    /// <summary>
    /// EditMode tests of <see cref="MotionStyle.Editor.SfSetImporter"/>: a shipped <c>.sfset</c> copied into the project
    /// must import as a <see cref="StyleFeatureSet"/> (not a TextAsset, which is what a two-part extension gives before
    /// Unity 6000.3), with the file's features.
    /// </summary>
    public class SfSetImporterTests
    {
        const string SetFile = "walk_elderly.sfset";

        // Unity resolves the virtual Packages/ path to wherever the package lives (embedded, local or cache).
        static string ShippedSet => Path.GetFullPath("Packages/com.motionstyle.features/Samples~/NpcWalkStyling/Styles/" + SetFile);

        string m_Folder;

        [SetUp]
        public void SetUp() => m_Folder = EditorTestClips.CreateScratchFolder();

        [TearDown]
        public void TearDown() => EditorTestClips.DeleteScratchFolder();

        [Test]
        public void ShippedSfSet_ImportsAsStyleFeatureSet_WithTheFilesDofsAndTemporalRatio()
        {
            string path = m_Folder + "/" + SetFile;
            File.Copy(ShippedSet, Path.GetFullPath(path), true);
            AssetDatabase.ImportAsset(path);

            Object main = AssetDatabase.LoadMainAssetAtPath(path);
            Assert.That(main, Is.Not.Null, "nothing imported");
            Assert.That(main, Is.InstanceOf<StyleFeatureSet>(), $"imported as {main.GetType().Name}: the importer was not picked");
            var set = (StyleFeatureSet)main;
            var expected = SfSetJson.Read(File.ReadAllText(ShippedSet), SetFile);
            Assert.AreEqual("walk_elderly", set.name);
            Assert.AreEqual(expected.DofCount, set.DofCount);
            Assert.AreEqual(expected.Temporal.Ratio, set.Temporal, 0.0, "doubles are stored as read");
            Assert.AreEqual(expected.Dofs[0].Name, set.GetDofName(0));
        }
    }
}

using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Reports;
using MotionStyle.Editor;
using NUnit.Framework;
using UnityEditor;

namespace MotionStyle.Tests
{
    /// <summary>EditMode: batch conversion writes one asset per readable clip and reports a broken one without stopping.</summary>
    public class BatchModeTests
    {
        string m_Styled, m_Neutral, m_Output;

        [SetUp]
        public void SetUp()
        {
            EditorTestClips.CreateScratchFolder();
            m_Styled = EditorTestClips.Folder("Styled");
            m_Neutral = EditorTestClips.Folder("Neutral");
            m_Output = EditorTestClips.Root + "/Out";
            EditorTestClips.Save(EditorTestClips.HumanoidWalk("Walk", 2, 1, 0), m_Neutral);
            EditorTestClips.Save(EditorTestClips.HumanoidWalk("Sad", 3, 1.5, 0.3), m_Styled);
            EditorTestClips.Save(EditorTestClips.HumanoidWalk("Proud", 2, 0.9, -0.2), m_Styled);
        }

        [TearDown]
        public void TearDown() => EditorTestClips.DeleteScratchFolder();

        BatchRequest Request() => new BatchRequest
        {
            StyleFolder = m_Styled,
            NeutralFolder = m_Neutral,
            OutputFolder = m_Output,
            Settings = new ExtractorSettings { Rig = RigType.Humanoid },
        };

        [Test]
        public void Batch_WritesOneAssetPerClip_AndReportsABrokenClipWithoutStopping()
        {
            EditorTestClips.Save(EditorTestClips.Broken("Broken"), m_Styled); // sorts first: the others come after it

            BatchSummary summary = BatchConverter.Convert(Request());

            Assert.AreEqual(3, summary.Entries.Count, summary.ToText());
            Assert.AreEqual(1, summary.FailedCount, summary.ToText());
            BatchEntry broken = summary.Entries.Find(e => e.Clip == "Broken");
            Assert.That(broken, Is.Not.Null);
            StringAssert.Contains("no humanoid muscle curves", broken.Error);
            Assert.AreEqual(2, AssetDatabase.FindAssets("t:StyleFeatureSet", new[] { m_Output }).Length);
            Assert.That(AssetDatabase.LoadAssetAtPath<StyleFeatureSet>(m_Output + "/Sad.sfset.asset") != null);
            Assert.That(AssetDatabase.LoadAssetAtPath<StyleFeatureSet>(m_Output + "/Proud.sfset.asset") != null);
            Assert.AreEqual(BatchSummary.ExitFailures, summary.ExitCode);
            Assert.AreEqual(1.5, summary.Entries.Find(e => e.Clip == "Sad").Temporal.Value, 1e-6);
        }

        [Test]
        public void Batch_RunTwice_AddsSuffixes_InsteadOfOverwriting()
        {
            BatchConverter.Convert(Request());
            BatchSummary second = BatchConverter.Convert(Request());
            Assert.AreEqual(0, second.FailedCount, second.ToText());
            Assert.That(AssetDatabase.LoadAssetAtPath<StyleFeatureSet>(m_Output + "/Sad 1.sfset.asset") != null);
            Assert.AreEqual(4, AssetDatabase.FindAssets("t:StyleFeatureSet", new[] { m_Output }).Length);
        }

        [Test]
        public void CommandLine_ConvertsAndReturnsZero_WhenEveryClipConverts()
        {
            int code = BatchConverter.Run(new[]
            {
                "Unity", "-batchmode", "-executeMethod", "MotionStyle.Editor.BatchConverter.RunFromCommandLine",
                "-styleFolder", m_Styled, "-neutralFolder", m_Neutral, "-outputFolder", m_Output, "-rig", "humanoid",
            });
            Assert.AreEqual(BatchSummary.ExitSuccess, code);
            Assert.AreEqual(2, AssetDatabase.FindAssets("t:StyleFeatureSet", new[] { m_Output }).Length);
        }
    }
}

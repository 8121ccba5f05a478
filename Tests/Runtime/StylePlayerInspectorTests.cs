#if UNITY_EDITOR
using System.Collections;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;
using UnityEngine.TestTools;

namespace MotionStyle.Tests
{
    /// <summary>
    /// Inspector edits in Play mode, made as the Inspector makes them: through a <see cref="SerializedObject"/>, whose
    /// <c>ApplyModifiedProperties</c> writes the fields and calls <c>OnValidate</c>. Before the fix the player read its
    /// Styles list only in <c>OnEnable</c> and every assertion on a weight below failed. Core's
    /// <c>StyleListReconcilerTests</c> drive the same decisions frame by frame without Unity.
    /// </summary>
    [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class StylePlayerInspectorTests : FixedFrameTimeFixture
    {
        const int EditFadeFrames = 15; // StyleListReconciler.EditFadeSeconds (0.25 s) at 60 Hz
        StylePlayerTestRig m_Rig;

        [TearDown]
        public void TearDown()
        {
            m_Rig?.Dispose();
            m_Rig = null;
        }

        static void EditStyles(StylePlayer player, params (StyleFeatureSet set, float weight)[] list)
        {
            var so = new SerializedObject(player);
            SerializedProperty styles = so.FindProperty("m_Styles");
            styles.arraySize = list.Length;
            for (int i = 0; i < list.Length; i++)
            {
                SerializedProperty layer = styles.GetArrayElementAtIndex(i);
                layer.FindPropertyRelative("m_Set").objectReferenceValue = list[i].set;
                layer.FindPropertyRelative("m_Weight").floatValue = list[i].weight;
            }
            so.ApplyModifiedProperties();
        }

        IEnumerator StartWithSwayListed()
        {
            m_Rig = new StylePlayerTestRig(1f);
            EditStyles(m_Rig.Player, (m_Rig.Sway, 1f)); // before enabling: the list the player starts from
            m_Rig.Enable();
            yield return null;
            Assert.AreEqual(1f, m_Rig.Player.GetWeight(m_Rig.Sway), 0f);
        }

        [UnityTest]
        public IEnumerator EditedWeight_FadesToIt()
        {
            yield return StartWithSwayListed();
            EditStyles(m_Rig.Player, (m_Rig.Sway, 0.25f));
            yield return null;
            float first = m_Rig.Player.GetWeight(m_Rig.Sway);
            Assert.That(first, Is.LessThan(1f).And.GreaterThan(0.25f), "a fade, not a jump");
            for (int f = 1; f < EditFadeFrames + 2; f++) yield return null;
            Assert.AreEqual(0.25f, m_Rig.Player.GetWeight(m_Rig.Sway), 1e-6f);
        }

        [UnityTest]
        public IEnumerator AddedSet_FadesIn_RemovedSet_FadesOutAndLeaves()
        {
            yield return StartWithSwayListed();
            EditStyles(m_Rig.Player, (m_Rig.Sway, 1f), (m_Rig.Lean, 0.5f));
            yield return null;
            Assert.AreEqual(2, m_Rig.Player.StyleCount, "the added set joins the blend");
            for (int f = 0; f < EditFadeFrames + 2; f++) yield return null;
            Assert.AreEqual(0.5f, m_Rig.Player.GetWeight(m_Rig.Lean), 1e-6f);

            EditStyles(m_Rig.Player, (m_Rig.Lean, 0.5f));
            yield return null;
            Assert.AreEqual(2, m_Rig.Player.StyleCount, "fading out, still in the blend");
            for (int f = 0; f < EditFadeFrames + 2; f++) yield return null;
            Assert.AreEqual(1, m_Rig.Player.StyleCount, "silent, then removed");
            Assert.AreSame(m_Rig.Lean, m_Rig.Player.GetStyle(0));
            Assert.AreEqual(0.5f, m_Rig.Player.GetWeight(m_Rig.Lean), 1e-6f);
        }

        [UnityTest]
        public IEnumerator EditedNeutralClip_RestartsThePlayback_OnTheNewClip()
        {
            yield return StartWithSwayListed();
            AnimationClip walk = TestClipAssets.Load(TestClipAssets.WalkForward);
            var so = new SerializedObject(m_Rig.Player);
            so.FindProperty("m_NeutralClip").objectReferenceValue = walk;
            so.ApplyModifiedProperties();
            yield return null;
            Assert.That(m_Rig.Player.IsPlaying, Is.True);
            Assert.AreSame(walk, m_Rig.Player.PlayingClip, "the graph plays the edited clip (before the fix it played the old one)");
            Assert.AreEqual(1f, m_Rig.Player.GetWeight(m_Rig.Sway), 0f, "the blend is kept over the restart");
        }
    }
}
#endif

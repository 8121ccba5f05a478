using NUnit.Framework;
using UnityEngine;

namespace MotionStyle.Tests
{
    /// <summary>EditMode: outside Play mode a <see cref="StylePlayer"/> builds no PlayableGraph (nor persistent arrays).</summary>
    public class StylePlayerEditModeTests
    {
        GameObject m_Object;
        AnimationClip m_Clip;

        [TearDown]
        public void TearDown()
        {
            if (m_Object != null) Object.DestroyImmediate(m_Object);
            if (m_Clip != null) Object.DestroyImmediate(m_Clip);
        }

        [Test]
        public void SettingTheNeutralClipInEditMode_BuildsNoGraph()
        {
            m_Object = new GameObject("Edit Mode Player");
            m_Object.AddComponent<Animator>();
            var player = m_Object.AddComponent<StylePlayer>();
            m_Clip = new AnimationClip { name = "Standing" };
            m_Clip.SetCurve("", typeof(Transform), "localPosition.y", AnimationCurve.Constant(0f, 1f, 0.9f));
            player.NeutralClip = m_Clip;
            player.BindNeutralPhase(new double[] { 0, 1 });
            Assert.That(player.IsPlaying, Is.False);
            Assert.AreEqual(m_Clip, player.NeutralClip);
        }
    }
}

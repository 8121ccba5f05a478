using System;
using MotionStyle.Internal;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.Experimental.Animations;
using UnityEngine.TestTools;

namespace MotionStyle.Tests
{
    /// <summary>
    /// PlayMode: how <see cref="StylePlayer"/> sits on the Animator (output order and source), and that rebuilding its
    /// job data neither piles up stream bindings nor, when it throws, leaves the job on freed arrays.
    /// </summary>
    [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class StylePlayerBindingTests
    {
        // The rig's generic bindings: Hips (the sway and lean sets' one bone) and hip, knee, ankle, toe per leg.
        const int RigTransforms = 1 + 2 * 4;

        StylePlayerTestRig m_Rig;

        [TearDown]
        public void TearDown()
        {
            m_Rig?.Dispose();
            m_Rig = null;
        }

        [Test]
        public void Output_HasAnExplicitSortingOrder_AndStartsFromDefaultValues()
        {
            m_Rig = new StylePlayerTestRig(1f);
            m_Rig.Enable();
            Assert.That(m_Rig.Player.IsPlaying, Is.True);
            Assert.AreEqual(StylePlayer.OutputSortingOrder, m_Rig.Player.Output.GetSortingOrder());
            Assert.Less(StylePlayer.OutputSortingOrder, (ushort)1000, "before Animation Rigging's outputs (RigBuilderUtils: 1000)");
            Assert.AreEqual(AnimationStreamSource.DefaultValues, m_Rig.Player.Output.GetAnimationStreamSource());
        }

        [Test]
        public void Rebuilding_BindsEachTransformToTheStreamOnce()
        {
            m_Rig = new StylePlayerTestRig(1f);
            m_Rig.Enable();
            Animator animator = m_Rig.Root.GetComponent<Animator>();
            var left = new LegBones();
            left.Set(m_Rig.Left[0], m_Rig.Left[1], m_Rig.Left[2], m_Rig.Left[3]);
            var right = new LegBones();
            right.Set(m_Rig.Right[0], m_Rig.Right[1], m_Rig.Right[2], m_Rig.Right[3]);
            var binder = new StyleJobBinder();
            try
            {
                // What the player does on each change of sets, legs or binding.
                for (int build = 0; build < 4; build++)
                {
                    StyleFeatureSet[] sets = build % 2 == 0 ? new[] { m_Rig.Sway } : new[] { m_Rig.Sway, m_Rig.Lean };
                    binder.Build(animator, sets, new SerializedBinding(), true, left, right, m_Rig.Clip.name);
                    Assert.AreEqual(RigTransforms, binder.StreamBindings, $"build {build}");
                }
                Assert.That(binder.Job.FootIk, Is.True, "the legs were bound");
            }
            finally { binder.Dispose(); }
            Assert.AreEqual(0, binder.StreamBindings, "a new enable binds afresh");
        }

        [Test]
        public void ABuildThatThrows_KeepsThePreviousArraysAlive()
        {
            m_Rig = new StylePlayerTestRig(1f);
            m_Rig.Enable();
            Animator animator = m_Rig.Root.GetComponent<Animator>();
            var binder = new StyleJobBinder();
            try
            {
                binder.Build(animator, new[] { m_Rig.Sway }, new SerializedBinding(), true, null, null, m_Rig.Clip.name);
                int channels = binder.Job.Channels;
                float firstValue = binder.Job.Tables[0];
                // A null set fails the build part-way (as an asset made invalid while playing would).
                Assert.Throws<NullReferenceException>(() =>
                    binder.Build(animator, new StyleFeatureSet[] { m_Rig.Sway, null }, new SerializedBinding(), true, null, null, m_Rig.Clip.name));
                // Disposed arrays throw ObjectDisposedException on access in the Editor: these must still be the old, live ones.
                Assert.AreEqual(firstValue, binder.Job.Tables[0]);
                Assert.AreEqual(1, binder.Weights.Length, "the weights of the one set that was bound");
                Assert.AreEqual(channels, binder.Job.Channels);
                Assert.AreEqual(1, binder.Cadence.Length, "the cadence of the one set that was bound");
            }
            finally { binder.Dispose(); }
        }
    }
}

using System.Collections;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>PlayMode: a <see cref="StylePlayer"/> with a measured <see cref="StyleNeutralBinding"/> plays from its data.</summary>
    [PrebuildSetup(typeof(TestClipAssets)), PostBuildCleanup(typeof(TestClipAssets))]
    public class NeutralBindingPlayerTests
    {
        const double MeasuredPhaseAtStart = 0.25;

        StylePlayerTestRig m_Rig;
        StyleNeutralBinding m_Binding;
        AnimationClip m_OtherClip;

        [TearDown]
        public void TearDown()
        {
            m_Rig?.Dispose();
            m_Rig = null;
            if (m_Binding != null) Object.Destroy(m_Binding);
        }

        // The rig binds contacts by code; forget them, so whatever the player reports comes from the asset (or the fallback).
        StylePlayerTestRig UnboundRig()
        {
            var rig = new StylePlayerTestRig(1f);
            rig.Player.ClearBinding();
            return rig;
        }

        static StyleNeutralBinding Measured(AnimationClip clip)
        {
            int frames = (int)(clip.length * StylePlayerTestRig.FrameRate) + 1;
            var down = new bool[frames];
            for (int f = 0; f < frames; f++) down[f] = true;
            var contacts = new FootContacts(new FootContactTrack(down), new FootContactTrack((bool[])down.Clone()), StylePlayerTestRig.FrameRate, 0, 0);
            var binding = ScriptableObject.CreateInstance<StyleNeutralBinding>();
            binding.name = "Measured";
            // A quarter cycle in at the start (the assumed phase starts at 0), one cycle a second.
            binding.SetClipData(clip, StylePlayerTestRig.FrameRate, new double[] { MeasuredPhaseAtStart, MeasuredPhaseAtStart + clip.length }, contacts);
            return binding;
        }

        [UnityTest]
        public IEnumerator WithoutABinding_ContactsAreAssumed()
        {
            m_Rig = UnboundRig();
            m_Rig.Enable();
            yield return null;
            Assert.AreEqual(FootContactSource.AssumedFromGaitPhase, m_Rig.Player.ContactSource);
        }

        [UnityTest]
        public IEnumerator AMeasuredBinding_SuppliesTheContacts_AndThePhase()
        {
            m_Rig = UnboundRig();
            m_Binding = Measured(m_Rig.Clip);
            Assert.That(m_Binding.IsValid(out string message), Is.True, message);
            m_Rig.Player.NeutralBinding = m_Binding;
            m_Rig.Enable();
            Assert.AreEqual(FootContactSource.BoundNeutral, m_Rig.Player.ContactSource, "the measured contacts are applied in OnEnable");
            Assert.AreEqual(MeasuredPhaseAtStart, m_Rig.Player.Phase, 1e-6, "the measured phase, not the assumed one (Phase At Start 0)");
            yield return null;
            Assert.AreEqual(FootContactSource.BoundNeutral, m_Rig.Player.ContactSource);
        }

        [UnityTest]
        public IEnumerator ABindingSetWhilePlaying_IsAppliedAtOnce()
        {
            m_Rig = UnboundRig();
            m_Rig.Enable();
            yield return null;
            m_Binding = Measured(m_Rig.Clip);
            m_Rig.Player.NeutralBinding = m_Binding;
            Assert.AreEqual(FootContactSource.BoundNeutral, m_Rig.Player.ContactSource);
        }

        [UnityTest]
        public IEnumerator ABindingMeasuredFromAnotherClip_IsIgnored()
        {
            m_Rig = UnboundRig();
            m_OtherClip = TestClipAssets.Load(TestClipAssets.Other);
            m_Binding = Measured(m_OtherClip);
            m_Rig.Player.NeutralBinding = m_Binding;
            m_Rig.Enable(); // warns once that the binding belongs to "Other"
            yield return null;
            Assert.AreEqual(FootContactSource.AssumedFromGaitPhase, m_Rig.Player.ContactSource);
        }
    }
}

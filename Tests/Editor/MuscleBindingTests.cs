using System.Collections.Generic;
using System.Linq;
using MotionStyle.Authoring.Rigs;
using MotionStyle.Internal;
using NUnit.Framework;
using UnityEngine;

namespace MotionStyle.Tests
{
    /// <summary>
    /// Humanoid sets name their DOFs by <c>HumanTrait.MuscleName</c>; the player binds them to <c>MuscleHandle</c>s,
    /// whose native names may use the clip-curve form for fingers. Every muscle must bind, whichever form it is given in.
    /// </summary>
    public class MuscleBindingTests
    {
        [Test]
        public void EveryHumanTraitMuscle_BindsToAMuscleHandle()
        {
            string[] muscles = HumanTrait.MuscleName;
            Assert.AreEqual(HumanTrait.MuscleCount, muscles.Length);
            RigChannels rig = RigChannels.Human(new List<string[]> { muscles });
            string[] unbound = muscles.Where(m => !rig.Names.Contains(m)).ToArray();
            Assert.That(unbound, Is.Empty, "unbound muscles: " + string.Join(", ", unbound));
            Assert.AreEqual(muscles.Length, rig.Muscles.Length);
        }

        [Test]
        public void FingerMuscles_InClipAttributeForm_BindAfterTheOneMapping()
        {
            // What a set read from clip curves would name, mapped back the way the sampler does (HumanoidCurveNames).
            string[] fromClip = HumanTrait.MuscleName.Select(HumanoidCurveNames.ClipAttributeOf).Select(HumanoidCurveNames.MuscleNameOf).ToArray();
            CollectionAssert.AreEqual(HumanTrait.MuscleName, fromClip);
            Assert.That(HumanTrait.MuscleName.Count(m => HumanoidCurveNames.ClipAttributeOf(m) != m), Is.EqualTo(40), "the 40 finger muscles are renamed in clips");
        }
    }
}

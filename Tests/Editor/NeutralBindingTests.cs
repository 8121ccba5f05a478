using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Sampling;
using MotionStyle.Core.Features;
using MotionStyle.Editor;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>EditMode: baking a <see cref="StyleNeutralBinding"/> from generated humanoid clips.</summary>
    public class NeutralBindingTests
    {
        const double Period = 1.2, Seconds = 2.4, Speed = 1.2; // two gait cycles walking forward at 1.2 units/s
        const double StanceFraction = 0.6, AnkleHeight = 0.08, SwingHeight = 0.12;
        const string Thigh = "Left Upper Leg Front-Back", OtherThigh = "Right Upper Leg Front-Back";

        readonly List<Object> m_Created = new List<Object>();

        [SetUp]
        public void SetUp() => EditorTestClips.CreateScratchFolder();

        [TearDown]
        public void TearDown()
        {
            foreach (Object o in m_Created) if (o != null && !AssetDatabase.Contains(o)) Object.DestroyImmediate(o);
            m_Created.Clear();
            EditorTestClips.DeleteScratchFolder();
        }

        [Test]
        public void BakingAGeneratedWalk_GivesPhaseAndContactsOfTheRightLength()
        {
            AnimationClip clip = Walk("Walk");
            var binding = ScriptableObject.CreateInstance<StyleNeutralBinding>();
            m_Created.Add(binding);
            var notes = new List<string>();
            NeutralBindingMeasurement.Measure(binding, clip, null, 60, notes);

            int frames = SamplingGrid.FrameCount(clip.length, 60);
            Assert.That(binding.IsValid(out string message), Is.True, message);
            Assert.That(binding.IsFor(clip), Is.True);
            Assert.That(binding.HasPhase, Is.True, string.Join("\n", notes));
            Assert.AreEqual(frames, binding.PhaseSampleCount);
            double[] phase = binding.GetPhaseCycles();
            Assert.AreEqual(Seconds / Period, phase[phase.Length - 1] - phase[0], 0.15, "two cycles over the clip");
            Assert.That(binding.HasContacts, Is.True, string.Join("\n", notes));
            Assert.AreEqual(frames, binding.ContactFrameCount);
            var contacts = binding.GetContacts();
            for (int foot = 0; foot < 2; foot++)
            {
                double stance = contacts[foot].ContactFrameCount / (double)frames;
                Assert.AreEqual(StanceFraction, stance, 0.1, $"foot {foot}: stance share of the frames");
            }
        }

        [TestCase(true, 0f, "Mirror")]
        [TestCase(false, 0.25f, "Cycle Offset 0.25")]
        public void AClipPlayedMirroredOrOffset_IsRefused_NamingTheSetting(bool mirror, float cycleOffset, string named)
        {
            // The binding is measured from raw curves; an AnimationClipPlayable applies these settings when it plays.
            AnimationClip clip = Walk("Mirrored Walk");
            AnimationClipSettings settings = AnimationUtility.GetAnimationClipSettings(clip);
            settings.mirror = mirror;
            settings.cycleOffset = cycleOffset;
            AnimationUtility.SetAnimationClipSettings(clip, settings);
            var binding = ScriptableObject.CreateInstance<StyleNeutralBinding>();
            m_Created.Add(binding);
            var e = Assert.Throws<ArgumentException>(() => NeutralBindingMeasurement.Measure(binding, clip, null, 60, new List<string>()));
            StringAssert.Contains("'Mirrored Walk' plays with " + named, e.Message);
            Assert.That(binding.HasPhase, Is.False, "nothing was measured");
        }

        [Test]
        public void AClipWithoutFootGoals_MeasuresNoPhaseNorContacts_AndSaysSo()
        {
            AnimationClip clip = EditorTestClips.Save(EditorTestClips.HumanoidWalk("Muscles Only", 2, 1, 0), EditorTestClips.Root);
            var binding = ScriptableObject.CreateInstance<StyleNeutralBinding>();
            m_Created.Add(binding);
            var notes = new List<string>();
            NeutralBindingMeasurement.Measure(binding, clip, null, 60, notes);
            Assert.That(binding.IsValid(out string message), Is.True, message);
            Assert.That(binding.HasPhase, Is.False);
            Assert.That(binding.HasContacts, Is.False);
            Assert.That(notes, Is.Not.Empty);
        }

        [Test]
        public void ANonCyclicSet_IsAlignedOncePerClipFrame_AndACyclicOneIsNot()
        {
            AnimationClip clip = Walk("Walk");
            StyleFeatureSet timeline = StyleFeatureSet.Create(TimelineSet(clip.length));
            timeline.name = "Timeline";
            StyleFeatureSet cyclic = StyleFeatureSet.Create(CyclicSet(clip.length));
            cyclic.name = "Cyclic";
            m_Created.Add(timeline);
            m_Created.Add(cyclic);
            var binding = ScriptableObject.CreateInstance<StyleNeutralBinding>();
            m_Created.Add(binding);
            var notes = new List<string>();
            NeutralBindingMeasurement.Measure(binding, clip, new[] { timeline, cyclic }, 60, notes);

            Assert.AreEqual(1, binding.AlignmentCount, string.Join("\n", notes));
            Assert.That(binding.TryGetAlignment(timeline, out double[] frames), Is.True);
            Assert.AreEqual(timeline.FrameCount, frames.Length, "the clip's frame for each of the set's frames");
            Assert.AreEqual(SamplingGrid.FrameCount(clip.length, timeline.FrameRate) - 1, frames[frames.Length - 1], 0.5, "CoTW aligns the ends (PlayerModel.StyleFramesOfClipFrames relies on it)");
            for (int f = 1; f < frames.Length; f++) Assert.That(frames[f], Is.GreaterThanOrEqualTo(frames[f - 1]), $"monotone at {f}");
            Assert.That(binding.TryGetAlignment(cyclic, out _), Is.False);
        }

        [Test]
        public void MeasureToAsset_WritesNextToTheClip_AndMeasuringAgainUpdatesInPlace()
        {
            AnimationClip clip = Walk("Walk");
            var notes = new List<string>();
            StyleNeutralBinding first = NeutralBindingMeasurement.MeasureToAsset(clip, null, NeutralBindingMeasurement.FindExisting(clip), null, notes);
            string path = AssetDatabase.GetAssetPath(first);
            Assert.AreEqual(EditorTestClips.Root + "/Walk Binding.asset", path);
            StyleNeutralBinding again = NeutralBindingMeasurement.MeasureToAsset(clip, null, NeutralBindingMeasurement.FindExisting(clip), null, notes);
            Assert.AreSame(first, again);
            StyleNeutralBinding fresh = NeutralBindingMeasurement.MeasureToAsset(clip, null, null, null, notes);
            Assert.AreEqual(EditorTestClips.Root + "/Walk Binding 1.asset", AssetDatabase.GetAssetPath(fresh), "never overwrites");
        }

        // A humanoid walk: thighs swing, the body moves forward, the foot goals (relative to the body) plant and swing.
        AnimationClip Walk(string name)
        {
            var clip = new AnimationClip { name = name, frameRate = 30 };
            int keys = (int)Math.Round(Seconds * 30) + 1;
            Set(clip, Thigh, keys, t => 0.6 * Math.Sin(2 * Math.PI * t / Period));
            Set(clip, OtherThigh, keys, t => -0.6 * Math.Sin(2 * Math.PI * t / Period));
            Set(clip, "RootT.x", keys, t => 0);
            Set(clip, "RootT.y", keys, t => 1.0);
            Set(clip, "RootT.z", keys, t => Speed * t);
            for (int foot = 0; foot < 2; foot++)
            {
                string goal = foot == 0 ? "LeftFootT" : "RightFootT";
                double offset = foot == 0 ? 0 : 0.5, x = foot == 0 ? -0.1 : 0.1;
                Set(clip, goal + ".x", keys, t => x);
                Set(clip, goal + ".y", keys, t => FootHeight(t / Period + offset) - 1.0);
                Set(clip, goal + ".z", keys, t => FootForward(t / Period + offset) - Speed * t);
            }
            return EditorTestClips.Save(clip, EditorTestClips.Root);
        }

        static double FootHeight(double cycles)
        {
            double c = cycles - Math.Floor(cycles);
            return c < StanceFraction ? AnkleHeight : AnkleHeight + SwingHeight * Math.Sin(Math.PI * (c - StanceFraction) / (1 - StanceFraction));
        }

        static double FootForward(double cycles)
        {
            double whole = Math.Floor(cycles), c = cycles - whole, stride = Speed * Period;
            double s = c < StanceFraction ? 0 : 0.5 * (1 - Math.Cos(Math.PI * (c - StanceFraction) / (1 - StanceFraction)));
            return (whole + s) * stride;
        }

        // A non-cyclic set whose reference neutral is the walk's thighs (so CoTW has something to match).
        static SecondaryFeatureSet TimelineSet(double seconds)
        {
            const double rate = 60;
            int frames = SamplingGrid.FrameCount(seconds, rate);
            var zeros = new double[frames][];
            var neutral = new double[frames][];
            var warp = new double[frames];
            for (int f = 0; f < frames; f++)
            {
                zeros[f] = new double[2];
                double t = f / rate;
                neutral[f] = new[] { 0.6 * Math.Sin(2 * Math.PI * t / Period), -0.6 * Math.Sin(2 * Math.PI * t / Period) };
                warp[f] = f;
            }
            return new SecondaryFeatureSet
            {
                Source = { FrameRate = rate, FrameCount = frames },
                Dofs = new[] { new DofFeature(Thigh, 2, 4), new DofFeature(OtherThigh, 2, 4) },
                Timeline = { Movement = zeros, Posture = (double[][])zeros.Clone(), PostureAverage = new double[2] },
                Neutral = { Name = "Reference", WarpPath = warp, FrameCount = frames, Signals = neutral },
            };
        }

        // A cyclic set (a cycle form): played by gait phase, so it needs no alignment.
        static SecondaryFeatureSet CyclicSet(double seconds)
        {
            SecondaryFeatureSet set = TimelineSet(seconds);
            const int samples = 32;
            var posture = new double[samples][];
            for (int k = 0; k < samples; k++) posture[k] = new[] { 0.1 * Math.Sin(2 * Math.PI * k / samples), 0.0 };
            set.Cycle = new CycleForm { Posture = posture, Movement = (double[][])posture.Clone(), StylePeriodSeconds = Period, NeutralPeriodSeconds = Period, Cycles = 2 };
            return set;
        }

        static void Set(AnimationClip clip, string attribute, int keys, Func<double, double> value)
        {
            var k = new Keyframe[keys];
            for (int i = 0; i < keys; i++) k[i] = new Keyframe(i / 30f, (float)value(i / 30.0));
            AnimationUtility.SetEditorCurve(clip, EditorCurveBinding.FloatCurve("", typeof(Animator), attribute), new AnimationCurve(k));
        }
    }
}

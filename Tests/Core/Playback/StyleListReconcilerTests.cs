#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    // Inspector edits of a playing StylePlayer's Styles list, frame by frame at 60 Hz: the reconciler does what
    // StylePlayer.OnValidate/Update hand it, the fader is stepped as StylePlayback.Step steps it.
    public class StyleListReconcilerTests
    {
        sealed class Set { public readonly string Name; public Set(string name) { Name = name; } public override string ToString() => Name; }

        const double Dt = 1.0 / 60;
        const double Fade = StyleListReconciler<Set>.EditFadeSeconds;
        static readonly Set Elderly = new Set("elderly"), Feminine = new Set("feminine"), Angry = new Set("angry");

        // NUnit keeps one fixture instance: fresh state per test (SetUp).
        List<Set> _playing = new List<Set>();
        WeightFader _fader = new WeightFader();
        StyleListReconciler<Set> _reconciler = new StyleListReconciler<Set>();

        int Edit(params (Set? set, double weight)[] list) => Edit(_ => true, list);

        int Edit(Func<Set, bool> usable, params (Set? set, double weight)[] list)
        {
            var sets = new Set?[list.Length];
            var weights = new double[list.Length];
            for (int i = 0; i < list.Length; i++) (sets[i], weights[i]) = list[i];
            return _reconciler.Apply(sets, weights, _playing, _fader, usable, Fade);
        }

        // Steps the fade frame by frame for `seconds`, removing silent sets each frame as the player's Update does.
        int Run(double seconds)
        {
            int removed = 0;
            for (int f = 0; f < (int)Math.Round(seconds / Dt); f++)
            {
                _fader.Step(Dt);
                if (_reconciler.RemoveSilent(_playing, _fader)) removed++;
            }
            return removed;
        }

        double Weight(Set set) { int i = _playing.IndexOf(set); return i >= 0 ? _fader[i] : double.NaN; }

        [SetUp]
        public void StartWithElderlyAtOne()
        {
            _playing = new List<Set>();
            _fader = new WeightFader();
            _reconciler = new StyleListReconciler<Set>();
            // What OnEnable does with the serialized list: the same Apply, no fade.
            Assert.That(_reconciler.Apply(new[] { Elderly }, new[] { 1.0 }, _playing, _fader, _ => true, 0), Is.EqualTo(1));
            Assert.That(Weight(Elderly), Is.EqualTo(1));
        }

        [Test]
        public void EditedWeight_FadesToIt_OverTheEditFade_WithoutARebind()
        {
            Assert.That(Edit((Elderly, 0.4)), Is.EqualTo(0), "no set joined: no rebind");
            _fader.Step(Dt);
            double first = Weight(Elderly);
            Assert.That(first, Is.LessThan(1).And.GreaterThan(0.4), "one frame in, between the old and the new weight: a fade, not a jump");
            Run(Fade - 2 * Dt);
            Assert.That(Weight(Elderly), Is.GreaterThan(0.4), "still fading a frame before the fade ends");
            Run(Dt);
            Assert.That(Weight(Elderly), Is.EqualTo(0.4).Within(1e-12), "arrives when the fade ends");
        }

        [Test]
        public void AddedSet_JoinsAtZero_AndFadesIn_TheOtherUntouched()
        {
            Assert.That(Edit((Elderly, 1), (Feminine, 0.5)), Is.EqualTo(1), "one set joined: rebind once");
            Assert.That(_playing, Is.EqualTo(new[] { Elderly, Feminine }));
            Assert.That(Weight(Feminine), Is.EqualTo(0), "joins silent");
            Run(Fade);
            Assert.That(Weight(Feminine), Is.EqualTo(0.5).Within(1e-12));
            Assert.That(Weight(Elderly), Is.EqualTo(1).Within(1e-12));
        }

        [Test]
        public void RemovedSet_FadesOut_ThenLeavesTheBlendOnce()
        {
            Edit((Elderly, 1), (Feminine, 1));
            Run(Fade);
            Assert.That(Edit((Feminine, 1)), Is.EqualTo(0));
            Assert.That(_reconciler.LeavingCount, Is.EqualTo(1));
            Assert.That(Run(Fade / 2), Is.EqualTo(0), "half-way: still fading out, still in the blend");
            Assert.That(Weight(Elderly), Is.GreaterThan(0).And.LessThan(1));
            Assert.That(Run(Fade / 2 + 2 * Dt), Is.EqualTo(1), "removed once, when silent");
            Assert.That(_playing, Is.EqualTo(new[] { Feminine }));
            Assert.That(_fader.Count, Is.EqualTo(1));
            Assert.That(Weight(Feminine), Is.EqualTo(1).Within(1e-12), "the remaining weight shifted down with its set");
        }

        [Test]
        public void UnrelatedEdit_KeepsTheMoodCodeSet()
        {
            // Code: SetStyle(angry) -> angry joins at 1, elderly to 0 (the player's SetStyle does exactly this).
            _playing.Add(Angry); _fader.Resize(2);
            _fader.SetTarget(0, 0); _fader.SetTarget(1, 1); _fader.Begin(0.5);
            Run(0.5);
            // The designer edits another entry's weight (feminine added); elderly's authored weight is still 1.
            Edit((Elderly, 1), (Feminine, 0.3));
            Run(Fade);
            Assert.That(Weight(Angry), Is.EqualTo(1).Within(1e-12), "a set code added is not the Inspector's to remove");
            Assert.That(Weight(Elderly), Is.EqualTo(0).Within(1e-12), "an entry the edit did not change keeps code's target");
            Assert.That(Weight(Feminine), Is.EqualTo(0.3).Within(1e-12));
        }

        [Test]
        public void LeavingSet_GivenAWeightByCode_Stays()
        {
            Edit();
            _fader.SetTarget(0, 0.7); _fader.Begin(0.1); // SetWeight(elderly, 0.7) mid-fade-out
            Run(1);
            Assert.That(_playing, Is.EqualTo(new[] { Elderly }));
            Assert.That(Weight(Elderly), Is.EqualTo(0.7).Within(1e-12));
            Assert.That(_reconciler.LeavingCount, Is.EqualTo(0));
        }

        [Test]
        public void NullsDuplicatesAndOutOfRangeWeights_AreReadAsTheSerializedListMeansThem()
        {
            // Mid-edit a list holds an empty slot (a new element) and Unity's duplicate of the last element.
            Assert.That(Edit((Elderly, 2), (null, 1), (Elderly, 0.1), (Feminine, -1)), Is.EqualTo(1));
            Run(Fade);
            Assert.That(Weight(Elderly), Is.EqualTo(1).Within(1e-12), "the first entry of a set counts; 2 clamps to 1");
            Assert.That(Weight(Feminine), Is.EqualTo(0), "-1 clamps to 0");
        }

        [Test]
        public void UnusableSet_IsSkipped_AndAskedAgainAtTheNextEdit()
        {
            int asked = 0;
            Assert.That(Edit(s => { asked++; return false; }, (Elderly, 1), (Angry, 1)), Is.EqualTo(0));
            Assert.That(_playing, Is.EqualTo(new[] { Elderly }), "a playing set is not asked");
            Assert.That(Edit(s => { asked++; return true; }, (Elderly, 1), (Angry, 1)), Is.EqualTo(1));
            Assert.That(asked, Is.EqualTo(2));
        }

        [Test]
        public void Undo_DropsTheSetsAFailedBindAdded()
        {
            int added = Edit((Elderly, 1), (Feminine, 1), (Angry, 1));
            StyleListReconciler<Set>.Undo(_playing, _fader, added);
            Assert.That(_playing, Is.EqualTo(new[] { Elderly }));
            Assert.That(_fader.Count, Is.EqualTo(1));
        }

        [Test]
        public void Reset_RecordsTheKeptBlend_SoOnlyLaterEditsApply()
        {
            _fader.SetTarget(0, 0.2); _fader.Begin(0); // code set 0.2; the player is disabled and enabled again, its blend kept
            _reconciler.Reset(new[] { Elderly }, new[] { 1.0 });
            Edit((Elderly, 1));
            Assert.That(_fader.Target(0), Is.EqualTo(0.2), "no edit since the reset");
        }

        [Test]
        public void Setup_ClipChangeRestarts_BindingOrLegChangeRebinds()
        {
            object clip = new object(), other = new object(), binding = new object(), knee = new object();
            var setup = new PlayerSetup(clip, binding, new object?[] { null, knee });
            Assert.That(setup.ChangeTo(new PlayerSetup(clip, binding, new object?[] { null, knee })), Is.EqualTo(SetupChange.None));
            Assert.That(setup.ChangeTo(new PlayerSetup(other, null, new object?[] { null, null })), Is.EqualTo(SetupChange.Restart));
            Assert.That(setup.ChangeTo(new PlayerSetup(clip, null, new object?[] { null, knee })), Is.EqualTo(SetupChange.Rebind));
            Assert.That(setup.ChangeTo(new PlayerSetup(clip, binding, new object?[] { knee, knee })), Is.EqualTo(SetupChange.Rebind));
        }
    }
}

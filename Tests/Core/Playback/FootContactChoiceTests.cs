#nullable enable
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>
    /// The player's choice of foot contacts (what <c>StyleJobBinder</c> used to decide itself): which source wins, which set
    /// lends its neutral's contacts, and the table each source gives, on contacts whose stances are known frames.
    /// </summary>
    public class FootContactChoiceTests
    {
        // 40 frames at 30 Hz; the left foot stands on `leftFrom`..`leftFrom` + 9, the right foot 20 frames later.
        static FootContacts Contacts(int leftFrom)
        {
            var left = new bool[40];
            var right = new bool[40];
            for (int f = leftFrom; f < leftFrom + 10; f++) { left[f] = true; right[(f + 20) % 40] = true; }
            return new FootContacts(new FootContactTrack(left), new FootContactTrack(right), 30, 10, 2);
        }

        [Test]
        public void TheClipsOwnContacts_WinOverTheSetsAndThePhase()
        {
            FootContacts bound = Contacts(0), reference = Contacts(15);
            FootContactSource source = FootContactChoice.Choose(bound, reference, anyPlaysByPhase: true, looped: false, out float[]? table, out StyleSlot slot);
            Assert.AreEqual(FootContactSource.BoundNeutral, source);
            // The bound clip's stance (left foot on frames 0..9): full weight at frame 5, none at frame 25 (the reference's stance).
            Assert.AreEqual(1f, table![5 * ContactTable.Channels + LegRig.LeftIndex]);
            Assert.AreEqual(0f, table[25 * ContactTable.Channels + LegRig.LeftIndex]);
            Assert.AreEqual(40, slot.Samples);
            Assert.AreEqual(TableCoordinate.ClipTime, slot.Coordinate);
        }

        [Test]
        public void WithoutABinding_TheReferenceNeutralsContactsPlay_AsTheTableTheyMake()
        {
            FootContacts reference = Contacts(15);
            FootContactSource source = FootContactChoice.Choose(null, reference, anyPlaysByPhase: true, looped: true, out float[]? table, out StyleSlot slot);
            Assert.AreEqual(FootContactSource.ReferenceNeutral, source);
            float[] expected = ContactTable.FromContacts(reference, FootContactChoice.BlendSeconds, true, out StyleSlot expectedSlot);
            CollectionAssert.AreEqual(expected, table);
            Assert.AreEqual(expectedSlot.Samples, slot.Samples);
            Assert.AreEqual(1, slot.Periodic, "a looped clip's table wraps");
        }

        [Test]
        public void NoContactsButAGait_AssumesStanceFromThePhase()
        {
            FootContactSource source = FootContactChoice.Choose(null, null, anyPlaysByPhase: true, looped: true, out float[]? table, out StyleSlot slot);
            Assert.AreEqual(FootContactSource.AssumedFromGaitPhase, source);
            Assert.AreEqual(TableCoordinate.GaitPhase, slot.Coordinate);
            // Phase 0 is the left foot's mid-swing: the right foot stands, the left does not.
            var buffer = new ArrayBuffer<float>(table!);
            Assert.AreEqual(0, TableSampling.Sample(slot, buffer, ContactTable.Channels, LegRig.LeftIndex, 0.0), 1e-6);
            Assert.AreEqual(1, TableSampling.Sample(slot, buffer, ContactTable.Channels, LegRig.RightIndex, 0.0), 1e-6);
        }

        [Test]
        public void NoContactsAndNoGait_PlantsNothing()
        {
            FootContactSource source = FootContactChoice.Choose(null, null, anyPlaysByPhase: false, looped: false, out float[]? table, out StyleSlot slot);
            Assert.AreEqual(FootContactSource.None, source);
            Assert.IsNull(table);
            Assert.AreEqual(0, slot.Samples);
            Assert.AreEqual(LegSource.None, FootPlantRig.Choose(true, true, source != FootContactSource.None, out _), "and so no legs are planted");
        }

        [Test]
        public void TheReferenceSet_IsTheFirstExtractedAgainstThisClip_ThatKeptItsContacts()
        {
            var sets = new (string?, bool, double)[]
            {
                ("walk_normal_002", true, 60), // another neutral: its stances fall at other times
                ("walk_normal_001", false, 60), // this clip, but no contacts kept
                (null, true, 60),
                ("walk_normal_001", true, 60),
                ("walk_normal_001", true, 30),
            };
            Assert.AreEqual(3, FootContactChoice.ReferenceSet(sets, "walk_normal_001"));
            Assert.AreEqual(0, FootContactChoice.ReferenceSet(sets, "walk_normal_002"));
            Assert.AreEqual(-1, FootContactChoice.ReferenceSet(sets, "walk_normal_003"));
            Assert.AreEqual(-1, FootContactChoice.ReferenceSet(sets, null), "no clip: no set's neutral is it");
        }
    }
}

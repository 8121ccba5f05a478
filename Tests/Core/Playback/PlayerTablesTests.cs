#nullable enable
using System;
using System.IO;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>
    /// How a player lays out its bound sets (what <c>StyleJobBinder</c> used to decide itself): the timeline path for one
    /// set that does not play by phase, each set's tables for the clip's channels, and the rig's frame of a BVH set.
    /// </summary>
    public class PlayerTablesTests
    {
        const int Dofs = 3;
        static readonly int[] Identity = { 0, 1, 2 };

        [Test]
        public void OneSetWithoutACycleForm_PlaysTheTimeline_TwoOrACycleFormDoNot()
        {
            SecondaryFeatureSet timeline = PlaybackTestData.Timeline(Dofs, 31, 1.5), cyclic = PlaybackTestData.Cyclic(Dofs, 1, 2, 1.1);
            Assert.IsTrue(PlayerTables.PlaysTimeline(1, timeline));
            Assert.IsFalse(PlayerTables.PlaysTimeline(2, timeline), "several timeline sets keep clip-time tables");
            Assert.IsFalse(PlayerTables.PlaysTimeline(1, cyclic));
        }

        [Test]
        public void OnTheTimelinePath_TheTableIsTheStylesOwnOpenTimeline_NotTheAlignment()
        {
            // posture_d(frame) = d + frame / 30 over 31 frames; an alignment that would slow the second half if it were used.
            SecondaryFeatureSet set = PlaybackTestData.Timeline(Dofs, 31, 1.5);
            double[] alignment = new double[31];
            for (int y = 0; y < alignment.Length; y++) alignment[y] = y <= 15 ? y : 15 + (y - 15) / 2.0;
            PlayerSetTables t = PlayerTables.Of(set, timeline: true, Identity, Dofs, looped: true, alignment, TravelDirection.Forward);
            Assert.IsFalse(t.Full.Periodic, "the model's progress reads an open timeline even on a looped clip");
            Assert.IsFalse(t.PlaysByPhase);
            Assert.IsNull(t.Residual, "a timeline table holds the whole movement");
            Assert.IsNull(t.DirectionNote);
            StyleTable expected = StyleTable.FromTimeline(set.Timeline.Posture, set.Timeline.Movement, Identity, Dofs, false, null);
            CollectionAssert.AreEqual(expected.Values, t.Full.Values);
            // Frame 20 of 31 holds 20 / 30 on DOF 0 (sample-major, 3 channels).
            Assert.AreEqual(20 / 30.0, t.Full.Values[20 * Dofs], 1e-6);
        }

        [Test]
        public void OffTheTimelinePath_ATimelineSetPlaysOnClipTime_ThroughTheMeasuredAlignment()
        {
            SecondaryFeatureSet set = PlaybackTestData.Timeline(Dofs, 31, 1.5);
            double[] alignment = new double[31];
            for (int y = 0; y < alignment.Length; y++) alignment[y] = y <= 15 ? y : 15 + (y - 15) / 2.0; // clip frames 0..22.5
            PlayerSetTables t = PlayerTables.Of(set, timeline: false, Identity, Dofs, looped: false, alignment, TravelDirection.Forward);
            StyleTable expected = StyleTable.Tabulate(set, Identity, Dofs, false, PlayerModel.StyleFramesOfClipFrames(alignment));
            CollectionAssert.AreEqual(expected.Values, t.Full.Values);
            Assert.AreEqual(TableCoordinate.ClipTime, t.Full.Coordinate);
            Assert.AreEqual(23, t.Full.Samples, "one sample per clip frame 0..round(22.5) (the alignment's last), not the set's 31 frames");
        }

        [Test]
        public void ACycleForm_LoopsWithTheClip_BringsItsResidual_AndTheDirectionRulesNote()
        {
            SecondaryFeatureSet set = PlaybackTestData.Cyclic(Dofs, 1, 2, 1.1);
            var values = new double[121][];
            for (int f = 0; f < values.Length; f++) values[f] = new[] { Math.Sin(f / 10.0) };
            set.Residual = new MovementResidual { Dofs = new[] { 1 }, Values = values };
            PlayerSetTables forward = PlayerTables.Of(set, false, Identity, Dofs, true, null, TravelDirection.Forward);
            Assert.IsTrue(forward.PlaysByPhase);
            Assert.IsNotNull(forward.Residual);
            Assert.IsNull(forward.DirectionNote, "forward on forward transfers everything");
            PlayerSetTables backward = PlayerTables.Of(set, false, Identity, Dofs, true, null, TravelDirection.Backward);
            Assert.AreEqual(DirectionRule.Note(set.Source.Travel, TravelDirection.Backward), backward.DirectionNote);
            Assert.IsNotNull(backward.DirectionNote);
            // The set's own travel keys the residual, as the full table it plays beside (the follower fades it with that table).
            CollectionAssert.AreEqual(ResidualTable.Tabulate(set, Identity, 1, set.Source.Travel)!.Values, backward.Residual!.Values);
        }

        [Test]
        public void ABvhSet_IsMirroredOnceForAGenericRig_AndLeftAsItIsForAHumanoid()
        {
            SecondaryFeatureSet set = SfSetJson.ReadFile(Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly.sfset"));
            Assert.IsTrue(FrameMirror.IsBvhFrame(set), "the shipped set was extracted from BVH");
            Assert.AreSame(set, PlayerTables.InRigFrame(set, humanoid: true));
            SecondaryFeatureSet generic = PlayerTables.InRigFrame(set, humanoid: false);
            Assert.IsFalse(FrameMirror.IsBvhFrame(generic));
            Assert.AreSame(generic, PlayerTables.InRigFrame(generic, humanoid: false), "converted once, not again");
        }
    }
}

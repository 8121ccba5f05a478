using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>The one rule for whether a set applies by gait phase (player table, editor binding, translation).</summary>
    public class PlaysByPhaseTests
    {
        static SecondaryFeatureSet Set(bool cycle, AlignmentMode alignment) => new SecondaryFeatureSet
        {
            Cycle = cycle ? new CycleForm { Movement = new[] { new[] { 0.0 } }, Posture = new[] { new[] { 0.0 } } } : null,
            Settings = { Alignment = alignment },
        };

        [Test]
        public void ACycleFormPlaysByPhase_UnlessTheSetWasExtractedByCotw()
        {
            Assert.IsTrue(StyleTable.PlaysByPhase(Set(true, AlignmentMode.Phase)));
            Assert.IsFalse(StyleTable.PlaysByPhase(Set(true, AlignmentMode.Cotw)), "extracted by CoTW: it keeps its timeline");
            Assert.IsFalse(StyleTable.PlaysByPhase(Set(false, AlignmentMode.Phase)), "no cycle form: nothing to play by phase");
            var empty = Set(true, AlignmentMode.Phase);
            empty.Cycle!.Movement = new double[0][];
            Assert.IsFalse(StyleTable.PlaysByPhase(empty), "a cycle form of no samples");
        }
    }
}

#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Alignment
{
    public class NeutralSelectionTests
    {
        const int Dofs = 5;
        static readonly string[] Names = { "Hips.height", "LeftUpLeg.rx", "RightUpLeg.rx", "Spine.ry", "Head.rz" };

        static DofMatrix Matrix(double[][] signals, double rate = 60, string[]? names = null) =>
            new DofMatrix(names ?? Names, new[] { 1.0, 2, 2, 1, 0.5 }, rate, signals);

        [Test]
        public void PicksTheTimeWarpedCopyOfTheInputOverOtherMotions()
        {
            // The input is motion 1 slowed by 10 % with a wobble; neutral 2 is motion 1 itself, the others differ.
            DofMatrix input = Matrix(SyntheticMotion.Signals(Dofs, 480, 60, r => r * 0.9 + 4 * Math.Sin(r / 40.0), 1));
            var neutrals = new List<DofMatrix>
            {
                Matrix(SyntheticMotion.Signals(Dofs, 430, 60, 2)),
                Matrix(SyntheticMotion.Signals(Dofs, 460, 60, 3)),
                Matrix(SyntheticMotion.Signals(Dofs, 432, 60, 1)),
                Matrix(SyntheticMotion.Signals(Dofs, 500, 60, 4)),
            };
            NeutralSelectionResult result = NeutralSelection.Select(input, neutrals, null);
            TestContext.WriteLine("scores: " + string.Join(", ", result.Scores));
            Assert.AreEqual(2, result.BestIndex);
            Assert.AreEqual(4, result.Scores.Count);
            Assert.That(result.Scores[2], Is.GreaterThan(0.99));
            for (int i = 0; i < 4; i++)
                if (i != 2) Assert.That(result.Scores[i], Is.LessThan(result.Scores[2] - 0.1), $"neutral {i}");
            Assert.AreSame(result.Alignments[2], result.Best);
            Assert.AreEqual(input.FrameCount, result.Best.Warped[0].Length);
        }

        [Test]
        public void TiesGoToTheLowestIndex()
        {
            DofMatrix input = Matrix(SyntheticMotion.Signals(Dofs, 300, 60, 7));
            DofMatrix neutral = Matrix(SyntheticMotion.Signals(Dofs, 280, 60, 8));
            var result = NeutralSelection.Select(input, new[] { neutral, neutral, neutral }, new CotwOptions { SegmentLengthFrames = 30, SlackFrames = 4 });
            Assert.AreEqual(0, result.BestIndex);
            Assert.AreEqual(result.Scores[0], result.Scores[2], 0);
        }

        [Test]
        public void MismatchedDofNamesOrRatesThrowNamingTheMismatch()
        {
            DofMatrix input = Matrix(SyntheticMotion.Signals(Dofs, 200, 60, 1));
            var renamed = (string[])Names.Clone();
            renamed[3] = "Spine.rx";
            var wrongName = Matrix(SyntheticMotion.Signals(Dofs, 200, 60, 1), names: renamed);
            var e = Assert.Throws<ArgumentException>(() => NeutralSelection.Select(input, new[] { input, wrongName }, null));
            StringAssert.Contains("Spine.rx", e!.Message);
            StringAssert.Contains("Neutral 1", e.Message);

            var wrongRate = Matrix(SyntheticMotion.Signals(Dofs, 200, 30, 1), rate: 30);
            e = Assert.Throws<ArgumentException>(() => NeutralSelection.Select(input, new[] { wrongRate }, null));
            StringAssert.Contains("30 Hz", e!.Message);

            var fewer = new DofMatrix(new[] { "Hips.height" }, new[] { 1.0 }, 60, new[] { new double[200] });
            Assert.Throws<ArgumentException>(() => NeutralSelection.Select(input, new[] { fewer }, null));
            Assert.Throws<ArgumentException>(() => NeutralSelection.Select(input, new DofMatrix[0], null));
        }

        static (DofMatrix input, List<DofMatrix> neutrals) Library()
        {
            // The input is motion 1 slowed by 10 % with a wobble; neutral 2 is motion 1 itself, the others differ.
            DofMatrix input = Matrix(SyntheticMotion.Signals(Dofs, 480, 60, r => r * 0.9 + 4 * Math.Sin(r / 40.0), 1));
            var neutrals = new List<DofMatrix>
            {
                Matrix(SyntheticMotion.Signals(Dofs, 430, 60, 2)),
                Matrix(SyntheticMotion.Signals(Dofs, 460, 60, 3)),
                Matrix(SyntheticMotion.Signals(Dofs, 432, 60, 1)),
            };
            return (input, neutrals);
        }

        [Test]
        public void Screened_ScoresCandidatesWithTheFixedConfiguration_AndTheWinnerWithTheGrid()
        {
            var (input, neutrals) = Library();
            var grid = new CotwOptions();
            NeutralSelectionResult result = NeutralSelection.Select(input, neutrals, grid, NeutralSearch.Screened);
            Assert.IsTrue(result.Screened);
            Assert.AreEqual(2, result.BestIndex);
            CotwOptions screening = NeutralSelection.ScreeningOptions(60, grid);
            Assert.AreEqual(40, screening.SegmentLengthFrames, "20 frames at 30 Hz");
            Assert.AreEqual(6, screening.SlackFrames, "3 frames at 30 Hz");
            for (int i = 0; i < neutrals.Count; i++)
            {
                double fixedScore = Cotw.Align(input.Signals, neutrals[i].Signals, input.Weights, 60, screening).Score;
                if (i == result.BestIndex)
                {
                    double gridScore = Cotw.Align(input.Signals, neutrals[i].Signals, input.Weights, 60, grid).Score;
                    Assert.AreEqual(Math.Max(fixedScore, gridScore), result.Scores[i], 0, "the winner keeps the better of its two alignments");
                    Assert.That(gridScore, Is.GreaterThan(fixedScore), "the grid finds a better alignment than the screening one here");
                }
                else Assert.AreEqual(fixedScore, result.Scores[i], 0, $"candidate {i} is scored with the screening configuration");
            }
            NeutralSelectionResult exhaustive = NeutralSelection.Select(input, neutrals, grid, NeutralSearch.Exhaustive);
            Assert.IsFalse(exhaustive.Screened);
            Assert.AreEqual(2, exhaustive.BestIndex, "the exhaustive search picks the same, clear winner");
        }

        [Test]
        public void Screened_SearchesTheGridForACandidateTheFixedConfigurationDoesNotFit()
        {
            // 15 frames (0.25 s) cut into the screening's two segments of 7 frames: shorter than slack 6 + 4.
            DofMatrix input = Matrix(SyntheticMotion.Signals(Dofs, 120, 60, 5));
            var shortNeutral = Matrix(SyntheticMotion.Signals(Dofs, 15, 60, 5));
            var other = Matrix(SyntheticMotion.Signals(Dofs, 110, 60, 6));
            NeutralSelectionResult result = NeutralSelection.Select(input, new[] { other, shortNeutral }, new CotwOptions(), NeutralSearch.Screened);
            double grid = Cotw.Align(input.Signals, shortNeutral.Signals, input.Weights, 60, new CotwOptions()).Score;
            Assert.AreEqual(grid, result.Scores[1], 0);
            Assert.Throws<ArgumentException>(() => Cotw.Align(input.Signals, shortNeutral.Signals, input.Weights, 60, NeutralSelection.ScreeningOptions(60, new CotwOptions())),
                "the screening configuration really is infeasible here");
        }

        [Test]
        public void Screened_DoesNotScreenWithoutAChoice()
        {
            var (input, neutrals) = Library();
            Assert.IsFalse(NeutralSelection.Select(input, neutrals.GetRange(0, 1), new CotwOptions(), NeutralSearch.Screened).Screened, "one neutral");
            var fixedConfiguration = new CotwOptions { SegmentLengthFrames = 30, SlackFrames = 4 };
            NeutralSelectionResult result = NeutralSelection.Select(input, neutrals, fixedConfiguration, NeutralSearch.Screened);
            Assert.IsFalse(result.Screened, "nothing left to search");
            Assert.AreEqual(30, result.Best.SegmentLengthFrames);
        }
    }
}

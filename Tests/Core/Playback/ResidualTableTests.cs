#nullable enable
using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Playback
{
    /// <summary>
    /// The movement residual played on the output's own time (<see cref="ResidualTable"/>, <see cref="StyleBlend.AddResidual"/>):
    /// a residual of known values, read back at its frames, tiled over a long output without a jump, scaled by weight
    /// and intensity, and exactly nothing at weight 0.
    /// </summary>
    public class ResidualTableTests
    {
        const int Dofs = 3, Frames = 121; // 2 s at 60 Hz
        const double Rate = 60, Hz = 7, Amplitude = 2.5;

        // A cyclic set whose residual is an exact 7 Hz sine on DOF 1 and a ramp on DOF 2 (DOF 0 not kept).
        static SecondaryFeatureSet Set()
        {
            SecondaryFeatureSet set = PlaybackTestData.Cyclic(Dofs, 1, 2, 1.1);
            var values = new double[Frames][];
            for (int f = 0; f < Frames; f++) values[f] = new[] { Amplitude * Math.Sin(2 * Math.PI * Hz * f / Rate), f / 100.0 };
            set.Residual = new MovementResidual { Dofs = new[] { 1, 2 }, Values = values };
            return set;
        }

        static readonly int[] Identity = { 0, 1, 2 };

        static StyleMixer Mixer(SecondaryFeatureSet set, int[] map) =>
            new StyleMixer(new[] { StyleTable.Tabulate(set, map, Dofs, true) }, new[] { ResidualTable.Tabulate(set, map) });

        // The residual alone: the mix minus the same mix with no residual.
        static float[] Residual(StyleMixer mixer, StyleMixer plain, double seconds, float weight, float intensity)
        {
            var a = new float[Dofs];
            var b = new float[Dofs];
            mixer.Evaluate(0.3, 0, seconds, new[] { weight }, intensity, a);
            plain.Evaluate(0.3, 0, seconds, new[] { weight }, intensity, b);
            for (int c = 0; c < Dofs; c++) a[c] -= b[c];
            return a;
        }

        [Test]
        public void AtItsFrames_TheResidualIsReadBack_ScaledByWeightAndIntensity()
        {
            SecondaryFeatureSet set = Set();
            StyleMixer mixer = Mixer(set, Identity), plain = new StyleMixer(new[] { StyleTable.Tabulate(set, Identity, Dofs, true) });
            // Interior frames (the seam blend touches 10 % at each end).
            for (int f = 20; f <= 100; f += 7)
            {
                float[] r = Residual(mixer, plain, f / Rate, 0.5f, 2f);
                Assert.AreEqual(0f, r[0], 0f, "DOF 0 has no residual");
                // Float tables: 1e-5 of a few degrees.
                Assert.AreEqual(set.Residual!.Values[f][0], r[1], 1e-5, $"DOF 1 at frame {f}");
                Assert.AreEqual(set.Residual.Values[f][1], r[2], 1e-5, $"DOF 2 at frame {f}");
            }
        }

        [Test]
        public void WeightZero_AddsExactlyNothing()
        {
            SecondaryFeatureSet set = Set();
            var output = new float[Dofs];
            Mixer(set, Identity).Evaluate(0.3, 0, 0.77, new[] { 0f }, 1f, output);
            CollectionAssert.AreEqual(new float[Dofs], output);
            Mixer(set, Identity).Evaluate(0.3, 0, 0.77, new[] { 1f }, 0f, output);
            CollectionAssert.AreEqual(new float[Dofs], output);
        }

        [Test]
        public void OverALongOutput_ItTilesWithoutAJump()
        {
            SecondaryFeatureSet set = Set();
            StyleMixer mixer = Mixer(set, Identity), plain = new StyleMixer(new[] { StyleTable.Tabulate(set, Identity, Dofs, true) });
            double period = (Frames - 1) / Rate;
            // One period later: the same values (three periods on, as a long output would be).
            for (double t = 0.1; t < period; t += 0.37)
                Assert.AreEqual(Residual(mixer, plain, t, 1, 1)[2], Residual(mixer, plain, t + 3 * period, 1, 1)[2], 1e-4, $"t = {t}");
            // Across the seam the ramp (0 -> 1.2) meets itself: no step larger than a few interior steps.
            double worst = 0;
            float[] previous = Residual(mixer, plain, 3 * period - 0.5, 1, 1);
            for (double t = 3 * period - 0.5 + 1 / Rate; t < 3 * period + 0.5; t += 1 / Rate)
            {
                float[] now = Residual(mixer, plain, t, 1, 1);
                worst = Math.Max(worst, Math.Abs(now[2] - previous[2]));
                previous = now;
            }
            double interior = 1 / 100.0; // the ramp's own step per frame
            TestContext.WriteLine($"largest step of the ramp across the seam: {worst:F4} (interior {interior:F4})");
            // The 1.2 mismatch spread by smoothstep over 12 samples a side: at most 1.5 x 1.2 / 24 + 0.01 per frame.
            Assert.Less(worst, 0.09, "per-frame step across the seam");
        }

        [Test]
        public void OppositeTravel_TabulatesNoResidual_AsTheDirectionRuleTransfersPostureOnly()
        {
            // A forward-walk style on a backward target: DirectionRule keeps only posture, so the movement residual (a
            // movement feature) must not play either; a strafing target keeps the full transfer, residual included.
            SecondaryFeatureSet set = Set();
            Assert.AreEqual(MotionStyle.Core.Kinematics.TravelDirection.Forward, set.Source.Travel);
            Assert.IsNull(ResidualTable.Tabulate(set, Identity, 1, MotionStyle.Core.Kinematics.TravelDirection.Backward));
            Assert.IsNotNull(ResidualTable.Tabulate(set, Identity, 1, MotionStyle.Core.Kinematics.TravelDirection.Left));
            Assert.IsNotNull(ResidualTable.Tabulate(set, Identity, 1, MotionStyle.Core.Kinematics.TravelDirection.Forward));
        }

        [Test]
        public void DroppedDofs_AreNotTabulated_AndASetWithoutAResidualTabulatesNothing()
        {
            SecondaryFeatureSet set = Set();
            ResidualTable? table = ResidualTable.Tabulate(set, new[] { 0, -1, 1 });
            Assert.IsNotNull(table);
            CollectionAssert.AreEqual(new[] { 1 }, table!.Channels, "DOF 2 drives channel 1; DOF 1 is dropped");
            Assert.IsNull(ResidualTable.Tabulate(set, new[] { 0, -1, -1 }), "no kept DOF is bound");
            set.Residual = null;
            Assert.IsNull(ResidualTable.Tabulate(set, Identity));
        }

        [Test]
        public void MirroredForAUnityRig_TheResidualTakesEachDofsSign()
        {
            SecondaryFeatureSet set = Set();
            set.Dofs[1] = new DofFeature("Joint1.ry", 1, 4); // changes sign under the X mirror
            set.Dofs[2] = new DofFeature("Joint2.rx", 1, 4); // does not
            SecondaryFeatureSet mirrored = FrameMirror.BvhToUnity(set);
            for (int f = 0; f < Frames; f += 10)
            {
                Assert.AreEqual(-set.Residual!.Values[f][0], mirrored.Residual!.Values[f][0], 0.0, $"ry at frame {f}");
                Assert.AreEqual(set.Residual.Values[f][1], mirrored.Residual.Values[f][1], 0.0, $"rx at frame {f}");
            }
        }

        [Test]
        public void Sampling_DoesNotAllocate()
        {
            StyleMixer mixer = Mixer(Set(), Identity);
            var weights = new[] { 1f };
            var output = new float[Dofs];
            long allocated = SteadyStateAllocation.OfBatch(() =>
            {
                for (int i = 0; i < 1000; i++) mixer.Evaluate(i * 0.01, 0, i / 60.0, weights, 1f, output);
            });
            Assert.AreEqual(0, allocated, "bytes allocated by 1000 frames");
        }
    }
}

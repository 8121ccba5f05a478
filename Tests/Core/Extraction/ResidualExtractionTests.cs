#nullable enable
using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// What the movement residual keeps (<see cref="ResidualExtraction"/>): the part above the cut-off on the DOFs that do
    /// not carry the feet, and nothing the cycle form already explains.
    /// </summary>
    public class ResidualExtractionTests
    {
        const double Rate = 60, GaitHz = 0.9;
        const int Frames = 600; // 10 s

        [TestCase("LowerArm_L.rx", true)]
        [TestCase("Hips/Spine/Chest/UpperArm_R.rz", true)]
        [TestCase("Head.ry", true)]
        [TestCase("Left Forearm Stretch", true)]
        [TestCase("Hips.rx", false)]
        [TestCase("mixamorig:Hips.ry", false)]
        [TestCase("Hips.height", false)]
        [TestCase("RootT.y", false)]
        [TestCase("UpperLeg_L.rx", false)]
        [TestCase("Hips/LeftUpLeg/LeftLeg.rx", false)]
        [TestCase("Toes_R.ry", false)]
        [TestCase("Left Foot Up-Down", false)]
        public void WhatCarriesTheFeet_StaysWithTheCycleForm(string dof, bool kept) =>
            Assert.AreEqual(kept, ResidualExtraction.PlaysOnOutputTime(dof), dof);

        // Movement = a gait-periodic part (what the fold holds) + a 7 Hz tremor on DOF 0; DOF 1 has no tremor.
        static (double[][] movement, double[][] cycle, double[] phase) Build(double tremor)
        {
            var phase = new double[Frames];
            var movement = new[] { new double[Frames], new double[Frames] };
            for (int f = 0; f < Frames; f++)
            {
                double t = f / Rate;
                phase[f] = GaitHz * t;
                double periodic = 3 * Math.Sin(2 * Math.PI * phase[f]) + Math.Cos(4 * Math.PI * phase[f]);
                movement[0][f] = periodic + tremor * Math.Sin(2 * Math.PI * 7 * t);
                movement[1][f] = periodic;
            }
            var columns = new[] { (double[])movement[1].Clone(), (double[])movement[1].Clone() };
            double[][] cycle = CycleFolding.Fold(columns, phase);
            return (movement, cycle, phase);
        }

        [Test]
        public void ATremor_IsKept_OnItsDofOnly_AtItsAmplitude()
        {
            var (movement, cycle, phase) = Build(tremor: 2);
            MovementResidual? r = ResidualExtraction.Extract(movement, cycle, phase, Rate, 6.5 * GaitHz, 0.1, new[] { "LowerArm_L.rx", "LowerArm_R.rx" });
            Assert.IsNotNull(r);
            CollectionAssert.AreEqual(new[] { 0 }, r!.Dofs, "DOF 1 is all cycle");
            double sum = 0;
            for (int f = 60; f < Frames - 60; f++) sum += r.Values[f][0] * r.Values[f][0];
            double amplitude = Math.Sqrt(2 * sum / (Frames - 120));
            // 7 Hz against a 5.85 Hz cut-off of a fourth-order zero-phase roll-off: 1 - 1/(1 + (7/5.85)^4) = 0.67 of it.
            TestContext.WriteLine($"tremor amplitude kept {amplitude:F3} of 2");
            Assert.AreEqual(2 * 0.67, amplitude, 0.1, "degrees");
            foreach (double[] row in r.Values) Assert.AreEqual(Math.Round(row[0], 3), row[0], 1e-12, "rounded to 1e-3");
        }

        [Test]
        public void OnTheLegs_OrWithoutATremor_NothingIsKept()
        {
            var (movement, cycle, phase) = Build(tremor: 2);
            Assert.IsNull(ResidualExtraction.Extract(movement, cycle, phase, Rate, 6.5 * GaitHz, 0.1, new[] { "Foot_L.rx", "Foot_R.rx" }));
            (movement, cycle, phase) = Build(tremor: 0);
            Assert.IsNull(ResidualExtraction.Extract(movement, cycle, phase, Rate, 6.5 * GaitHz, 0.1, new[] { "LowerArm_L.rx", "LowerArm_R.rx" }));
        }

        // One gate per unit kind. A 7 Hz tremor of amplitude A keeps an RMS of 0.67 A / sqrt 2 = 0.47 A after the high-pass:
        // 0.02 muscle units (1.2 degrees) is kept on a humanoid muscle (gate 0.1 / 60 = 0.0017 units; the one 0.1 gate of
        // before dropped it, as it dropped every muscle tremor under 6 degrees); 0.02 degrees on a rotation DOF is not
        // (under the 0.1-degree gate); 1 cm on a position DOF is kept in cm (gate 0.1) and in metres (0.01 m, gate 0.001 m).
        [TestCase("Left Forearm Stretch", 0.02, 1.0, true)]
        [TestCase("LowerArm_L.rx", 0.02, 1.0, false)]
        [TestCase("Chest.Xposition", 1.0, 1.0, true)]
        [TestCase("Chest.Xposition", 0.01, 0.01, true)]
        [TestCase("Chest.Xposition", 0.001, 0.01, false)]
        public void TheGate_IsPerUnitKind(string dof, double tremor, double rigScale, bool kept)
        {
            var (movement, cycle, phase) = Build(tremor);
            MovementResidual? r = ResidualExtraction.Extract(movement, cycle, phase, Rate, 6.5 * GaitHz, ExtractionOptions.DefaultResidualThreshold,
                new[] { dof, "LowerArm_R.rx" }, rigScale);
            Assert.AreEqual(kept, r != null, dof);
        }

        [TestCase("Spine.Zrotation", 0.1)]
        [TestCase("Hips.height", 0.1)]
        [TestCase("RootT.y", 0.1)]
        [TestCase("Left Upper Leg Front-Back", 0.1 / 60)]
        public void GateOf_GivesEachKindItsUnit(string dof, double expected) =>
            Assert.AreEqual(expected, ResidualExtraction.GateOf(dof, 0.1), 1e-15);
    }
}

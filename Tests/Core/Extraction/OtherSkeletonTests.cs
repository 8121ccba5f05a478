#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Extraction
{
    /// <summary>
    /// The shipped Bandai walks turned into a CMU-style rig (LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase under a zero-offset
    /// LHipJoint), in inches, resampled to 120 fps: the same motion, so contacts, phase, gait weights and the extracted
    /// features must agree with the original's.
    /// </summary>
    public class OtherSkeletonTests
    {
        const double CmPerInch = 2.54, CmPerDecimetre = 10, CmPerMetre = 100;
        const double HighRate = 120;
        // Contact edges are decided per frame: at 30 fps an edge can move by one frame (33 ms) when the 120 fps copy's finer
        // speed estimate crosses a threshold a sub-frame earlier or later. Two frames of 30 fps bounds it with margin.
        const double ContactEdgeToleranceSeconds = 2 / 30.0;
        // The phase's period comes from swing peaks, frame-quantised at 30 fps: within 1 %.
        const double PeriodTolerance = 0.01;
        // How far below its maximum the original's omega may sit on the 120 fps copy's J curve (J is a correlation;
        // measured 0.0075 on the shipped elderly walk, 2026-12-17).
        const double MaxJShortfall = 0.01;

        static readonly Dictionary<string, string> CmuNames = new Dictionary<string, string>
        {
            ["UpperLeg_L"] = "LeftUpLeg", ["LowerLeg_L"] = "LeftLeg", ["Foot_L"] = "LeftFoot", ["Toes_L"] = "LeftToeBase",
            ["UpperLeg_R"] = "RightUpLeg", ["LowerLeg_R"] = "RightLeg", ["Foot_R"] = "RightFoot", ["Toes_R"] = "RightToeBase",
            ["Shoulder_L"] = "LeftShoulder", ["UpperArm_L"] = "LeftArm", ["LowerArm_L"] = "LeftForeArm", ["Hand_L"] = "LeftHand",
            ["Shoulder_R"] = "RightShoulder", ["UpperArm_R"] = "RightArm", ["LowerArm_R"] = "RightForeArm", ["Hand_R"] = "RightHand",
            ["Chest"] = "Spine1",
        };

        /// <summary>The clip with CMU names, a zero-offset LHipJoint/RHipJoint (rotation channels, all 0) above each thigh, in other units.</summary>
        static MotionClip ToCmu(MotionClip clip, double cmPerUnit)
        {
            var joints = new List<Joint>();
            var source = new List<int>(); // original joint of each new joint, -1 for the inserted ones
            var newIndex = new int[clip.Skeleton.JointCount];
            for (int j = 0; j < clip.Skeleton.JointCount; j++)
            {
                Joint old = clip.Skeleton.Joints[j];
                int parent = old.Parent >= 0 ? newIndex[old.Parent] : -1;
                if (old.Name == "UpperLeg_L" || old.Name == "UpperLeg_R")
                {
                    joints.Add(new Joint(old.Name.EndsWith("_L") ? "LHipJoint" : "RHipJoint", parent, new Vec3(0, 0, 0),
                        new[] { ChannelKind.Zrotation, ChannelKind.Xrotation, ChannelKind.Yrotation }));
                    source.Add(-1);
                    parent = joints.Count - 1;
                }
                string name = CmuNames.TryGetValue(old.Name, out string? cmu) ? cmu : old.Name;
                Vec3? end = old.EndSite.HasValue ? old.EndSite.Value * (1 / cmPerUnit) : (Vec3?)null;
                joints.Add(new Joint(name, parent, old.Offset * (1 / cmPerUnit), old.Channels, end));
                source.Add(j);
                newIndex[j] = joints.Count - 1;
            }
            var skeleton = new Skeleton(joints);
            var values = new double[clip.FrameCount * skeleton.ChannelCount];
            for (int f = 0; f < clip.FrameCount; f++)
                for (int j = 0; j < joints.Count; j++)
                {
                    if (source[j] < 0) continue; // the inserted joint's rotations stay 0
                    Joint old = clip.Skeleton.Joints[source[j]];
                    for (int c = 0; c < old.Channels.Length; c++)
                    {
                        double v = clip[f, old.FirstChannel + c];
                        values[f * skeleton.ChannelCount + joints[j].FirstChannel + c] = old.Channels[c].IsRotation() ? v : v / cmPerUnit;
                    }
                }
            return new MotionClip(clip.Name + "_cmu", skeleton, clip.FrameRate, clip.FrameCount, values);
        }

        static MotionClip Shipped(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));
        static MotionClip Converted(MotionClip clip, double cmPerUnit) => ClipResampling.Resample(ToCmu(clip, cmPerUnit), HighRate);

        [TestCase(CmPerInch)]
        [TestCase(CmPerDecimetre)]
        [TestCase(CmPerMetre)] // feet never 1 unit apart in height: the phase's threshold must scale with the leg
        public void Cmu120Fps_FindsTheSameLegsContactsAndPhase(double cmPerUnit)
        {
            MotionClip original = Shipped("normal_001");
            MotionClip converted = Converted(original, cmPerUnit);
            LegRig legsA = LegDetection.Detect(original.Skeleton), legsB = LegDetection.Detect(converted.Skeleton);
            Assert.AreEqual("LeftUpLeg", converted.Skeleton.Joints[legsB.Left.Hip].Name, "the thigh, not the zero-offset LHipJoint");
            Assert.AreEqual("LeftToeBase", converted.Skeleton.Joints[legsB.Left.Toe].Name);
            Assert.AreEqual(legsA.MeanLengthCm / cmPerUnit, legsB.MeanLengthCm, 1e-9, "leg length in the clip's units");

            FootContacts a = FootContactDetector.Detect(original, legsA), b = FootContactDetector.Detect(converted, legsB);
            for (int leg = 0; leg < 2; leg++)
            {
                IReadOnlyList<ContactInterval> ia = (leg == 0 ? a.Left : a.Right).Intervals, ib = (leg == 0 ? b.Left : b.Right).Intervals;
                TestContext.WriteLine($"leg {leg}: {ia.Count} stances at 30 fps cm, {ib.Count} at 120 fps in units of {cmPerUnit} cm");
                Assert.AreEqual(ia.Count, ib.Count, $"leg {leg}: stance count");
                for (int i = 0; i < ia.Count; i++)
                {
                    Assert.AreEqual(ia[i].StartFrame / original.FrameRate, ib[i].StartFrame / HighRate, ContactEdgeToleranceSeconds, $"leg {leg} stance {i} start");
                    Assert.AreEqual(ia[i].EndFrame / original.FrameRate, ib[i].EndFrame / HighRate, ContactEdgeToleranceSeconds, $"leg {leg} stance {i} end");
                }
            }

            GaitPhase? pa = GaitAnalysis.TryPhase(original), pb = GaitAnalysis.TryPhase(converted);
            Assert.That(pa, Is.Not.Null);
            Assert.That(pb, Is.Not.Null, "a walk in other units is still a gait");
            Assert.AreEqual(pa!.PeriodSeconds, pb!.PeriodSeconds, PeriodTolerance * pa.PeriodSeconds);
        }

        [Test]
        public void CmuNames_GetThePapersGaitWeights()
        {
            // Thighs and shoulders 2, hands and feet 1, toes and fingers 0, others 1.
            Assert.AreEqual(2, GaitWeights.ForJoint("LeftUpLeg"));
            Assert.AreEqual(1, GaitWeights.ForJoint("LeftLeg"));
            Assert.AreEqual(1, GaitWeights.ForJoint("LeftFoot"));
            Assert.AreEqual(0, GaitWeights.ForJoint("LeftToeBase"));
            Assert.AreEqual(2, GaitWeights.ForJoint("LeftArm"));
            Assert.AreEqual(1, GaitWeights.ForJoint("LeftForeArm"));
            Assert.AreEqual(0, GaitWeights.ForJoint("LeftHandIndex1"));
            Assert.AreEqual(0, GaitWeights.ForJoint("LThumb"));
            Assert.AreEqual(1, GaitWeights.ForJoint("Hips"));
            Assert.AreEqual(2, GaitWeights.ForJoint("LeftHip"), "Biovision's thigh");
            Assert.AreEqual(2, GaitWeights.ForJoint("LeftCollar"), "Biovision's clavicle: a shoulder");
            foreach (Joint joint in Shipped("normal_001").Skeleton.Joints)
            {
                string cmu = CmuNames.TryGetValue(joint.Name, out string? n) ? n : joint.Name;
                Assert.AreEqual(GaitWeights.ForJoint(joint.Name), GaitWeights.ForJoint(cmu), $"{joint.Name} and {cmu} weigh the same");
            }
        }

        /// <summary>Original DOF name of a converted DOF ("LeftUpLeg.rx" is "UpperLeg_L.rx"), or null for the inserted joints.</summary>
        static string? OriginalDof(string name)
        {
            if (name.StartsWith("LHipJoint", StringComparison.Ordinal) || name.StartsWith("RHipJoint", StringComparison.Ordinal)) return null;
            foreach (var kv in CmuNames)
                if (name.StartsWith(kv.Value + ".", StringComparison.Ordinal)) return kv.Key + name.Substring(kv.Value.Length);
            return name;
        }

        static (SecondaryFeatureSet original, SecondaryFeatureSet converted) Extract(Func<MotionClip, MotionClip> convert)
        {
            MotionClip style = Shipped("elderly_001"), neutral = Shipped("normal_001");
            return (FeatureExtractor.Extract(style, new[] { neutral }).Set, FeatureExtractor.Extract(convert(style), new[] { convert(neutral) }).Set);
        }

        [TestCase(CmPerInch)]
        [TestCase(CmPerDecimetre)]
        public void Cmu_ExtractsTheSameFeatures_Exactly(double cmPerUnit)
        {
            // Same rate: only names, a constant extra joint and units differ. Rotations are untouched and correlation is
            // blind to scale, so every omega is the same; a rotation's posture is the same to rounding; Eq. 14 and the
            // cycle ratio do not depend on units.
            var (a, b) = Extract(c => ToCmu(c, cmPerUnit));
            Assert.AreEqual(a.Temporal.Ratio, b.Temporal.Ratio, 1e-12);
            Assert.AreEqual(a.Temporal.SpeedRatio!.Value, b.Temporal.SpeedRatio!.Value, 1e-9, "a ratio of speeds: units cancel");
            var index = new Dictionary<string, int>();
            for (int d = 0; d < a.DofCount; d++) index[a.Dofs[d].Name] = d;
            int compared = 0;
            for (int d = 0; d < b.DofCount; d++)
            {
                string? name = OriginalDof(b.Dofs[d].Name);
                Assert.That(name, Is.Not.Null, $"{b.Dofs[d].Name}: the zero-offset, unrotated LHipJoint is a zero column, left out");
                int k = index[name!];
                compared++;
                Assert.AreEqual(a.Dofs[k].Weight, b.Dofs[d].Weight, 0.0, $"{name}: gait weight");
                Assert.AreEqual(a.Dofs[k].Omega, b.Dofs[d].Omega, 1e-12, $"{name}: omega");
                if (name!.EndsWith("height", StringComparison.Ordinal)) continue; // a length: scaled by the units
                Assert.AreEqual(a.Timeline.PostureAverage[k], b.Timeline.PostureAverage[d], 1e-6, $"{name}: posture (degrees)");
            }
            Assert.AreEqual(a.DofCount, compared);
        }

        [Test]
        public void CmuInches120Fps_ExtractsTheSameFeatures_WithinResampling()
        {
            // At 120 fps the clip reaches the 60 Hz analysis through another cubic resampling (30 -> 120 -> 60 instead of
            // 30 -> 60), so J curves move by rounding-sized amounts. Where a curve is flat near its top (its asymptote,
            // Fig. 2) the argmax can jump; what must hold is that the original omega is still (near) optimal.
            var (a, b) = Extract(c => Converted(c, CmPerInch));
            TestContext.WriteLine($"temporal {a.Temporal.Ratio:F4} vs {b.Temporal.Ratio:F4}, speed ratio {a.Temporal.SpeedRatio:F4} vs {b.Temporal.SpeedRatio:F4}");
            Assert.AreEqual(a.Temporal.Ratio, b.Temporal.Ratio, 0.01 * a.Temporal.Ratio, "cycle ratio from frame-quantised peaks: 1 %");
            Assert.AreEqual(a.Temporal.SpeedRatio!.Value, b.Temporal.SpeedRatio!.Value, 0.01 * a.Temporal.SpeedRatio.Value);
            OmegaCurves curvesA = a.Omega!, curvesB = b.Omega!;
            Assert.That(curvesB.OmegaHz, Is.EqualTo(curvesA.OmegaHz).Within(1e-9), "the same omega grid (same analysis length)");
            var index = new Dictionary<string, int>();
            for (int d = 0; d < a.DofCount; d++) index[a.Dofs[d].Name] = d;
            double worst = 0;
            for (int d = 0; d < b.DofCount; d++)
            {
                int k = index[OriginalDof(b.Dofs[d].Name)!];
                int gridA = Array.IndexOf(curvesA.OmegaHz, a.Dofs[k].Omega), gridB = Array.IndexOf(curvesB.OmegaHz, b.Dofs[d].Omega);
                double shortfall = curvesB.J[d][gridB] - curvesB.J[d][gridA];
                worst = Math.Max(worst, shortfall);
            }
            TestContext.WriteLine($"largest J shortfall of the original omega on the 120 fps copy: {worst:F5}");
            Assert.That(worst, Is.LessThan(MaxJShortfall));
        }
    }
}

using System;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Serialization;
using NUnit.Framework;
using UnityEngine;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>EditMode tests of the <see cref="StyleFeatureSet"/> asset: exact round trips with Core and JSON, and validation.</summary>
    public class StyleFeatureSetTests
    {
        StyleFeatureSet m_Asset;

        [TearDown]
        public void TearDown()
        {
            if (m_Asset != null) Object.DestroyImmediate(m_Asset);
        }

        // Every field populated, with values that do not survive a float or a short decimal (0.1 + 0.2, 1e-300, pi).
        static SecondaryFeatureSet FullSet()
        {
            const int dofs = 3, frames = 4, samples = 4;
            double[][] Matrix(int rows, int columns, double seed)
            {
                var m = new double[rows][];
                for (int r = 0; r < rows; r++)
                {
                    m[r] = new double[columns];
                    for (int c = 0; c < columns; c++) m[r][c] = seed * (r + 1) + Math.PI * c + 0.1 + 0.2;
                }
                return m;
            }
            return new SecondaryFeatureSet
            {
                Source = { FrameRate = 60, FrameCount = frames, StyleClip = "sad_walk", NeutralClips = new[] { "neutral_walk", "other" } },
                Temporal =
                {
                    Ratio = 1.0 / 3.0,
                    LengthRatio = 1.2345678901234567,
                    CycleRatio = 0.987654321,
                    RatioSource = TemporalRatio.Cycle,
                    SpeedRatio = 0.6640916011006784,
                },
                Dofs = new[]
                {
                    new DofFeature("Hips.rx", 2, 0.5),
                    new DofFeature("Hips/Spine.ry", 1, 15),
                    new DofFeature("Left Upper Leg Front-Back", 0, 4.25),
                },
                Timeline =
                {
                    Movement = Matrix(frames, dofs, 1e-300),
                    Posture = Matrix(frames, dofs, -7.5),
                    PostureAverage = new[] { 0.1, -0.2, 1e10 },
                },
                Neutral =
                {
                    Name = "neutral_walk",
                    Similarity = new[] { new NeutralScore("neutral_walk", 0.93), new NeutralScore("other", -0.1) },
                    WarpPath = new[] { 0.0, 1.25, 2.5, 3.0 },
                    FrameCount = 5,
                    Signals = Matrix(5, dofs, 2.0 / 3.0),
                },
                Skeleton = new SkeletonDescription
                {
                    Joints = new[] { "Hips", "Spine" },
                    Parents = new[] { -1, 0 },
                    Channels = new[] { new[] { "Xposition", "Yposition", "Zposition", "Zrotation" }, new[] { "Zrotation" } },
                    Offsets = new[] { new[] { 0.0, 90.0, 0.0 }, new[] { 0.0, 10.5, -0.25 } },
                    RotationMode = RotationMode.LogMap,
                    MotionRoot = "Hips",
                    Reference = new[] { new[] { 1.0, 0.0, 0.0, 0.0 }, new[] { 0.9238795325112867, 0.3826834323650898, 0.0, 0.0 } },
                },
                Cycle = new CycleForm
                {
                    Movement = Matrix(samples, dofs, 0.01),
                    Posture = Matrix(samples, dofs, 0.02),
                    StylePeriodSeconds = 1.1,
                    NeutralPeriodSeconds = 0.9,
                    Cycles = 3.5,
                },
                Omega = new OmegaCurves(new[] { 0.5, 0.75 }, Matrix(dofs, 2, 0.3), new[] { 0.4, 0.6 }),
                Settings = { OmegaMode = OmegaMode.Sequence, CueFit = CueFit.Interpolating, CotwSegmentFrames = 30, CotwSlackFrames = 3, PostureSmoothing = 0.02, Alignment = AlignmentMode.Phase },
            };
        }

        [Test]
        public void CoreToAssetToCore_IsExact()
        {
            SecondaryFeatureSet original = FullSet();
            m_Asset = StyleFeatureSet.Create(original);
            Assert.That(m_Asset.IsValid(out string message), Is.True, message);
            Assert.AreEqual(SfSetWriter.Write(original), SfSetWriter.Write(m_Asset.ToFeatureSet()));
        }

        [Test]
        public void TravelDirection_RoundTrips()
        {
            SecondaryFeatureSet original = FullSet();
            original.Source.Travel = TravelDirection.Backward;
            m_Asset = StyleFeatureSet.Create(original);
            Assert.AreEqual(TravelDirection.Backward, m_Asset.ToFeatureSet().Source.Travel);
            Assert.AreEqual(SfSetWriter.Write(original), SfSetWriter.Write(m_Asset.ToFeatureSet()));
        }

        [Test]
        public void JsonToAssetToJson_IsExact()
        {
            string json = SfSetWriter.Write(FullSet());
            m_Asset = StyleFeatureSet.FromJson(json, "full.sfset.json");
            Assert.AreEqual(json, SfSetWriter.Write(m_Asset.ToFeatureSet()));
            Assert.AreEqual(3, m_Asset.DofCount);
            Assert.AreEqual(1.0 / 3.0, m_Asset.Temporal, 0.0);
            Assert.That(m_Asset.IsCyclic, Is.True);
        }

        [Test]
        public void SetWithoutOptionalParts_RoundTrips()
        {
            SecondaryFeatureSet original = FullSet();
            original.Cycle = null;
            original.Omega = null;
            original.Temporal.CycleRatio = null;
            m_Asset = StyleFeatureSet.Create(original);
            SecondaryFeatureSet back = m_Asset.ToFeatureSet();
            Assert.That(back.Cycle, Is.Null);
            Assert.That(back.Omega, Is.Null);
            Assert.That(back.Temporal.CycleRatio, Is.Null);
            Assert.AreEqual(SfSetWriter.Write(original), SfSetWriter.Write(back));
        }

        [Test]
        public void BadJson_ThrowsAFormatException_NamingTheSource()
        {
            m_Asset = ScriptableObject.CreateInstance<StyleFeatureSet>();
            var e = Assert.Throws<JsonException>(() => m_Asset.LoadJson("{ \"format\": \"motionstyle.sfset\" }", "broken.sfset.json"));
            Assert.That(e, Is.InstanceOf<FormatException>());
            StringAssert.Contains("broken.sfset.json", e.Message);
        }

        [Test]
        public void IsValid_NamesTheBrokenField()
        {
            SecondaryFeatureSet set = FullSet();
            set.Timeline.PostureAverage = new[] { 1.0 };
            m_Asset = StyleFeatureSet.Create(set);
            Assert.That(m_Asset.IsValid(out string message), Is.False);
            StringAssert.Contains("posture average", message);
            Assert.Throws<InvalidOperationException>(() => m_Asset.ToFeatureSet());
        }

        [Test]
        public void IsValid_RejectsNonFiniteFeatures()
        {
            SecondaryFeatureSet set = FullSet();
            set.Timeline.Posture[2][1] = double.NaN;
            m_Asset = StyleFeatureSet.Create(set);
            Assert.That(m_Asset.IsValid(out string message), Is.False);
            StringAssert.Contains("frame 2", message);
            StringAssert.Contains("Hips/Spine.ry", message);
        }

        [Test]
        public void EmptyAsset_IsInvalid_WithAMessage()
        {
            m_Asset = ScriptableObject.CreateInstance<StyleFeatureSet>();
            Assert.That(m_Asset.IsValid(out string message), Is.False);
            Assert.That(message, Is.Not.Empty);
        }

        [Test]
        public void NeutralContacts_RoundTrip_AndSurviveANewExtraction()
        {
            m_Asset = StyleFeatureSet.Create(FullSet());
            var left = new[] { true, true, false, false, true };
            var right = new[] { false, true, true, true, false };
            m_Asset.SetNeutralContacts(new FootContacts(new FootContactTrack(left), new FootContactTrack(right), 60, 8.5, 1.25));
            m_Asset.CopyFrom(FullSet());
            FootContacts back = m_Asset.GetNeutralContacts();
            CollectionAssert.AreEqual(left, back.Left.InContact);
            CollectionAssert.AreEqual(right, back.Right.InContact);
            Assert.AreEqual(8.5, back.AnkleFloorCm, 0.0);
            Assert.AreEqual(1.25, back.ToeFloorCm, 0.0);
        }
    }
}

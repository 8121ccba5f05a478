using System;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Dofs
{
    /// <summary>
    /// Kept joint rotations (a neutral library's, or the style's computed once for the reference) must give the layout
    /// and encoding computed frame by frame bit for bit: the batch's outputs are compared byte for byte across builds.
    /// </summary>
    public class JointRotationsTests
    {
        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip(name));

        static MotionClip[] StyleAndNeutrals() => new[]
        {
            Clip("dataset-2_walk_elderly_001.bvh"), Clip("dataset-2_walk_normal_001.bvh"),
            Clip("dataset-2_walk_normal_002.bvh"), Clip("dataset-2_walk_normal_003.bvh"),
        };

        static void AssertSameBits(double expected, double actual, string what) =>
            Assert.AreEqual(BitConverter.DoubleToInt64Bits(expected), BitConverter.DoubleToInt64Bits(actual), $"{what}: {expected:R} vs {actual:R}");

        [Test]
        public void KeptRotations_GiveTheLayoutAndEncodingComputedFrameByFrame_BitForBit()
        {
            MotionClip[] clips = StyleAndNeutrals();
            var library = new NeutralLibrary(new[] { clips[1], clips[2], clips[3] });
            DofLayout plain = DofLayout.Create(clips, RotationMode.LogMap);
            var style = new JointRotations[1];
            DofLayout kept = DofLayout.Create(clips, RotationMode.LogMap,
                (c, l) => c == 0 ? style[0] = new JointRotations(clips[0], l) : library.Rotations(c - 1, l));

            int turned = 0;
            for (int j = 0; j < plain.Reference.Length; j++)
            {
                Quat a = plain.Reference[j], b = kept.Reference[j];
                AssertSameBits(a.W, b.W, $"reference {j}.W"); AssertSameBits(a.X, b.X, $"reference {j}.X");
                AssertSameBits(a.Y, b.Y, $"reference {j}.Y"); AssertSameBits(a.Z, b.Z, $"reference {j}.Z");
                if (Math.Abs(a.W) < 0.999) turned++;
            }
            // The mean rotations are not all identity (which any wrong rotations could also give): most joints are turned.
            Assert.Greater(turned, plain.Reference.Length / 2);

            for (int c = 0; c < clips.Length; c++)
            {
                EncodedMotion expected = DofEncoder.Encode(clips[c], plain);
                EncodedMotion actual = DofEncoder.Encode(clips[c], kept, null, c == 0 ? style[0] : library.Rotations(c - 1, kept));
                Assert.AreEqual(64, expected.Dofs.DofCount);
                for (int d = 0; d < expected.Dofs.DofCount; d++)
                {
                    AssertSameBits(expected.Dofs.Weights[d], actual.Dofs.Weights[d], $"{clips[c].Name} weight {d}");
                    for (int f = 0; f < expected.Dofs.FrameCount; f++)
                        AssertSameBits(expected.Dofs.Signals[d][f], actual.Dofs.Signals[d][f], $"{clips[c].Name} {expected.Dofs.Names[d]} frame {f}");
                }
                for (int f = 0; f < expected.Root.FrameCount; f++)
                    AssertSameBits(expected.Root.HeadingDegrees[f], actual.Root.HeadingDegrees[f], $"{clips[c].Name} heading frame {f}");
            }
        }

        [Test]
        public void NeutralLibrary_KeepsRotationsForItsMotionRoot_AndRecomputesForAnother()
        {
            MotionClip[] clips = StyleAndNeutrals();
            var library = new NeutralLibrary(new[] { clips[1] });
            DofLayout layout = DofLayout.Create(clips, RotationMode.LogMap);
            JointRotations first = library.Rotations(0, layout);
            Assert.AreSame(first, library.Rotations(0, layout), "kept for a second extraction of the batch");
            Assert.AreEqual(layout.MotionRoot, first.MotionRoot);

            int otherRoot = layout.MotionRoot + 1;
            DofLayout other = DofLayout.FromNames(layout.Skeleton, RotationMode.LogMap, otherRoot, layout.Names, layout.Reference);
            JointRotations recomputed = library.Rotations(0, other);
            Assert.AreNotSame(first, recomputed);
            Assert.AreEqual(otherRoot, recomputed.MotionRoot);
            // The heading comes out of the motion root only: the former root's rotation now keeps it, the new root's loses it.
            Assert.AreNotEqual(first.At(100, layout.MotionRoot), recomputed.At(100, layout.MotionRoot));
            Assert.AreNotEqual(first.At(100, otherRoot), recomputed.At(100, otherRoot));
        }

        [Test]
        public void RotationsOfAnotherClipOrMotionRoot_AreRefused_NamingTheClip()
        {
            MotionClip[] clips = StyleAndNeutrals();
            DofLayout layout = DofLayout.Create(clips, RotationMode.LogMap);
            var ofNeutral = new JointRotations(clips[1], layout);
            var wrongClip = Assert.Throws<ArgumentException>(() => DofEncoder.Encode(clips[0], layout, null, ofNeutral));
            StringAssert.Contains("dataset-2_walk_elderly_001", wrongClip!.Message);

            DofLayout other = DofLayout.FromNames(layout.Skeleton, RotationMode.LogMap, layout.MotionRoot + 1, layout.Names, layout.Reference);
            Assert.Throws<ArgumentException>(() => DofEncoder.Encode(clips[1], other, null, ofNeutral));
            Assert.Throws<ArgumentException>(() => DofLayout.Create(clips, RotationMode.LogMap, (c, l) => ofNeutral));
        }
    }
}

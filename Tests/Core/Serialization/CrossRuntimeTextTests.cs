#nullable enable
using System;
using System.IO;
using System.Text;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Serialization
{
    /// <summary>
    /// The text files the package writes (sets, BVH in both number forms, plain numbers), from inputs that are the same
    /// bits on every runtime, read back bit for bit here. Where MOTIONSTYLE_TEXT_OUT names a folder the files are also
    /// left there: CI writes them on CoreCLR and on Mono and compares the two folders byte for byte (.ci/run), which
    /// with the read-back on each side means a file written on one runtime reads back bit for bit on the other.
    /// </summary>
    public class CrossRuntimeTextTests
    {
        [Test]
        public void TheWrittenFiles_ReadBackBitForBit()
        {
            string? keep = Environment.GetEnvironmentVariable("MOTIONSTYLE_TEXT_OUT");
            string dir = string.IsNullOrEmpty(keep) ? Path.Combine(Path.GetTempPath(), "motionstyle-text-" + Guid.NewGuid().ToString("N")) : keep!;
            Directory.CreateDirectory(dir);
            try
            {
                foreach (string style in new[] { "elderly", "feminine" }) WriteSets(dir, style);
                foreach (string clip in new[] { "elderly_001", "normal_001" }) WriteClips(dir, clip);
                WriteNumbers(dir);
            }
            finally
            {
                if (string.IsNullOrEmpty(keep)) Directory.Delete(dir, true);
            }
        }

        static void WriteSets(string dir, string style)
        {
            string path = Path.Combine(TestData.PackageRoot, "Samples~", "NpcWalkStyling", "Styles", $"walk_{style}.sfset");
            SecondaryFeatureSet set = SfSetJson.ReadFile(path);
            foreach (var (name, options) in new[] { ("compact", SfSetWriteOptions.Compact), ("full", SfSetWriteOptions.Full) })
            {
                string file = Path.Combine(dir, $"walk_{style}.{name}.sfset");
                SfSetWriter.WriteFile(set, file, options);
                string text = File.ReadAllText(file);
                Assert.AreEqual(text, SfSetWriter.Write(SfSetJson.Read(text, file), options), $"{file} reads back to the same numbers");
            }
        }

        /// <summary>
        /// A shipped clip with every value moved by up to 1e-6 (17-digit values) and one in a hundred made tiny
        /// (under 1e-8, either sign: "-0.000000" in 6 decimals): only + and ×, so the same bits on every runtime.
        /// </summary>
        static void WriteClips(string dir, string take)
        {
            MotionClip source = BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{take}.bvh"));
            var values = (double[])source.Values.Clone();
            ulong state = 20261224;
            for (int i = 0; i < values.Length; i++)
                values[i] = i % 100 == 7 ? (Unit(ref state) - 0.5) * 2e-8 : values[i] + (Unit(ref state) - 0.5) * 2e-6;
            var clip = new MotionClip(source.Name, source.Skeleton, source.FrameRate, source.FrameCount, values);

            string shortest = Path.Combine(dir, take + ".shortest.bvh");
            BvhWriter.WriteFile(clip, shortest);
            double[] back = BvhReader.ReadFile(shortest).Values;
            for (int i = 0; i < values.Length; i++)
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(values[i] == 0 ? 0 : values[i]), BitConverter.DoubleToInt64Bits(back[i]), $"{shortest}: value {i}");

            string fixedSix = Path.Combine(dir, take + ".f6.bvh");
            BvhWriter.WriteFile(clip, fixedSix, 6);
            double[] rounded = BvhReader.ReadFile(fixedSix).Values;
            for (int i = 0; i < values.Length; i++)
                Assert.AreEqual(values[i], rounded[i], 0.5e-6 * (1 + 1e-9), $"{fixedSix}: value {i} within half the 6th decimal");
        }

        /// <summary>200,000 lines: a double and a float (random finite bits, or uniform in ±500) and the double's 6 decimals.</summary>
        static void WriteNumbers(string dir)
        {
            var sb = new StringBuilder();
            var doubles = new double[200_000];
            var floats = new float[doubles.Length];
            ulong state = 42;
            for (int i = 0; i < doubles.Length; i++)
            {
                double d;
                do d = BitConverter.Int64BitsToDouble((long)SplitMix64(ref state)); while (double.IsNaN(d) || double.IsInfinity(d));
                doubles[i] = i % 2 == 0 ? d : (Unit(ref state) - 0.5) * 1000;
                float f;
                do f = BitConverter.Int32BitsToSingle((int)SplitMix64(ref state)); while (float.IsNaN(f) || float.IsInfinity(f));
                floats[i] = i % 2 == 0 ? f : (float)doubles[i];
                NumberText.Append(sb, doubles[i]);
                sb.Append(' ');
                NumberText.Append(sb, floats[i]);
                sb.Append(' ');
                NumberText.AppendFixed(sb, i % 2 == 0 ? 0 : doubles[i], 6);
                sb.Append('\n');
            }
            string file = Path.Combine(dir, "numbers.txt");
            AtomicFile.WriteAllText(file, sb.ToString());
            string[] lines = File.ReadAllLines(file);
            Assert.AreEqual(doubles.Length, lines.Length);
            for (int i = 0; i < doubles.Length; i++)
            {
                string[] parts = lines[i].Split(' ');
                Assert.IsTrue(NumberText.TryParse(parts[0], out double d), lines[i]);
                Assert.IsTrue(NumberText.TryParse(parts[1], out double f), lines[i]);
                Assert.AreEqual(BitConverter.DoubleToInt64Bits(doubles[i]), BitConverter.DoubleToInt64Bits(d), lines[i]);
                Assert.AreEqual(BitConverter.SingleToInt32Bits(floats[i]), BitConverter.SingleToInt32Bits((float)f), lines[i]);
            }
        }

        static ulong SplitMix64(ref ulong state)
        {
            ulong z = state += 0x9E3779B97F4A7C15UL;
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9UL;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBUL;
            return z ^ (z >> 31);
        }

        // Uniform in [0, 1) from the top 53 bits: exact, so the same on every runtime.
        static double Unit(ref ulong state) => (SplitMix64(ref state) >> 11) * (1.0 / (1UL << 53));
    }
}

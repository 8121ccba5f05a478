using System;
using System.Globalization;
using System.Text;
using BenchmarkDotNet.Attributes;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Benchmarks
{
    /// <summary>
    /// The package's number text (NumberText: the same bytes on every runtime) against CoreCLR's own "R" and
    /// double.Parse, over 10,000 numbers as SF sets hold them (shortest forms of 15-17 digits) and as BVH exporters
    /// write them (6 decimals). Run: filter '*NumberText*'.
    /// </summary>
    [MemoryDiagnoser]
    public class NumberTextBenchmarks
    {
        readonly double[] _values = new double[10_000];
        readonly string[] _shortest = new string[10_000];
        readonly string[] _sixDecimals = new string[10_000];
        readonly StringBuilder _sb = new StringBuilder(1 << 20);
        readonly char[] _buffer = new char[32];

        [GlobalSetup]
        public void Setup()
        {
            var rng = new Random(7);
            for (int i = 0; i < _values.Length; i++)
            {
                _values[i] = (rng.NextDouble() - 0.5) * Math.Pow(10, rng.Next(-4, 4));
                _shortest[i] = NumberText.Format(_values[i]);
                _sixDecimals[i] = _values[i].ToString("F6", CultureInfo.InvariantCulture);
            }
        }

        [Benchmark(Baseline = true)]
        public int FormatRuntimeR()
        {
            _sb.Clear();
            foreach (double d in _values)
            {
                d.TryFormat(_buffer, out int length, "R", CultureInfo.InvariantCulture);
                _sb.Append(_buffer, 0, length).Append(',');
            }
            return _sb.Length;
        }

        [Benchmark]
        public int FormatNumberText()
        {
            _sb.Clear();
            foreach (double d in _values)
            {
                NumberText.Append(_sb, d);
                _sb.Append(',');
            }
            return _sb.Length;
        }

        [Benchmark]
        public double ParseRuntimeShortest()
        {
            double sum = 0;
            foreach (string s in _shortest) sum += double.Parse(s, NumberStyles.Float, CultureInfo.InvariantCulture);
            return sum;
        }

        [Benchmark]
        public double ParseNumberTextShortest() => ParseAll(_shortest);

        [Benchmark]
        public double ParseNumberTextSixDecimals() => ParseAll(_sixDecimals);

        static double ParseAll(string[] texts)
        {
            double sum = 0;
            foreach (string s in texts)
            {
                NumberText.TryParse(s.AsSpan(), out double v);
                sum += v;
            }
            return sum;
        }
    }
}

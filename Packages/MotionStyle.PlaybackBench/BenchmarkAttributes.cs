// Stand-ins for the three BenchmarkDotNet attributes PlaybackFrameBenchmarks.cs carries, so that file compiles here
// unchanged without BenchmarkDotNet (which does not run on Mono). Program finds the benchmarks by the last one.
using System;

namespace BenchmarkDotNet.Attributes
{
    [AttributeUsage(AttributeTargets.Class)] sealed class MemoryDiagnoserAttribute : Attribute { }
    [AttributeUsage(AttributeTargets.Method)] sealed class GlobalSetupAttribute : Attribute { }
    [AttributeUsage(AttributeTargets.Method)] sealed class BenchmarkAttribute : Attribute { }
}

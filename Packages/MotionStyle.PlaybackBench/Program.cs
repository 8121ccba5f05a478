// Runs PlaybackFrameBenchmarks' [Benchmark] methods in a plain loop, on whichever runtime runs this program (Mono or
// CoreCLR), timed by the thread's CPU time: the build machine is shared, and wall time would count the time the thread
// was descheduled. Packages/scripts/playback-bench.sh interleaves runs of several builds on both runtimes and
// aggregates them; this program only measures.
//
//   time TAG BATCHES    warm each benchmark up (1e5 calls), then BATCHES batches of 5e4 calls:
//                       one line "T<tab>TAG<tab>Method<tab>ns per call" per batch
//   alloc               bytes allocated on this thread by 1e5 calls after warming up
//   hash DIR            each benchmark's first 1e5 results, written as DIR/Method.f64 (the bits of two builds compared)
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using BenchmarkDotNet.Attributes;
using MotionStyle.Benchmarks;

static class Program
{
    const int WarmUpCalls = 100_000, BatchCalls = 50_000;

    static int Main(string[] args)
    {
        CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
        if (args.Length == 0)
        {
            Console.Error.WriteLine("usage: MotionStyle.PlaybackBench time TAG BATCHES | alloc | hash DIR");
            return 2;
        }
        switch (args[0])
        {
            case "time":
                Time(args.Length > 1 ? args[1] : "build", args.Length > 2 ? int.Parse(args[2], CultureInfo.InvariantCulture) : 5);
                return 0;
            case "alloc":
                foreach (var (name, run) in Benchmarks())
                {
                    for (int i = 0; i < WarmUpCalls; i++) run();
                    // Reading the counter allocates (reflection boxes its result): measured, and taken off.
                    long first = AllocatedBytes(), reading = AllocatedBytes() - first;
                    long before = AllocatedBytes();
                    for (int i = 0; i < WarmUpCalls; i++) run();
                    long bytes = AllocatedBytes() - before - reading;
                    Console.WriteLine($"{name}: {bytes} bytes in {WarmUpCalls} calls");
                }
                return 0;
            case "hash":
                Directory.CreateDirectory(args[1]);
                foreach (var (name, run) in Benchmarks())
                {
                    var bytes = new byte[8 * WarmUpCalls];
                    for (int i = 0; i < WarmUpCalls; i++) BitConverter.GetBytes(run()).CopyTo(bytes, 8 * i);
                    File.WriteAllBytes(Path.Combine(args[1], name + ".f64"), bytes);
                }
                return 0;
            default:
                Console.Error.WriteLine($"unknown mode '{args[0]}'");
                return 2;
        }
    }

    static void Time(string tag, int batches)
    {
        double sink = 0;
        foreach (var (name, run) in Benchmarks())
        {
            for (int i = 0; i < WarmUpCalls; i++) sink += run();
            for (int b = 0; b < batches; b++)
            {
                long start = ThreadCpuNanoseconds();
                for (int i = 0; i < BatchCalls; i++) sink += run();
                double ns = (double)(ThreadCpuNanoseconds() - start) / BatchCalls;
                Console.WriteLine($"T\t{tag}\t{name}\t{ns:F1}");
            }
        }
        if (sink == 42) Console.WriteLine(); // keeps the results alive
    }

    // One fresh, set-up instance per benchmark (each keeps its own clock and foot state, as BenchmarkDotNet would).
    static IEnumerable<(string Name, Func<double> Run)> Benchmarks()
    {
        Type type = typeof(PlaybackFrameBenchmarks);
        MethodInfo setup = type.GetMethods().Single(m => m.GetCustomAttribute<GlobalSetupAttribute>() != null);
        foreach (MethodInfo method in type.GetMethods().Where(m => m.GetCustomAttribute<BenchmarkAttribute>() != null).OrderBy(m => m.MetadataToken))
        {
            var instance = new PlaybackFrameBenchmarks();
            setup.Invoke(instance, null);
            Func<double> run;
            if (method.ReturnType == typeof(double)) run = (Func<double>)Delegate.CreateDelegate(typeof(Func<double>), instance, method);
            else
            {
                var single = (Func<float>)Delegate.CreateDelegate(typeof(Func<float>), instance, method);
                run = () => single();
            }
            yield return (method.Name, run);
        }
    }

    // GC.GetAllocatedBytesForCurrentThread is not in net472's reference assemblies; Mono and CoreCLR both have it.
    static readonly MethodInfo AllocatedBytesMethod = typeof(GC).GetMethod("GetAllocatedBytesForCurrentThread");
    static long AllocatedBytes() => (long)AllocatedBytesMethod.Invoke(null, null);

    [StructLayout(LayoutKind.Sequential)]
    struct Timespec { public long Seconds, Nanoseconds; }

    [DllImport("libc", EntryPoint = "clock_gettime")]
    static extern int ClockGetTime(int clock, out Timespec time);

    // CLOCK_THREAD_CPUTIME_ID is 3 on Linux (the build machine); elsewhere the wall clock stands in.
    static long ThreadCpuNanoseconds()
    {
        if (RuntimeInformation.IsOSPlatform(OSPlatform.Linux) && ClockGetTime(3, out Timespec time) == 0)
            return time.Seconds * 1_000_000_000L + time.Nanoseconds;
        return (long)(System.Diagnostics.Stopwatch.GetTimestamp() * (1e9 / System.Diagnostics.Stopwatch.Frequency));
    }
}

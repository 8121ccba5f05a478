#nullable enable
using System;

namespace MotionStyle.Core.Tests
{
    /// <summary>What a batch of calls allocates once the code is warm: the fewest bytes over several measured batches.</summary>
    /// <remarks>
    /// One measured batch is not enough: tier-1 promotion and on-stack replacement are call-count and time based, so on a
    /// loaded machine a recompile can land inside any batch, and what it allocates is counted on the measuring thread
    /// (BenchmarkDotNet's memory diagnoser met the same, dotnet/BenchmarkDotNet#1542; dotnet/runtime#63487). Our CI saw
    /// 5,696 bytes once in a 20,000-solve batch of code that allocates nothing. Code that does allocate, allocates in every
    /// batch, so the minimum still catches it: the tests assert that minimum is 0.
    /// </remarks>
    public static class SteadyStateAllocation
    {
        /// <summary>Bytes <paramref name="batch"/> allocates on this thread: run once to warm up, then the minimum over
        /// <paramref name="batches"/> measured runs.</summary>
        public static long OfBatch(Action batch, int batches = 5)
        {
            if (batch == null) throw new ArgumentNullException(nameof(batch));
            batch();
            long fewest = long.MaxValue;
            for (int b = 0; b < batches; b++)
            {
                long before = GC.GetAllocatedBytesForCurrentThread();
                batch();
                fewest = Math.Min(fewest, GC.GetAllocatedBytesForCurrentThread() - before);
            }
            return fewest;
        }
    }
}

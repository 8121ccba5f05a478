using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace MotionStyle.Cli.Batch;

/// <summary>One stylistic clip of a batch and its place in the whole batch's order.</summary>
public sealed record BatchItem(int Index, string File);

/// <summary>
/// Which clips a batch (or one shard of it) processes, in which order. The order is by file name (ordinal, then full
/// path), so it does not depend on the folder listing of a machine; shard K of N takes every N-th clip of that order
/// from the K-th on, so shards are balanced in count and their union is the whole batch, each clip once.
/// </summary>
public static class BatchPlan
{
    /// <summary>Every clip in batch order.</summary>
    public static IReadOnlyList<BatchItem> Order(IEnumerable<string> files) =>
        files.OrderBy(f => Path.GetFileName(f), StringComparer.Ordinal).ThenBy(f => Path.GetFullPath(f), StringComparer.Ordinal)
            .Select((f, i) => new BatchItem(i, f)).ToList();

    /// <summary>The clips of shard <paramref name="shard"/> (1-based) of <paramref name="shards"/>.</summary>
    public static IReadOnlyList<BatchItem> Shard(IReadOnlyList<BatchItem> ordered, int shard, int shards)
    {
        if (shards < 1 || shard < 1 || shard > shards) throw new ArgumentException($"Shard {shard}/{shards} is not K/N with 1 <= K <= N.");
        return ordered.Where(item => item.Index % shards == shard - 1).ToList();
    }

    /// <summary>Parses "K/N", K 1-based (a Kubernetes completion index is 0-based: the manifest adds 1).</summary>
    /// <exception cref="ArgumentException">Not K/N with 1 &lt;= K &lt;= N.</exception>
    public static (int Shard, int Shards) ParseShard(string text)
    {
        string[] parts = text.Split('/');
        if (parts.Length != 2 || !int.TryParse(parts[0], out int k) || !int.TryParse(parts[1], out int n) || n < 1 || k < 1 || k > n)
            throw new ArgumentException($"--shard '{text}' is not K/N with 1 <= K <= N (e.g. 2/8).");
        return (k, n);
    }
}

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace MotionStyle.Cli.Batch;

/// <summary>
/// Joins the shards of a batch into the result one unsharded run gives: every shard file of the folders given is read,
/// the shards are checked to be 1..N of one batch with every clip exactly once, the results are copied into the output
/// folder (where a shard wrote elsewhere) and the summaries are written in batch order.
/// </summary>
public static class BatchMerge
{
    /// <summary>Merges the shards found in <paramref name="folders"/> into <paramref name="output"/>; returns the rows in batch order.</summary>
    /// <exception cref="ArgumentException">No shard files, shards of different batches, a shard missing or twice, or a clip missing or twice.</exception>
    public static IReadOnlyList<BatchRow> Run(IReadOnlyList<string> folders, string output)
    {
        var shards = new List<(string Folder, string Path, BatchFiles.ShardFile File)>();
        foreach (string folder in folders)
        {
            if (!Directory.Exists(folder)) throw new DirectoryNotFoundException($"{folder} is not a folder.");
            foreach (string path in Directory.GetFiles(folder, "shard-*-of-*.json").OrderBy(p => p, StringComparer.Ordinal))
                shards.Add((folder, path, BatchFiles.ReadShard(path)));
        }
        if (shards.Count == 0) throw new ArgumentException($"No shard-K-of-N.json files in {string.Join(", ", folders)}.");
        int n = shards[0].File.Shards, total = shards[0].File.Total;
        foreach (var s in shards)
            if (s.File.Shards != n || s.File.Total != total)
                throw new ArgumentException($"{s.Path} is shard {s.File.Shard} of {s.File.Shards} over {s.File.Total} clips, but {shards[0].Path} is of {n} over {total}: not one batch.");
        var seen = new Dictionary<int, string>();
        foreach (var s in shards)
            if (!seen.TryAdd(s.File.Shard, s.Path)) throw new ArgumentException($"Shard {s.File.Shard}/{n} is there twice: {seen[s.File.Shard]} and {s.Path}.");
        int[] missing = Enumerable.Range(1, n).Where(k => !seen.ContainsKey(k)).ToArray();
        if (missing.Length > 0) throw new ArgumentException($"Shard(s) {string.Join(", ", missing.Select(k => $"{k}/{n}"))} missing: has every shard finished?");

        var rows = new (BatchRow Row, string Folder)?[total];
        foreach (var s in shards)
            foreach (BatchFiles.ShardRow r in s.File.Rows)
            {
                if (r.Index < 0 || r.Index >= total) throw new ArgumentException($"{s.Path}: clip index {r.Index} is outside 0..{total - 1}.");
                if (rows[r.Index] != null) throw new ArgumentException($"{s.Path}: clip {r.Index} ({r.Row.Style}) is in two shards.");
                rows[r.Index] = (BatchFiles.FromDto(r.Row, r.Ms), s.Folder);
            }
        int absent = Array.FindIndex(rows, r => r == null);
        if (absent >= 0) throw new ArgumentException($"Clip {absent} of {total} is in no shard.");

        Directory.CreateDirectory(output);
        foreach (var (row, folder) in rows.Select(r => r!.Value))
            foreach (string file in Results(row))
                CopyInto(Path.Combine(folder, file), Path.Combine(output, file));
        return rows.Select(r => r!.Value.Row).ToList();
    }

    static IEnumerable<string> Results(BatchRow row)
    {
        if (row.Output != null) yield return row.Output;
        foreach (var a in row.Applied) yield return a.Path;
    }

    static void CopyInto(string from, string to)
    {
        if (string.Equals(Path.GetFullPath(from), Path.GetFullPath(to), StringComparison.Ordinal)) return; // the shards wrote into the output folder
        if (!File.Exists(from)) throw new FileNotFoundException($"{from} is named in its shard file but missing.", from);
        // Temp then rename, as every result is written: a reader of the output never sees half a file.
        string temp = to + "." + Guid.NewGuid().ToString("N").Substring(0, 8) + ".tmp";
        try
        {
            File.Copy(from, temp);
            File.Move(temp, to, true);
        }
        finally
        {
            if (File.Exists(temp)) File.Delete(temp);
        }
    }
}

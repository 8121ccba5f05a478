using System;
using System.CommandLine;
using System.Linq;
using MotionStyle.Cli.Batch;

namespace MotionStyle.Cli.Commands;

/// <summary><c>motionstyle batch-merge SHARD_DIR... -o OUTDIR</c>: the shards of <c>batch --shard K/N</c> joined into one result.</summary>
public static class BatchMergeCommand
{
    /// <summary>Builds the command.</summary>
    public static Command Create()
    {
        var folders = new Argument<string[]>("folders") { Description = "Folders the shards wrote (one shared folder, or one per shard).", Arity = ArgumentArity.OneOrMore };
        var output = new Option<string>("--output", "-o") { Description = "Output folder (may be the shards' shared folder).", Required = true };
        var command = new Command("batch-merge", "Merge the shards of 'batch --shard K/N' into the summary (and folder) one unsharded batch writes.") { folders, output };
        command.SetAction(r => CliErrors.Run(() =>
        {
            var rows = BatchMerge.Run(r.GetValue(folders)!, r.GetValue(output)!);
            Console.Write(BatchFiles.WriteSummaries(r.GetValue(output)!, rows));
            int failed = rows.Count(x => x.Error != null);
            Console.WriteLine($"{rows.Count - failed} of {rows.Count} clips done; merged into {r.GetValue(output)}");
            return failed > 0 ? 1 : 0;
        }));
        return command;
    }
}

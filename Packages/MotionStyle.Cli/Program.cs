using System;
using System.Linq;
using System.CommandLine;
using MotionStyle.Cli.Commands;

namespace MotionStyle.Cli;

/// <summary>The motionstyle command-line tool: the engine-free core over BVH files.</summary>
public static class Program
{
    /// <summary>Entry point; exit codes: 0 success, 1 some inputs failed, 2 usage or input error.</summary>
    public static int Main(string[] args)
    {
        ParseResult parsed = BuildRoot().Parse(args);
        // A usage error is one line and exit 2, as every other bad input (System.CommandLine's own: 21 lines of help, exit 1).
        if (parsed.Errors.Count > 0)
        {
            Command command = parsed.CommandResult.Command;
            string help = command is RootCommand ? "motionstyle --help" : $"motionstyle {command.Name} --help";
            string errors = string.Join("; ", parsed.Errors.Select(e => e.Message.TrimEnd('.')).Distinct());
            Console.Error.WriteLine("error: " + CliErrors.OneLine($"{errors} (see {help})"));
            return CliErrors.InputError;
        }
        return parsed.Invoke();
    }

    /// <summary>The command tree (shared with the tests).</summary>
    public static RootCommand BuildRoot()
    {
        var root = new RootCommand("Motion Style: extract movement, posture and temporal style features from motion clips and apply them to neutral clips.");
        root.Subcommands.Add(InfoCommand.Create());
        root.Subcommands.Add(ConvertCommand.Create());
        foreach (Command command in CommandRegistry.Extra()) root.Subcommands.Add(command);
        return root;
    }
}

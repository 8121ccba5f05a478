using System.Collections.Generic;
using System.CommandLine;

namespace MotionStyle.Cli.Commands;

public static partial class CommandRegistry
{
    static partial void AddExtraCommands(List<Command> list)
    {
        list.Add(ExtractCommand.Create());
        list.Add(ApplyCommand.Create());
        list.Add(EvaluateCommand.Create());
        list.Add(PlotCommand.Create());
        list.Add(ReportCommand.Create());
        list.Add(BenchCommand.Create());
        list.Add(BatchCommand.Create());
        list.Add(BatchMergeCommand.Create());
        list.Add(DemoCommand.Create());
    }
}

using System;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests.PackageTree;

/// <summary>
/// What players ship (Core and Runtime) exposes at most 100 public types, and the manual says how many: a new public
/// type either replaces one or is counted in Documentation~/architecture.md.
/// </summary>
public class PlayerApiTests
{
    const int Budget = 100;

    static Type[] PlayerTypes() =>
        typeof(SecondaryFeatureSet).Assembly.GetExportedTypes()
            .Concat(typeof(MotionStyle.StyleFeatureSet).Assembly.GetExportedTypes())
            .ToArray();

    [Test]
    public void PlayerAssemblies_ExportTheNumberOfTypesTheManualStates_WithinTheBudget()
    {
        Type[] types = PlayerTypes();
        string manual = File.ReadAllText(Path.Combine(Repo.Root, "Documentation~", "architecture.md"));
        Match stated = Regex.Match(manual, @"Core and Runtime only: (\d+) public types");
        Assert.IsTrue(stated.Success, "architecture.md states the player assemblies' public type count");
        string list = string.Join(", ", types.Select(t => t.FullName).OrderBy(n => n, StringComparer.Ordinal));
        Assert.AreEqual(int.Parse(stated.Groups[1].Value), types.Length, "public types of Core + Runtime: " + list);
        Assert.LessOrEqual(types.Length, Budget, list);
    }

    [Test]
    public void TheModeWordTables_AreNotPartOfThePlayerApi()
    {
        // The string <-> enum tables serve the file format, the asset and the command lines, not game code.
        Assert.IsFalse(PlayerTypes().Any(t => t.Name.StartsWith("ModeWords", StringComparison.Ordinal) || t.Name == "SetModeWords"));
    }
}

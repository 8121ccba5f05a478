using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;

namespace MotionStyle.Cli.Tests.PackageTree;

/// <summary>
/// What a Unity package installed from a git URL needs of its tree: a .meta with a unique GUID beside every file
/// and folder Unity sees (Packages/ included: Unity warns once per meta-less path in an immutable package), the
/// assembly definitions the architecture names, nothing compiled from Packages/, and no build output where Unity
/// looks. Paths git ignores are skipped (a git install never has them), except bin/ and obj/, which are always wrong.
/// Each .meta names the importer Unity uses for its extension (Samples~ included: Unity copies a sample with its metas,
/// so without them every re-import mints new GUIDs), and the one plugin DLL is Editor-only and explicitly referenced.
/// </summary>
public static class PackageTreeCheck
{
    static readonly string[] TopFiles = { "package.json", "README.md", "CHANGELOG.md", "LICENSE.md" };
    static readonly string[] TopFolders = { "Runtime", "Editor", "Tests", "Packages" };
    const string DotNetBuildOnlyAsmdef = "Packages/MotionStyle.DotNetBuildOnly.asmdef";
    static readonly Regex GuidLine = new(@"^guid: ([0-9a-f]{32})\s*$", RegexOptions.Multiline);
    // Unity imports these as TextAssets (Manual, "Text assets"); the package's scripted importers claim .sfset and .bvh.
    static readonly string[] TextAssetExtensions = { ".txt", ".html", ".htm", ".xml", ".bytes", ".json", ".csv", ".yaml", ".fnt", ".md" };
    static readonly string[] ScriptedExtensions = { ".sfset", ".bvh" };
    /// <summary>The plugin DLLs the package may ship (Editor-only, explicitly referenced).</summary>
    public static readonly string[] EditorPlugins = { "Editor/Authoring/Plugins/MotionStyle.MathNet.Numerics.dll" };

    /// <summary>The importer section a .meta for <paramref name="rel"/> must hold.</summary>
    public static string ImporterFor(string root, string rel)
    {
        if (Directory.Exists(Path.Combine(root, rel))) return "DefaultImporter";
        string ext = Path.GetExtension(rel).ToLowerInvariant();
        return ext switch
        {
            ".cs" => "MonoImporter",
            ".asmdef" => "AssemblyDefinitionImporter",
            ".dll" => "PluginImporter",
            _ when TextAssetExtensions.Contains(ext) => "TextScriptImporter",
            _ when ScriptedExtensions.Contains(ext) => "ScriptedImporter",
            _ => "DefaultImporter",
        };
    }

    /// <summary>Every problem found under <paramref name="root"/>; empty when the tree is sound.</summary>
    public static List<string> Check(string root)
    {
        var problems = new List<string>();
        var assets = new List<string>();
        HashSet<string> ignored = GitIgnored(root);
        foreach (string f in TopFiles)
        {
            if (File.Exists(Path.Combine(root, f))) assets.Add(f);
            else problems.Add($"missing {f}");
        }
        foreach (string top in TopFolders)
        {
            string dir = Path.Combine(root, top);
            if (!Directory.Exists(dir)) { problems.Add($"missing folder {top}/"); continue; }
            assets.Add(top);
            CollectVisible(root, dir, ignored, assets, problems);
        }
        string samples = Path.Combine(root, "Samples~");
        if (Directory.Exists(samples))
            foreach (string sample in Directory.EnumerateDirectories(samples).OrderBy(d => d, StringComparer.Ordinal))
                if (Visible(Path.GetFileName(sample)))
                {
                    // The sample's own folder too: Unity copies it into Assets/Samples with its .meta.
                    assets.Add(Path.GetRelativePath(root, sample).Replace('\\', '/'));
                    CollectVisible(root, sample, ignored, assets, problems);
                }

        var guids = new Dictionary<string, string>();
        foreach (string rel in assets)
        {
            string meta = Path.Combine(root, rel + ".meta");
            if (!File.Exists(meta)) { problems.Add($"no .meta for {rel}"); continue; }
            Match m = GuidLine.Match(File.ReadAllText(meta));
            if (!m.Success) { problems.Add($"{rel}.meta has no 32-hex guid line"); continue; }
            if (guids.TryGetValue(m.Groups[1].Value, out string? other)) problems.Add($"{rel}.meta repeats the guid of {other}.meta");
            else guids[m.Groups[1].Value] = rel;
            string text = File.ReadAllText(meta).Replace("\r\n", "\n");
            string importer = ImporterFor(root, rel);
            if (!text.Contains("\n" + importer + ":\n", StringComparison.Ordinal)) problems.Add($"{rel}.meta does not declare {importer} (what Unity imports it with)");
            if (importer == "PluginImporter" && !IsEditorOnlyExplicitPlugin(text))
                problems.Add($"{rel}.meta: the plugin must be Editor-only (Any disabled, Editor enabled) and explicitly referenced, or players and every project assembly get it");
        }

        UnitySourceRules.Check(root, problems);
        CheckAsmdefs(root, problems);
        CheckPackageJson(root, problems);
        return problems;
    }

    static bool Visible(string name) => !(name.StartsWith('.') || name.EndsWith('~') || name.EndsWith(".meta", StringComparison.Ordinal));

    /// <summary>Paths (relative, '/'-separated, folders ending in '/') git ignores under <paramref name="root"/>; empty outside a git checkout.</summary>
    static HashSet<string> GitIgnored(string root)
    {
        var set = new HashSet<string>(StringComparer.Ordinal);
        if (!Directory.Exists(Path.Combine(root, ".git")) && !File.Exists(Path.Combine(root, ".git"))) return set;
        try
        {
            var psi = new System.Diagnostics.ProcessStartInfo("git", "ls-files -z --others --ignored --exclude-standard --directory")
            { WorkingDirectory = root, RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
            using var git = System.Diagnostics.Process.Start(psi)!;
            string output = git.StandardOutput.ReadToEnd();
            git.WaitForExit();
            if (git.ExitCode == 0) set.UnionWith(output.Split('\0', StringSplitOptions.RemoveEmptyEntries));
        }
        catch (System.ComponentModel.Win32Exception) { } // no git: nothing is treated as ignored
        return set;
    }

    static void CollectVisible(string root, string dir, HashSet<string> ignored, List<string> assets, List<string> problems)
    {
        foreach (string entry in Directory.EnumerateFileSystemEntries(dir).OrderBy(e => e, StringComparer.Ordinal))
        {
            string name = Path.GetFileName(entry);
            if (name.EndsWith(".meta", StringComparison.Ordinal))
            {
                string asset = entry.Substring(0, entry.Length - 5);
                if (!File.Exists(asset) && !Directory.Exists(asset)) problems.Add($"orphan {Path.GetRelativePath(root, entry)}");
                continue;
            }
            if (!Visible(name)) continue;
            string rel = Path.GetRelativePath(root, entry).Replace('\\', '/');
            if (Directory.Exists(entry))
            {
                if (name is "bin" or "obj") { problems.Add($"build output folder {rel} where Unity looks"); continue; }
                if (ignored.Contains(rel + "/")) continue;
                assets.Add(rel);
                CollectVisible(root, entry, ignored, assets, problems);
            }
            else
            {
                if (ignored.Contains(rel)) continue;
                if (name.EndsWith(".dll", StringComparison.OrdinalIgnoreCase) && !EditorPlugins.Contains(rel)) problems.Add($"{rel}: a DLL where Unity looks");
                if (name.EndsWith(".cs", StringComparison.Ordinal) && !rel.StartsWith("Samples~/", StringComparison.Ordinal) && FindAsmdef(root, Path.GetDirectoryName(entry)!) == null)
                    problems.Add($"{rel} is not covered by any .asmdef (Unity would not compile it)");
                assets.Add(rel);
            }
        }
    }

    static bool IsEditorOnlyExplicitPlugin(string meta) =>
        meta.Contains("\n  isExplicitlyReferenced: 1\n", StringComparison.Ordinal)
        && Regex.IsMatch(meta, @"- first:\n      Any: *\n    second:\n      enabled: 0\n")
        && Regex.IsMatch(meta, @"- first:\n      Editor: Editor\n    second:\n      enabled: 1\n")
        && !Regex.IsMatch(meta, @"- first:\n      (?!Any:|Editor:)[^\n]+\n    second:\n      enabled: 1\n");

    static string? FindAsmdef(string root, string dir)
    {
        for (var d = new DirectoryInfo(dir); d != null && d.FullName.Length > Path.GetFullPath(root).TrimEnd('/').Length; d = d.Parent)
        {
            string? asmdef = d.EnumerateFiles("*.asmdef").Select(f => f.FullName).FirstOrDefault();
            if (asmdef != null) return asmdef;
        }
        return null;
    }

    static void CheckAsmdefs(string root, List<string> problems)
    {
        JsonElement? Read(string rel)
        {
            string path = Path.Combine(root, rel);
            if (!File.Exists(path)) { problems.Add($"missing {rel}"); return null; }
            return JsonDocument.Parse(File.ReadAllText(path)).RootElement.Clone();
        }
        static bool Flag(JsonElement e, string name) => e.TryGetProperty(name, out JsonElement v) && v.ValueKind == JsonValueKind.True;
        static string[] Strings(JsonElement e, string name) =>
            e.TryGetProperty(name, out JsonElement v) ? v.EnumerateArray().Select(x => x.GetString() ?? "").ToArray() : Array.Empty<string>();

        if (Read("Runtime/Core/MotionStyle.Core.asmdef") is JsonElement core)
        {
            if (core.GetProperty("name").GetString() != "MotionStyle.Core") problems.Add("Core asmdef is not named MotionStyle.Core");
            if (!Flag(core, "noEngineReferences")) problems.Add("MotionStyle.Core must set noEngineReferences: true");
        }
        if (Read(DotNetBuildOnlyAsmdef) is JsonElement dotnetOnly)
        {
            // Unity skips an assembly whose define constraints are not all defined (CustomScriptAssembly.IsDefineConstraintsCompatible):
            // a symbol nobody defines keeps the CLI and the UnityEngine stand-in out of every Unity compilation.
            string[] constraints = Strings(dotnetOnly, "defineConstraints");
            if (constraints.Length == 0 || constraints.Any(c => !c.Contains("NEVER_DEFINED", StringComparison.Ordinal)))
                problems.Add($"{DotNetBuildOnlyAsmdef} must carry a define constraint that is never defined (MOTIONSTYLE_NEVER_DEFINED_...), or Unity compiles Packages/");
            if (Flag(dotnetOnly, "autoReferenced")) problems.Add($"{DotNetBuildOnlyAsmdef} must not be auto-referenced");
        }
        if (Read("Runtime/Unity/MotionStyle.Runtime.asmdef") is JsonElement runtime && runtime.GetProperty("name").GetString() != "MotionStyle.Runtime")
            problems.Add("Runtime/Unity asmdef is not named MotionStyle.Runtime");
        if (Read("Editor/MotionStyle.Editor.asmdef") is JsonElement editor)
        {
            if (editor.GetProperty("name").GetString() != "MotionStyle.Editor") problems.Add("Editor asmdef is not named MotionStyle.Editor");
            if (!Strings(editor, "includePlatforms").SequenceEqual(new[] { "Editor" })) problems.Add("MotionStyle.Editor must include only the Editor platform");
        }
        foreach (string rel in new[] { "Tests/Core/MotionStyle.Core.Tests.asmdef", "Tests/Runtime/MotionStyle.Runtime.Tests.asmdef", "Tests/Editor/MotionStyle.Editor.Tests.asmdef" })
            if (Read(rel) is JsonElement test)
            {
                string[] refs = Strings(test, "references");
                if (!refs.Contains("UnityEngine.TestRunner") || !Strings(test, "precompiledReferences").Contains("nunit.framework.dll") || !Strings(test, "defineConstraints").Contains("UNITY_INCLUDE_TESTS"))
                    problems.Add($"{rel} does not follow the Unity Test Framework's conventions (TestRunner references, nunit.framework.dll, UNITY_INCLUDE_TESTS)");
            }
    }

    static void CheckPackageJson(string root, List<string> problems)
    {
        string path = Path.Combine(root, "package.json");
        if (!File.Exists(path)) return;
        JsonElement p = JsonDocument.Parse(File.ReadAllText(path)).RootElement;
        if (p.GetProperty("name").GetString() != "com.motionstyle.features") problems.Add("package.json name must be com.motionstyle.features");
        if (!Regex.IsMatch(p.GetProperty("version").GetString() ?? "", @"^\d+\.\d+\.\d+(-[0-9A-Za-z.-]+)?$")) problems.Add("package.json version is not semver");
        foreach (string key in new[] { "displayName", "unity", "description", "keywords", "author", "license", "dependencies" })
            if (!p.TryGetProperty(key, out _)) problems.Add($"package.json lacks {key}");
        if (p.TryGetProperty("dependencies", out JsonElement deps) && !deps.TryGetProperty("com.unity.modules.animation", out _))
            problems.Add("package.json must depend on com.unity.modules.animation");
        if (p.TryGetProperty("samples", out JsonElement samples))
            foreach (JsonElement s in samples.EnumerateArray())
                if (!Directory.Exists(Path.Combine(root, s.GetProperty("path").GetString() ?? "")))
                    problems.Add($"sample path {s.GetProperty("path").GetString()} does not exist");
    }
}

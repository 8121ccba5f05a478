using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace MotionStyle.Cli.Tests.PackageTree;

/// <summary>
/// Rules on the package's C# sources for what Unity does differently from the .NET build, each citing Unity's
/// documentation: importer extensions, editor-only API in code players run, and Undo of created assets.
/// </summary>
public static class UnitySourceRules
{
    // [ScriptedImporter(version, "ext")] or [ScriptedImporter(version, new[] { "a", "b" })]: the extension strings.
    static readonly Regex ImporterAttribute = new(@"\[ScriptedImporter\(\s*\d+\s*,\s*(?:new\s*(?:string)?\s*\[\]\s*\{(?<list>[^}]*)\}|(?<one>""[^""]*""))", RegexOptions.Compiled);

    /// <summary>Adds a problem for every rule broken under <paramref name="root"/>.</summary>
    public static void Check(string root, List<string> problems)
    {
        CheckImporterExtensions(root, problems);
        CheckEditorOnlyCalls(root, problems);
        CheckAssetUndo(root, problems);
        CheckStreamBindings(root, problems);
    }

    /// <summary>
    /// Unity keeps every <c>Animator.BindStreamTransform</c> binding until the Animator is rebound
    /// (AnimatorJobExtensions.bindings.cs), so the player binds each Transform once per enable through one cached call
    /// (StyleJobBinder.BindOnce); a second call site (the root-height bone had one) piles bindings up on every rebuild.
    /// </summary>
    static void CheckStreamBindings(string root, List<string> problems)
    {
        string dir = Path.Combine(root, "Runtime", "Unity");
        if (!Directory.Exists(dir)) return;
        var sites = SourcesUnder(dir)
            .SelectMany(file => File.ReadAllLines(file).Select((line, i) => (file, line: line.Trim(), i)))
            .Where(x => x.line.Contains(".BindStreamTransform(", StringComparison.Ordinal) && !x.line.StartsWith("//", StringComparison.Ordinal))
            .ToList();
        if (sites.Count > 1)
            foreach (var (file, _, i) in sites)
                problems.Add($"{Relative(root, file)}:{i + 1}: BindStreamTransform outside the one cached call (StyleJobBinder.BindOnce)");
    }

    /// <summary>
    /// Before Unity 6000.3 a scripted importer is matched on a file's last extension only, so an extension with a
    /// period ("sfset.json") is never picked there; a leading period is not allowed at all (ScriptedImporterAttribute docs).
    /// </summary>
    static void CheckImporterExtensions(string root, List<string> problems)
    {
        string editor = Path.Combine(root, "Editor");
        if (!Directory.Exists(editor)) return;
        foreach (string file in SourcesUnder(editor))
            foreach (Match m in ImporterAttribute.Matches(File.ReadAllText(file)))
            {
                string list = m.Groups["list"].Success ? m.Groups["list"].Value : m.Groups["one"].Value;
                foreach (Match ext in Regex.Matches(list, "\"([^\"]*)\""))
                    if (ext.Groups[1].Value.Contains('.'))
                        problems.Add($"{Relative(root, file)}: importer extension \"{ext.Groups[1].Value}\" has a period; Unity before 6000.3 never picks it");
            }
    }

    /// <summary>
    /// Code that also runs in players (Runtime/Unity, Tests/Runtime) calls <c>AnimationClip.SetCurve</c> only under
    /// <c>#if UNITY_EDITOR</c>: "SetCurve will only work at runtime for legacy animation clips; for non-legacy
    /// AnimationClips it is an editor-only function" (Scripting API).
    /// </summary>
    static void CheckEditorOnlyCalls(string root, List<string> problems)
    {
        foreach (string top in new[] { "Runtime/Unity", "Tests/Runtime" })
        {
            string dir = Path.Combine(root, top);
            if (!Directory.Exists(dir)) continue;
            foreach (string file in SourcesUnder(dir))
            {
                var editorOnly = new Stack<bool>();
                string[] lines = File.ReadAllLines(file);
                for (int i = 0; i < lines.Length; i++)
                {
                    string line = lines[i].Trim();
                    if (line.StartsWith("#if", StringComparison.Ordinal)) editorOnly.Push(line.Contains("UNITY_EDITOR") && !line.Contains("!UNITY_EDITOR"));
                    else if (line.StartsWith("#else", StringComparison.Ordinal) || line.StartsWith("#elif", StringComparison.Ordinal)) { if (editorOnly.Count > 0) { editorOnly.Pop(); editorOnly.Push(false); } }
                    else if (line.StartsWith("#endif", StringComparison.Ordinal)) { if (editorOnly.Count > 0) editorOnly.Pop(); }
                    else if (line.Contains(".SetCurve(") && !line.StartsWith("//", StringComparison.Ordinal) && !line.StartsWith("///", StringComparison.Ordinal) && !editorOnly.Contains(true))
                        problems.Add($"{Relative(root, file)}:{i + 1}: AnimationClip.SetCurve outside #if UNITY_EDITOR (editor-only for non-legacy clips; players fail)");
                }
            }
        }
    }

    /// <summary>
    /// <c>Undo.RegisterCreatedObjectUndo</c> is for scene objects ("the undo process destroys objects in the same way as
    /// Object.Destroy"): on an asset just written with <c>AssetDatabase.CreateAsset</c> an undo destroys the object and
    /// leaves its file. Editor code that creates assets uses the AssetDatabase alone.
    /// </summary>
    static void CheckAssetUndo(string root, List<string> problems)
    {
        string editor = Path.Combine(root, "Editor");
        if (!Directory.Exists(editor)) return;
        foreach (string file in SourcesUnder(editor))
        {
            string text = File.ReadAllText(file);
            if (text.Contains("AssetDatabase.CreateAsset(", StringComparison.Ordinal) && text.Contains("Undo.RegisterCreatedObjectUndo(", StringComparison.Ordinal))
                problems.Add($"{Relative(root, file)}: Undo.RegisterCreatedObjectUndo beside AssetDatabase.CreateAsset (an undo would leave the asset file on disk)");
        }
    }

    static IEnumerable<string> SourcesUnder(string dir) =>
        Directory.EnumerateFiles(dir, "*.cs", SearchOption.AllDirectories).OrderBy(f => f, StringComparer.Ordinal);

    static string Relative(string root, string file) => Path.GetRelativePath(root, file).Replace('\\', '/');
}

using System;
using System.IO;
using System.Linq;
using NUnit.Framework;

namespace MotionStyle.Cli.Tests.PackageTree;

public class PackageTreeTests
{
    [Test]
    public void TheRepositoryTree_IsAValidUnityPackage()
    {
        var problems = PackageTreeCheck.Check(Repo.Root);
        Assert.That(problems, Is.Empty, string.Join("\n", problems));
    }

    [Test]
    public void RemovingAMetaFile_IsCaught()
    {
        string copy = CopyTree();
        try
        {
            File.Delete(Path.Combine(copy, "Runtime", "Core", "Motion", "BvhReader.cs.meta"));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems, Has.Some.Contains("no .meta for Runtime/Core/Motion/BvhReader.cs"));
        }
        finally { Directory.Delete(copy, true); }
    }

    [Test]
    public void ADuplicateGuid_AndAnUncoveredScript_AreCaught()
    {
        string copy = CopyTree();
        try
        {
            File.Copy(Path.Combine(copy, "Runtime", "Core", "Motion", "BvhReader.cs.meta"), Path.Combine(copy, "Runtime", "Core", "Motion", "BvhWriter.cs.meta"), true);
            Directory.CreateDirectory(Path.Combine(copy, "Editor2"));
            File.WriteAllText(Path.Combine(copy, "Tests", "Stray.cs"), "");
            File.Delete(Path.Combine(copy, "Tests", "Core", "MotionStyle.Core.Tests.asmdef"));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems, Has.Some.Contains("repeats the guid"));
            Assert.That(problems, Has.Some.Contains("not covered by any .asmdef"));
        }
        finally { Directory.Delete(copy, true); }
    }

    [Test]
    public void APackagesPathWithoutMeta_IsCaught()
    {
        // A git install is immutable: Unity warns once for each such path (and for the folder itself).
        string copy = CopyTree();
        try
        {
            File.Delete(Path.Combine(copy, "Packages.meta"));
            File.Delete(Path.Combine(copy, "Packages", "MotionStyle.Cli", "Program.cs.meta"));
            File.Delete(Path.Combine(copy, "Packages", "scripts.meta"));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems, Has.Some.EqualTo("no .meta for Packages"));
            Assert.That(problems, Has.Some.EqualTo("no .meta for Packages/MotionStyle.Cli/Program.cs"));
            Assert.That(problems, Has.Some.EqualTo("no .meta for Packages/scripts"));
            Assert.That(problems, Has.Count.EqualTo(3), string.Join("\n", problems));
        }
        finally { Directory.Delete(copy, true); }
    }

    [Test]
    public void BuildOutputUnderPackages_AndACompilablePackagesAsmdef_AreCaught()
    {
        string copy = CopyTree();
        try
        {
            Directory.CreateDirectory(Path.Combine(copy, "Packages", "MotionStyle.Core", "obj"));
            string asmdef = Path.Combine(copy, "Packages", "MotionStyle.DotNetBuildOnly.asmdef");
            File.WriteAllText(asmdef, File.ReadAllText(asmdef).Replace("\"MOTIONSTYLE_NEVER_DEFINED_DOTNET_BUILD_ONLY\"", ""));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems, Has.Some.EqualTo("build output folder Packages/MotionStyle.Core/obj where Unity looks"));
            Assert.That(problems, Has.Some.StartsWith("Packages/MotionStyle.DotNetBuildOnly.asmdef must carry a define constraint"));
        }
        finally { Directory.Delete(copy, true); }
    }

    [Test]
    public void AnImporterExtensionWithAPeriod_IsCaught()
    {
        string copy = CopyTree();
        try
        {
            string importer = Path.Combine(copy, "Editor", "Import", "SfSetImporter.cs");
            string text = File.ReadAllText(importer);
            Assert.That(text, Does.Contain("[ScriptedImporter(1, \"sfset\")]"));
            File.WriteAllText(importer, text.Replace("[ScriptedImporter(1, \"sfset\")]", "[ScriptedImporter(1, new[] { \"sfset\", \"sfset.json\" })]"));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems, Is.EqualTo(new[] { "Editor/Import/SfSetImporter.cs: importer extension \"sfset.json\" has a period; Unity before 6000.3 never picks it" }));
        }
        finally { Directory.Delete(copy, true); }
    }

    [Test]
    public void ARuntimeSetCurveOutsideUnityEditor_IsCaught()
    {
        string copy = CopyTree();
        try
        {
            string assets = Path.Combine(copy, "Tests", "Runtime", "TestClipAssets.cs");
            string text = File.ReadAllText(assets);
            File.WriteAllText(assets, text.Replace("        public void Cleanup()\n        {", "        public void Cleanup()\n        {\n            new AnimationClip().SetCurve(\"\", typeof(Transform), \"x\", null);"));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems, Has.Count.EqualTo(1), string.Join("\n", problems));
            Assert.That(problems[0], Does.StartWith("Tests/Runtime/TestClipAssets.cs:").And.Contains("SetCurve outside #if UNITY_EDITOR"));
        }
        finally { Directory.Delete(copy, true); }
    }

    [Test]
    public void UndoRegisteringACreatedAsset_IsCaught()
    {
        string copy = CopyTree();
        try
        {
            string baker = Path.Combine(copy, "Editor", "StyledClip", "StyledClipBaker.cs");
            string text = File.ReadAllText(baker);
            Assert.That(text, Does.Contain("AssetDatabase.CreateAsset(clip, path);"));
            File.WriteAllText(baker, text.Replace("AssetDatabase.CreateAsset(clip, path);", "AssetDatabase.CreateAsset(clip, path);\n            Undo.RegisterCreatedObjectUndo(clip, \"Bake\");"));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems, Is.EqualTo(new[] { "Editor/StyledClip/StyledClipBaker.cs: Undo.RegisterCreatedObjectUndo beside AssetDatabase.CreateAsset (an undo would leave the asset file on disk)" }));
        }
        finally { Directory.Delete(copy, true); }
    }

    [Test]
    public void AWrongImporter_AMissingSampleMeta_AndAPlayerPlugin_AreCaught()
    {
        // The 2026-12-21 review: .yaml metas declared DefaultImporter (Unity imports .yaml as a TextAsset), Samples~ had no
        // metas, and a plugin meta enabled for Any platform puts the DLL into every player build.
        string copy = CopyTree();
        try
        {
            string yaml = Path.Combine(copy, "Packages", "deploy", "k8s-merge-job.yaml.meta");
            File.WriteAllText(yaml, File.ReadAllText(yaml).Replace("TextScriptImporter:", "DefaultImporter:"));
            File.Delete(Path.Combine(copy, "Samples~", "NpcWalkStyling", "Styles", "walk_elderly.sfset.meta"));
            string plugin = Path.Combine(copy, "Editor", "Authoring", "Plugins", "MotionStyle.MathNet.Numerics.dll.meta");
            File.WriteAllText(plugin, File.ReadAllText(plugin).Replace("      Any: \n    second:\n      enabled: 0", "      Any: \n    second:\n      enabled: 1"));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems, Has.Some.EqualTo("Packages/deploy/k8s-merge-job.yaml.meta does not declare TextScriptImporter (what Unity imports it with)"));
            Assert.That(problems, Has.Some.EqualTo("no .meta for Samples~/NpcWalkStyling/Styles/walk_elderly.sfset"));
            Assert.That(problems, Has.Some.StartsWith("Editor/Authoring/Plugins/MotionStyle.MathNet.Numerics.dll.meta: the plugin must be Editor-only"));
            Assert.That(problems, Has.Count.EqualTo(3), string.Join("\n", problems));
        }
        finally { Directory.Delete(copy, true); }
    }

    [Test]
    public void TheVendoredMathNet_IsTheNuGetAssemblyRenamed()
    {
        // Renamed so that a project with its own MathNet.Numerics.dll (UnityNuGet, NuGetForUnity) still compiles and loads
        // its own: Unity groups precompiled assemblies by file name, Mono binds an unsigned assembly by its simple name.
        string path = Path.Combine(Repo.Root, PackageTreeCheck.EditorPlugins[0]);
        System.Reflection.AssemblyName name = System.Reflection.AssemblyName.GetAssemblyName(path);
        Assert.That(name.Name, Is.EqualTo("MotionStyle.MathNet.Numerics"));
        Assert.That(name.Version, Is.EqualTo(new Version(5, 0, 0, 0)), "MathNet.Numerics 5.0.0, the version the .NET build restores");
        Assert.That(File.Exists(Path.ChangeExtension(path, null) + ".LICENSE.md"), "its MIT licence ships beside it");
        // The same code as the package's DLL the .NET build references (MathNet.Numerics 5.0.0, netstandard2.0, restored):
        // every type definition and method body count equal; only the names differ.
        string nuget = Path.Combine(Environment.GetEnvironmentVariable("NUGET_PACKAGES") ?? Path.Combine(Environment.GetFolderPath(Environment.SpecialFolder.UserProfile), ".nuget", "packages"),
            "mathnet.numerics", "5.0.0", "lib", "netstandard2.0", "MathNet.Numerics.dll");
        if (!File.Exists(nuget)) Assert.Inconclusive($"{nuget} is not restored here; the content comparison is skipped");
        Assert.That(Shape(path), Is.EqualTo(Shape(nuget)));
    }

    static (int types, int methods, string mvid) Shape(string dll)
    {
        using var pe = new System.Reflection.PortableExecutable.PEReader(File.OpenRead(dll));
        System.Reflection.Metadata.MetadataReader md = System.Reflection.Metadata.PEReaderExtensions.GetMetadataReader(pe);
        return (md.TypeDefinitions.Count, md.MethodDefinitions.Count, md.GetGuid(md.GetModuleDefinition().Mvid).ToString());
    }

    [Test]
    public void ASecondStreamBindingCallSite_IsCaught()
    {
        // The review's A5: the root-height bone was bound with its own BindStreamTransform call on every rebuild.
        string copy = CopyTree();
        try
        {
            string binder = Path.Combine(copy, "Runtime", "Unity", "Internal", "StyleJobBinder.cs");
            File.WriteAllText(binder, File.ReadAllText(binder).Replace("HeightBone = rig.HeightBone != null ? BindOnce(animator, rig.HeightBone) : default,",
                "HeightBone = rig.HeightBone != null ? animator.BindStreamTransform(rig.HeightBone) : default,"));
            var problems = PackageTreeCheck.Check(copy);
            Assert.That(problems.Count(p => p.Contains("BindStreamTransform outside the one cached call")), Is.EqualTo(2), string.Join("\n", problems));
        }
        finally { Directory.Delete(copy, true); }
    }

    static string CopyTree()
    {
        string dest = Path.Combine(Path.GetTempPath(), "motionstyle-tree-" + Guid.NewGuid().ToString("N"));
        foreach (string top in new[] { "Runtime", "Editor", "Tests", "Packages", "Samples~" })
            CopyDir(Path.Combine(Repo.Root, top), Path.Combine(dest, top));
        foreach (string f in Directory.GetFiles(Repo.Root).Where(f => !Path.GetFileName(f).StartsWith('.')))
            File.Copy(f, Path.Combine(dest, Path.GetFileName(f)));
        return dest;
    }

    static void CopyDir(string from, string to)
    {
        if (Path.GetFileName(from) is "bin" or "obj" or "TestResults") return; // local output a git install never has
        Directory.CreateDirectory(to);
        foreach (string f in Directory.GetFiles(from)) File.Copy(f, Path.Combine(to, Path.GetFileName(f)));
        foreach (string d in Directory.GetDirectories(from)) CopyDir(d, Path.Combine(to, Path.GetFileName(d)));
    }
}

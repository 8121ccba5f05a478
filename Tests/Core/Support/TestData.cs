#nullable enable
using System;
using System.IO;
using NUnit.Framework;

namespace MotionStyle.Core.Tests
{
    /// <summary>Finds the clips shipped with the package and, where it exists, the larger shared corpus.</summary>
    public static class TestData
    {
        static string? _packageRoot;

        /// <summary>The package root (the folder holding package.json), found by walking up from the test assembly.</summary>
        public static string PackageRoot => _packageRoot ??= FindPackageRoot();

        /// <summary>Path of a clip shipped in Samples~/NpcWalkStyling/Clips, e.g. "dataset-2_walk_normal_001.bvh".</summary>
        public static string SampleClip(string fileName) =>
            Path.Combine(PackageRoot, "Samples~", "NpcWalkStyling", "Clips", fileName);

        /// <summary>The shared corpus folder (../shared/data beside the repository), or null where it does not exist.</summary>
        public static string? SharedDataOrNull
        {
            get
            {
                string? fromEnv = Environment.GetEnvironmentVariable("MOTIONSTYLE_SHARED_DATA");
                if (!string.IsNullOrEmpty(fromEnv) && Directory.Exists(fromEnv)) return fromEnv;
                string candidate = Path.GetFullPath(Path.Combine(PackageRoot, "..", "shared", "data"));
                return Directory.Exists(candidate) ? candidate : null;
            }
        }

        /// <summary>The shared corpus folder; marks the test as skipped where it does not exist.</summary>
        public static string RequireSharedData()
        {
            string? dir = SharedDataOrNull;
            if (dir == null) Assert.Ignore("The shared corpus (../shared/data) is not present on this machine.");
            return dir!;
        }

        /// <summary>The package's name in package.json and in Unity's virtual <c>Packages/</c> path.</summary>
        internal const string PackageName = "com.motionstyle.features";

        static string FindPackageRoot() =>
            FindPackageRoot(Path.GetFullPath, TestContext.CurrentContext.TestDirectory, Directory.GetCurrentDirectory());

        /// <summary>
        /// The package root: first the virtual path "Packages/com.motionstyle.features" through <paramref name="fullPath"/>,
        /// then walking up from each of <paramref name="walkStarts"/>. In Unity the working directory is the project root and
        /// <c>Path.GetFullPath</c> resolves the virtual path to wherever the package lives, including a git or registry
        /// install in Library/PackageCache/ (Manual, "Resolving absolute paths"), which no walk from
        /// Library/ScriptAssemblies would reach; under dotnet test the walk from the test assembly finds the repository.
        /// </summary>
        internal static string FindPackageRoot(Func<string, string> fullPath, params string[] walkStarts)
        {
            string resolved = fullPath("Packages/" + PackageName);
            if (IsThePackage(resolved)) return resolved;
            foreach (string start in walkStarts)
            {
                var dir = new DirectoryInfo(start);
                while (dir != null)
                {
                    if (IsThePackage(dir.FullName)) return dir.FullName;
                    string embedded = Path.Combine(dir.FullName, "Packages", PackageName);
                    if (IsThePackage(embedded)) return embedded;
                    dir = dir.Parent;
                }
            }
            throw new DirectoryNotFoundException($"Cannot find the {PackageName} package root: neither Packages/{PackageName} nor above {string.Join(", ", walkStarts)}.");
        }

        static bool IsThePackage(string dir)
        {
            string manifest = Path.Combine(dir, "package.json");
            return File.Exists(manifest) && File.ReadAllText(manifest).Contains("\"" + PackageName + "\"");
        }
    }
}

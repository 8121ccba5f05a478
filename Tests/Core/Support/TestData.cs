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

        static string FindPackageRoot()
        {
            foreach (string start in new[] { TestContext.CurrentContext.TestDirectory, Directory.GetCurrentDirectory() })
            {
                var dir = new DirectoryInfo(start);
                while (dir != null)
                {
                    string manifest = Path.Combine(dir.FullName, "package.json");
                    if (File.Exists(manifest) && File.ReadAllText(manifest).Contains("\"com.motionstyle.features\""))
                        return dir.FullName;
                    string embedded = Path.Combine(dir.FullName, "Packages", "com.motionstyle.features");
                    if (File.Exists(Path.Combine(embedded, "package.json"))) return embedded;
                    dir = dir.Parent;
                }
            }
            throw new DirectoryNotFoundException("Cannot find the com.motionstyle.features package root above the test directory.");
        }
    }
}

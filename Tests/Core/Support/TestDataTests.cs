#nullable enable
using System;
using System.IO;
using NUnit.Framework;

namespace MotionStyle.Core.Tests
{
    public class TestDataTests
    {
        [Test]
        public void PackageRoot_ComesFromTheVirtualPackagesPath_BeforeAnyWalk()
        {
            // A project whose Packages/com.motionstyle.features resolves somewhere no walk from the test folder reaches,
            // as a git install in Library/PackageCache/ does in Unity.
            string project = Path.Combine(Path.GetTempPath(), "motionstyle-project-" + Guid.NewGuid().ToString("N"));
            string cache = Path.Combine(project, "Library", "PackageCache", TestData.PackageName + "@1a2b3c");
            try
            {
                Directory.CreateDirectory(cache);
                File.WriteAllText(Path.Combine(cache, "package.json"), "{ \"name\": \"" + TestData.PackageName + "\" }");
                string? asked = null;
                string root = TestData.FindPackageRoot(p => { asked = p; return cache; }, Path.Combine(project, "Library", "ScriptAssemblies"));
                Assert.AreEqual("Packages/com.motionstyle.features", asked);
                Assert.AreEqual(cache, root);
            }
            finally { Directory.Delete(project, true); }
        }

        [Test]
        public void PackageRoot_FallsBackToTheWalk_WhereThePackagesPathIsNotThePackage()
        {
            string inside = Path.Combine(TestData.PackageRoot, "Runtime", "Core", "Motion");
            string root = TestData.FindPackageRoot(p => Path.Combine(Path.GetTempPath(), "no-such-project", p), inside);
            Assert.AreEqual(Path.GetFullPath(TestData.PackageRoot), Path.GetFullPath(root));
            Assert.That(File.Exists(Path.Combine(root, "Runtime", "Core", "MotionStyle.Core.asmdef")), root);
        }
    }
}

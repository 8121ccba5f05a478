#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.AssetWriting;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.AssetWriting
{
    public class AssetNamingTests
    {
        static Func<string, bool> Existing(params string[] paths)
        {
            var set = new HashSet<string>(paths, StringComparer.OrdinalIgnoreCase);
            return set.Contains;
        }

        [Test]
        public void StyleSetPath_IsNamedAfterTheClip()
        {
            Assert.AreEqual("Assets/Styles/Sad Walk.sfset.asset", AssetNaming.StyleSetPath("Assets/Styles", "Sad Walk", Existing()));
        }

        [Test]
        public void StyleSetPath_AddsTheFirstFreeSuffix_WhenTaken()
        {
            var taken = Existing("Assets/Styles/Sad Walk.sfset.asset", "Assets/Styles/Sad Walk 1.sfset.asset");
            Assert.AreEqual("Assets/Styles/Sad Walk 2.sfset.asset", AssetNaming.StyleSetPath("Assets/Styles", "Sad Walk", taken));
        }

        [Test]
        public void StyleSetPath_ComparesCaseInsensitively_ThroughThePredicate()
        {
            var taken = Existing("assets/styles/sad walk.sfset.asset");
            Assert.AreEqual("Assets/Styles/Sad Walk 1.sfset.asset", AssetNaming.StyleSetPath("Assets/Styles/", "Sad Walk", taken));
        }

        [Test]
        public void UniquePath_GivesUp_WhenEverySuffixIsTaken()
        {
            Assert.Throws<InvalidOperationException>(() => AssetNaming.UniquePath("Assets", "x", ".asset", _ => true));
        }

        [TestCase("Walk: sad/tired?", "Walk_ sad_tired_")]
        [TestCase("  .hidden. ", "hidden")]
        [TestCase("", "Unnamed")]
        [TestCase(null, "Unnamed")]
        [TestCase("a\tb", "a_b")]
        public void FileNames_AreSanitized(string? name, string expected)
        {
            Assert.AreEqual(expected, AssetNaming.SanitizeFileName(name));
        }

        [TestCase("Assets\\Styles\\", "Assets/Styles")]
        [TestCase("Assets//Styles", "Assets/Styles")]
        [TestCase(" Assets/Out ", "Assets/Out")]
        public void Folders_AreNormalized(string folder, string expected)
        {
            Assert.AreEqual(expected, AssetNaming.NormalizeFolder(folder));
        }

        [TestCase("/abs/path")]
        [TestCase("C:/Project/Assets")]
        [TestCase("Assets/../Library")]
        [TestCase("  ")]
        public void Folders_OutsideTheProject_AreRejected(string folder)
        {
            Assert.Throws<ArgumentException>(() => AssetNaming.NormalizeFolder(folder));
        }

        [Test]
        public void Reservations_KeepTwoClipsOfOneName_Apart_BeforeEitherIsWritten()
        {
            var r = new AssetPathReservations(Existing("Assets/Out/Walk.sfset.asset"));
            Assert.AreEqual("Assets/Out/Walk 1.sfset.asset", r.ReserveStyleSet("Assets/Out", "Walk"));
            Assert.AreEqual("Assets/Out/Walk 2.sfset.asset", r.ReserveStyleSet("Assets/Out", "Walk"));
            Assert.AreEqual("Assets/Out/Run.sfset.asset", r.ReserveStyleSet("Assets/Out", "Run"));
            Assert.AreEqual(3, r.Count);
        }

        [Test]
        public void OverwritingReservation_ReusesTheExistingName_ButNotTwiceInOneRun()
        {
            var r = new AssetPathReservations(Existing("Assets/Out/Walk.sfset.asset"));
            Assert.AreEqual("Assets/Out/Walk.sfset.asset", r.ReserveStyleSetOverwriting("Assets/Out", "Walk"));
            Assert.AreEqual("Assets/Out/Walk 1.sfset.asset", r.ReserveStyleSetOverwriting("Assets/Out", "Walk"));
        }

        [Test]
        public void BakedClipPath_NamesNeutralAndStyle()
        {
            Assert.AreEqual("Assets/Baked/Walk (Sad).anim", AssetNaming.BakedClipPath("Assets/Baked", "Walk", "Sad", Existing()));
        }

        [TestCase("Assets/Styles/Sad Walk.sfset.asset", "Sad Walk")]
        [TestCase("Assets/Styles/Sad Walk.sfset.json", "Sad Walk")]
        [TestCase("Assets\\Styles\\Proud.asset", "Proud")]
        [TestCase("Proud", "Proud")]
        [TestCase("Sad Walk.sfset", "Sad Walk")]
        public void StyleName_ComesFromTheFileName(string path, string expected)
        {
            Assert.AreEqual(expected, AssetNaming.StyleNameOf(path));
        }

        [TestCase("Assets", true)]
        [TestCase("Assets/Styles", true)]
        [TestCase("Assets2/Styles", false)]
        [TestCase("Packages/com.x", false)]
        public void UnderAssets_IsDetected(string path, bool expected)
        {
            Assert.AreEqual(expected, AssetNaming.IsUnderAssets(path));
        }
    }
}

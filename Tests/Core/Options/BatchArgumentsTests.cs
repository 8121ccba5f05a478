using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Options;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Options
{
    public class BatchArgumentsTests
    {
        static readonly string[] Required =
        {
            "-styleFolder", "Assets/Mocap/Styled", "-neutralFolder", "Assets/Mocap/Neutral", "-outputFolder", "Assets/Styles",
        };

        static string[] With(params string[] extra)
        {
            var all = new string[Required.Length + extra.Length];
            Required.CopyTo(all, 0);
            extra.CopyTo(all, Required.Length);
            return all;
        }

        [Test]
        public void UnityCommandLine_IsParsed_SkippingUnitysOwnArguments()
        {
            string[] line =
            {
                "/Applications/Unity/Hub/Editor/2021.3.45f1/Unity.app/Contents/MacOS/Unity",
                "-batchmode", "-nographics", "-quit", "-projectPath", "/work/project", "-logFile", "-",
                "-executeMethod", "MotionStyle.Editor.BatchConverter.RunFromCommandLine",
                "-styleFolder", "Assets\\Mocap\\Styled\\", "-neutralFolder", "Assets/Mocap/Neutral", "-outputFolder", "Assets/Styles",
                "-force-gles", "-recursive", "-summary", "Logs/styles.json",
            };
            BatchArguments a = BatchArguments.Parse(line);
            Assert.AreEqual("Assets/Mocap/Styled", a.StyleFolder);
            Assert.AreEqual("Assets/Mocap/Neutral", a.NeutralFolder);
            Assert.AreEqual("Assets/Styles", a.OutputFolder);
            Assert.That(a.Recursive, Is.True);
            Assert.That(a.Overwrite, Is.False);
            Assert.AreEqual("Logs/styles.json", a.SummaryPath);
            Assert.AreEqual(RigType.Auto, a.Settings.Rig);
            Assert.That(a.Settings.Weights.SameAs(BodyPartWeights.Gait()), Is.True);
        }

        [TestCase("-styleFolder")]
        [TestCase("-neutralFolder")]
        [TestCase("-outputFolder")]
        public void MissingRequiredFolder_IsNamed(string missing)
        {
            var args = new System.Collections.Generic.List<string>(Required);
            int i = args.IndexOf(missing);
            args.RemoveRange(i, 2);
            var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(args));
            Assert.AreEqual(missing, e!.Argument);
            StringAssert.StartsWith("Missing " + missing, e.Message);
        }

        [Test]
        public void MisspeltOption_IsAnError_WithASuggestion()
        {
            var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(With("-outputFoler", "Assets/X")));
            StringAssert.Contains("Unknown argument '-outputFoler'", e!.Message);
            StringAssert.Contains("did you mean -outputFolder?", e.Message);
        }

        [Test]
        public void UnknownArguments_AreSkipped_WhenAllowed()
        {
            BatchArguments a = BatchArguments.Parse(With("-myPipelineFlag", "-allowUnknownArgs"));
            Assert.AreEqual("Assets/Styles", a.OutputFolder);
        }

        [Test]
        public void ArgumentsOfUnityAndOtherTools_AreSkipped_ValuesIncluded_WithoutATableOfThem()
        {
            // Unity's documented editor arguments (2021.3-6000 command line reference, the table this parser used to keep)
            // and one it may add later: none is within a typo of an option of ours, so all are skipped with their values.
            string[] unity =
            {
                "-batchmode", "-quit", "-nographics", "-silent-crashes", "-accept-apiupdate", "-disable-assembly-updater", "-noUpm",
                "-ignorecompilererrors", "-timestamps", "-runTests", "-returnlicense", "-createManualActivationFile", "-releaseCodeOptimization",
                "-debugCodeOptimization", "-enableCodeCoverage", "-deepprofiling", "-profiler-enable", "-disableManagedDebugger",
                "-upmNoDefaultPackages", "-EnableCacheServer", "-cacheServerWaitForUploadCompletion", "-adb2", "-forgetProjectPath",
                "-nolog", "-skipMissingProjectID", "-skipMissingUPID", "-automated", "-no-stereo-rendering", "-force-gles",
                "-projectPath", "P", "-executeMethod", "M", "-buildTarget", "Linux64", "-username", "u", "-password", "p", "-serial", "s",
                "-cacheServerEndpoint", "e", "-stackTraceLogType", "Full", "-testPlatform", "EditMode", "-testResults", "r.xml",
                "-testFilter", "f", "-testCategory", "c", "-importPackage", "x.unitypackage", "-upmLogFile", "l", "-coverageResultsPath", "c",
                "-job-worker-count", "2", "-gc-helper-count", "2", "-openfile", "o", "-vcsMode", "v", "-hubIPC", "-hubSessionId", "h",
                "-buildTargetGroup", "g", "-activeBuildProfile", "b", "-executeMethodArgs", "a", "-logFile", "-",
                "-someFutureUnityFlag", "value", "-screen-width", "800",
            };
            BatchArguments a = BatchArguments.Parse(With(unity));
            Assert.AreEqual("Assets/Styles", a.OutputFolder);
            Assert.AreEqual("Assets/Mocap/Styled", BatchArguments.Parse(new[] { "-batchmode", "-styleFolder", "Assets/Mocap/Styled", "B",
                "-neutralFolder", "Assets/N", "-outputFolder", "Assets/S" }).StyleFolder, "a stray value is another tool's and skipped");
        }

        [TestCase("-rigs")]
        [TestCase("-sumary")]
        [TestCase("-styleFolders")]
        public void AnOptionWithinATypoOfOurs_IsAnError(string typo)
        {
            var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(With(typo, "x")));
            StringAssert.Contains($"Unknown argument '{typo}'", e!.Message);
            StringAssert.Contains("did you mean", e.Message);
        }

        [Test]
        public void OptionWithoutItsValue_IsAnError()
        {
            var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(new[] { "-styleFolder", "-neutralFolder", "Assets/N" }));
            Assert.AreEqual("-styleFolder", e!.Argument);
            StringAssert.Contains("needs a value", e.Message);
        }

        [Test]
        public void RepeatedOption_IsAnError()
        {
            var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(With("-styleFolder", "Assets/Other")));
            StringAssert.Contains("given twice", e!.Message);
        }

        [Test]
        public void OutputOutsideAssets_IsAnError()
        {
            var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(new[]
                { "-styleFolder", "Assets/S", "-neutralFolder", "Assets/N", "-outputFolder", "Packages/com.x/Styles" }));
            Assert.AreEqual("-outputFolder", e!.Argument);
        }

        [Test]
        public void Settings_AreParsed_CaseInsensitively()
        {
            BatchArguments a = BatchArguments.Parse(With("-RIG", "Generic", "-weights", "uniform", "-omegaMode", "SEQUENCE",
                "-alignment", "cotw", "-analysisRate", "30", "-cotwSegment", "15", "-cotwSlack", "3", "-overwrite"));
            Assert.AreEqual(RigType.Generic, a.Settings.Rig);
            Assert.That(a.Settings.Weights.SameAs(BodyPartWeights.Uniform()), Is.True);
            Assert.AreEqual(OmegaMode.Sequence, a.Settings.OmegaMode);
            Assert.AreEqual(AlignmentMode.Cotw, a.Settings.Alignment);
            Assert.AreEqual(30.0, a.Settings.AnalysisRateHz, 0.0);
            Assert.AreEqual(15, a.Settings.CotwSegmentFrames);
            Assert.AreEqual(3, a.Settings.CotwSlackFrames);
            Assert.That(a.Overwrite, Is.True);
            var options = a.Settings.ToExtractionOptions();
            Assert.AreEqual(15, options.Cotw.SegmentLengthFrames);
            Assert.AreEqual(30.0, options.AnalysisFrameRate, 0.0);
        }

        [TestCase("-rig", "biped", "-rig 'biped' is not one of: auto, humanoid, generic.")]
        [TestCase("-analysisRate", "fast", "-analysisRate needs a rate in Hz")]
        [TestCase("-analysisRate", "5000", "-analysisRate:")]
        [TestCase("-cotwSegment", "x", "Give -cotwSegment and -cotwSlack together")]
        public void BadValues_AreExplained(string option, string value, string expected)
        {
            var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(With(option, value)));
            StringAssert.Contains(expected, e!.Message);
        }

        [Test]
        public void CotwSegmentShorterThanSlackPlusFour_IsRejected()
        {
            var e = Assert.Throws<BatchArgumentException>(() => BatchArguments.Parse(With("-cotwSegment", "5", "-cotwSlack", "3")));
            Assert.AreEqual("-cotwSegment", e!.Argument);
        }

        [Test]
        public void Usage_ListsEveryRequiredOption()
        {
            StringAssert.Contains("-styleFolder", BatchArguments.Usage);
            StringAssert.Contains("-neutralFolder", BatchArguments.Usage);
            StringAssert.Contains("-outputFolder", BatchArguments.Usage);
        }
    }
}

// A minimal NUnit 3 runner (what NUnitLite does, through the framework's own NUnitTestAssemblyRunner), so the Core
// tests run under Mono without the console runner or the test adapter. Prints one line per test that did not pass,
// closes with "N passed, N failed, N skipped", and writes a .trx whose Counters the CI summary adds up.
// From ../shared/tools/mono-bench/nunitrunner (MIT), the harness of the 2026-12-21 Mono review.
// Usage: MotionStyle.MonoTestRunner TESTS.dll [--trx FILE] [--where FULLNAME-PREFIX]
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Security;
using NUnit.Framework.Api;
using NUnit.Framework.Interfaces;
using NUnit.Framework.Internal;

static class Runner
{
    sealed class Listener : ITestListener
    {
        public int Passed, Failed, Skipped, Other;
        public readonly List<string> Lines = new List<string>();
        public readonly List<KeyValuePair<double, string>> Durations = new List<KeyValuePair<double, string>>();
        public readonly List<string[]> NotPassed = new List<string[]>(); // name, trx outcome, message
        public void TestStarted(ITest test) { }
        public void TestOutput(TestOutput output) { }
        public void SendMessage(TestMessage message) { }

        public void TestFinished(ITestResult r)
        {
            if (r.Test.IsSuite)
            {
                // A fixture whose setup failed reports it here; its children are reported one by one too.
                if (r.ResultState.Status == TestStatus.Failed && r.ResultState.Site == FailureSite.SetUp)
                    Lines.Add("FIXTURE-SETUP-FAILED\t" + r.FullName + "\t" + OneLine(r.Message));
                return;
            }
            Durations.Add(new KeyValuePair<double, string>(r.Duration, r.FullName));
            switch (r.ResultState.Status)
            {
                case TestStatus.Passed: Passed++; break;
                case TestStatus.Failed:
                    Failed++;
                    NotPassed.Add(new[] { r.FullName, "Failed", r.Message ?? "" });
                    Lines.Add("FAIL\t" + r.FullName + "\t" + r.ResultState + "\t" + OneLine(r.Message) + "\n    at " + FirstFrames(r.StackTrace));
                    break;
                case TestStatus.Skipped: Skipped++; NotPassed.Add(new[] { r.FullName, "NotExecuted", r.Message ?? "" }); Lines.Add("SKIP\t" + r.FullName + "\t" + OneLine(r.Message)); break;
                default: Other++; Lines.Add(r.ResultState.Status.ToString().ToUpperInvariant() + "\t" + r.FullName + "\t" + OneLine(r.Message)); break;
            }
        }

        static string OneLine(string s) => (s ?? "").Replace("\r", "").Replace("\n", " | ").Trim();

        static string FirstFrames(string s) => string.Join(" <- ", (s ?? "").Split('\n').Select(x => x.Trim()).Where(x => x.Length > 0).Take(4));
    }

    static int Main(string[] args)
    {
        CultureInfo.CurrentCulture = CultureInfo.InvariantCulture;
        string path = Path.GetFullPath(args[0]);
        string where = null, trx = null;
        for (int i = 1; i < args.Length - 1; i++)
        {
            if (args[i] == "--where") where = args[i + 1];
            if (args[i] == "--trx") trx = args[i + 1];
        }
        var runner = new NUnitTestAssemblyRunner(new DefaultTestAssemblyBuilder());
        var settings = new Dictionary<string, object>
        {
            ["WorkDirectory"] = Directory.GetCurrentDirectory(),
            ["NumberOfTestWorkers"] = 0,
        };
        ITest loaded = runner.Load(Assembly.LoadFrom(path), settings);
        Type mono = Type.GetType("Mono.Runtime");
        string runtime = mono != null
            ? "Mono " + mono.GetMethod("GetDisplayName", BindingFlags.NonPublic | BindingFlags.Static).Invoke(null, null)
            : System.Runtime.InteropServices.RuntimeInformation.FrameworkDescription;
        Console.WriteLine("runtime: " + runtime + "; tests found: " + loaded.TestCaseCount);
        ITestFilter filter = where == null ? TestFilter.Empty : new FullNamePrefixFilter(where);
        var listener = new Listener();
        var watch = Stopwatch.StartNew();
        ITestResult result = runner.Run(listener, filter);
        foreach (string line in listener.Lines) Console.WriteLine(line);
        foreach (var slow in listener.Durations.OrderByDescending(d => d.Key).Take(5))
            Console.WriteLine("slow: " + slow.Key.ToString("F1", CultureInfo.InvariantCulture) + " s " + slow.Value);
        Console.WriteLine("elapsed: " + watch.Elapsed.TotalSeconds.ToString("F1", CultureInfo.InvariantCulture) + " s; overall " + result.ResultState);
        Console.WriteLine($"{listener.Passed} passed, {listener.Failed} failed, {listener.Skipped} skipped" + (listener.Other > 0 ? $" ({listener.Other} other)" : ""));
        if (trx != null) WriteTrx(trx, runtime, listener);
        return listener.Failed == 0 && listener.Other == 0 ? 0 : 1;
    }

    /// <summary>
    /// The part of a Visual Studio .trx the CI summary reads: the counters (skipped = total − executed) and the results
    /// that did not pass, with their messages (the summary groups skip reasons).
    /// </summary>
    static void WriteTrx(string file, string runtime, Listener l)
    {
        int failed = l.Failed + l.Other, executed = l.Passed + failed, total = executed + l.Skipped;
        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(file)));
        File.WriteAllText(file,
            "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
            + "<TestRun name=\"" + SecurityElement.Escape("Core tests on " + runtime) + "\" xmlns=\"http://microsoft.com/schemas/VisualStudio/TeamTest/2010\">\n"
            + "  <Results>\n" + string.Concat(l.NotPassed.Select(t => "    <UnitTestResult testName=\"" + SecurityElement.Escape(t[0]) + "\" outcome=\"" + t[1]
                + "\"><Output><ErrorInfo><Message>" + SecurityElement.Escape(t[2]) + "</Message></ErrorInfo></Output></UnitTestResult>\n")) + "  </Results>\n"
            + "  <ResultSummary outcome=\"" + (failed == 0 ? "Completed" : "Failed") + "\">\n"
            + $"    <Counters total=\"{total}\" executed=\"{executed}\" passed=\"{l.Passed}\" failed=\"{failed}\" error=\"0\" timeout=\"0\" aborted=\"0\" />\n"
            + "  </ResultSummary>\n</TestRun>\n");
    }

    sealed class FullNamePrefixFilter : TestFilter
    {
        readonly string _prefix;
        public FullNamePrefixFilter(string prefix) { _prefix = prefix; }
        public override bool Match(ITest test) => test.FullName.StartsWith(_prefix, StringComparison.Ordinal);
        public override TNode AddToXml(TNode parentNode, bool recursive) => parentNode.AddElement("prefix", _prefix);
    }
}

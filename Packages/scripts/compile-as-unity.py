#!/usr/bin/env python3
"""Compiles every assembly the way Unity does: one assembly per .asmdef from the .cs files under its folder (minus
sub-folders that have their own .asmdef, and hidden `.`/`~` folders), C# 9, netstandard2.1, only that asmdef's
references, no project-wide Nullable, warnings as errors. Samples~ are compiled as Unity compiles them after import:
scripts under an `Editor` folder into Assembly-CSharp-Editor, the rest into Assembly-CSharp, against the auto-referenced
assemblies. UnityEngine/UnityEditor come from the compile-only stand-in (Packages/UnityStandIn), the Test Framework from
Packages/UnityTestFrameworkStandIn, NUnit from the NuGet cache (versions from Directory.Packages.props), MathNet from
the package's vendored Editor-only plugin (Editor/Authoring/Plugins/MotionStyle.MathNet.Numerics.dll). Samples~ compile
twice: in a project without MathNet and in one that has its own MathNet.Numerics.dll (UnityNuGet/NuGetForUnity,
auto-referenced; the NuGet cache's copy stands in for it).

Assemblies that also go into players (no `includePlatforms: ["Editor"]`) are compiled a second time as a player build
compiles them: without UNITY_EDITOR, against the stand-in's Runtime half only, so editor API outside `#if UNITY_EDITOR`
fails here as it would fail a player build.

Sources are discovered from the asmdef folders on every run, so new files are covered without editing this script.
The solution build cannot catch these problems: its csproj files set Nullable and compile Tests/Runtime and Tests/Editor
as one assembly.

    python3 Packages/scripts/compile-as-unity.py [--report]   (--report: count warnings instead of failing on them)

Exit status 0 when every assembly compiles with no warning; the last line is `compile-as-unity: N assemblies, K failed`.
"""
import glob, json, os, re, shutil, subprocess, sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# One folder per run (removed at the end), so two runs in one checkout never delete each other's assemblies.
OUT = os.path.join(ROOT, ".artifacts", "unity-compile", f"run-{os.getpid()}")
ASMDEF_TOPS = ["Runtime", "Editor", "Tests"]
# Every Unity version the package supports defines these when compiling in the Editor; a player build drops UNITY_EDITOR.
EDITOR_DEFINES = ["UNITY_EDITOR", "UNITY_2021_3_OR_NEWER", "UNITY_5_3_OR_NEWER"]
PLAYER_DEFINES = ["UNITY_2021_3_OR_NEWER", "UNITY_5_3_OR_NEWER"]
STANDIN_NOWARN = ("0067", "0649", "0169", "0414", "1591", "0626", "0824")  # as UnityStandIn.csproj: declarations only
TEST_FRAMEWORK = {"UnityEngine.TestRunner", "UnityEditor.TestRunner"}


def hidden(name):
    return name.startswith(".") or name.endswith("~")


def package_version(package_id):
    props = open(os.path.join(ROOT, "Packages", "Directory.Packages.props")).read()
    m = re.search(r'Include="%s"\s+Version="([^"]+)"' % re.escape(package_id), props)
    if not m:
        sys.exit(f"compile-as-unity: {package_id} has no version in Packages/Directory.Packages.props")
    return m.group(1)


def nuget_dll(package_id, dll):
    home = os.environ.get("NUGET_PACKAGES") or os.path.join(os.path.expanduser("~"), ".nuget", "packages")
    base = os.path.join(home, package_id.lower(), package_version(package_id), "lib")
    for tfm in ("netstandard2.1", "netstandard2.0"):
        path = os.path.join(base, tfm, dll)
        if os.path.exists(path):
            return path
    sys.exit(f"compile-as-unity: {dll} not found under {base}; restore the solution first (dotnet restore Packages/MotionStyle.slnx)")


def framework_refs():
    home = os.environ.get("NUGET_PACKAGES") or os.path.join(os.path.expanduser("~"), ".nuget", "packages")
    refs = sorted(glob.glob(os.path.join(home, "netstandard.library.ref", "2.1.0", "ref", "netstandard2.1", "*.dll")))
    if not refs:
        sys.exit("compile-as-unity: the netstandard2.1 reference assemblies (NETStandard.Library.Ref 2.1.0) are not in the NuGet cache; restore the solution first")
    return refs


def csc_path():
    """The C# compiler of the SDK `dotnet` selects here (global.json honoured)."""
    version = subprocess.run(["dotnet", "--version"], capture_output=True, text=True, check=True).stdout.strip()
    for line in subprocess.run(["dotnet", "--list-sdks"], capture_output=True, text=True, check=True).stdout.splitlines():
        v, base = line.split(" ", 1)
        if v == version:
            return os.path.join(base.strip("[]"), version, "Roslyn", "bincore", "csc.dll")
    sys.exit(f"compile-as-unity: SDK {version} not found in dotnet --list-sdks")


def sources_under(folder, other_asmdef_dirs):
    found = []
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if not hidden(d) and os.path.join(dirpath, d) not in other_asmdef_dirs)
        found += [os.path.join(dirpath, f) for f in sorted(filenames) if f.endswith(".cs")]
    return found


def discover():
    """The package's asmdefs (name -> description), each with its own sources."""
    asmdefs = []
    for top in ASMDEF_TOPS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(ROOT, top)):
            dirnames[:] = sorted(d for d in dirnames if not hidden(d))
            asmdefs += [os.path.join(dirpath, f) for f in filenames if f.endswith(".asmdef")]
    dirs = {os.path.dirname(a) for a in asmdefs}
    found = {}
    for path in asmdefs:
        data = json.load(open(path))
        folder = os.path.dirname(path)
        found[data["name"]] = {
            "name": data["name"], "asmdef": os.path.relpath(path, ROOT), "data": data,
            "sources": sources_under(folder, dirs - {folder}),
        }
    return found


def compile_assembly(csc, name, sources, refs, defines, nowarn=(), warnings_as_errors=False, folder="", unsafe=False):
    """Runs csc once; returns (ok, diagnostic lines, output path)."""
    out_dir = os.path.join(OUT, folder)
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, name + ".dll")
    rsp = os.path.join(out_dir, name + ".rsp")
    # 1701/1702 are assembly-unification notes (NUnit's netstandard2.0 facades), off by default in the .NET SDK too.
    args = ["-nologo", "-nostdlib+", "-target:library", "-langversion:9", "-deterministic", "-optimize-",
            "-warn:4", "-nullable:disable", "-nowarn:1701,1702", "-out:" + out]
    if defines:
        args.append("-define:" + ";".join(defines))
    if nowarn:
        args.append("-nowarn:" + ",".join(nowarn))
    if warnings_as_errors:
        args.append("-warnaserror+")
    if unsafe:  # the asmdef's allowUnsafeCode, which Unity passes to the compiler as -unsafe
        args.append("-unsafe+")
    args += ["-r:" + r for r in refs] + sources
    with open(rsp, "w") as fh:
        fh.write("\n".join('"%s"' % a if " " in a else a for a in args))
    proc = subprocess.run(["dotnet", csc, "-noconfig", "-shared", "@" + rsp], capture_output=True, text=True)
    lines = [l.replace(ROOT + os.sep, "") for l in (proc.stdout + proc.stderr).splitlines() if l.strip()]
    return proc.returncode == 0, lines, out


def main():
    report = "--report" in sys.argv
    try:
        return compile_all(report)
    finally:
        shutil.rmtree(OUT, ignore_errors=True)


def compile_all(report):
    csc = csc_path()
    base = framework_refs()
    # The package's own plugin (Editor-only, explicitly referenced: only asmdefs that list it see it), and the
    # MathNet.Numerics.dll a user's project may already have from UnityNuGet or NuGetForUnity (auto-referenced there):
    # the samples compile once without and once with it, as the two kinds of project do.
    vendored = os.path.join(ROOT, "Editor", "Authoring", "Plugins", "MotionStyle.MathNet.Numerics.dll")
    if not os.path.exists(vendored):
        print(f"compile-as-unity: {os.path.relpath(vendored, ROOT)} is missing (python3 Packages/scripts/vendor-mathnet.py)")
        return 1
    known = {"nunit.framework.dll": nuget_dll("NUnit", "nunit.framework.dll"),
             "MotionStyle.MathNet.Numerics.dll": vendored}
    project_mathnet = nuget_dll("MathNet.Numerics", "MathNet.Numerics.dll")
    failed, results, built, built_player = 0, [], {}, {}

    def run(name, sources, refs, defines, player=False, unsafe=False):
        nonlocal failed
        ok, lines, out = compile_assembly(csc, name, sources, base + refs, defines, warnings_as_errors=not report,
                                          folder="player" if player else "", unsafe=unsafe)
        name = name + " (player)" if player else name
        warnings = sorted({l for l in lines if re.search(r"\bwarning CS\d+", l)})
        errors = sorted({l for l in lines if re.search(r"\berror CS\d+", l)})
        if not ok:
            failed += 1
        results.append((name, len(sources), len(warnings), len(errors), ok))
        for l in (errors + warnings) if report else (errors + warnings)[:40]:
            print("  " + l)
        (built_player if player else built)[name.replace(" (player)", "")] = out
        return ok

    # The stand-ins first: the same sources and suppressions as their csproj files (they only declare signatures).
    standin_dir = os.path.join(ROOT, "Packages", "UnityStandIn")
    standin_src = sources_under(os.path.join(standin_dir, "Runtime"), set()) + sources_under(os.path.join(standin_dir, "Editor"), set())
    ok1, lines, engine = compile_assembly(csc, "UnityEngine", standin_src, base, ["UNITY_EDITOR"], STANDIN_NOWARN, unsafe=True)
    ok0, lines0, engine_player = compile_assembly(csc, "UnityEngine", sources_under(os.path.join(standin_dir, "Runtime"), set()),
                                                  base, [], STANDIN_NOWARN, folder="player", unsafe=True)
    tf_src = sources_under(os.path.join(ROOT, "Packages", "UnityTestFrameworkStandIn"), set())
    ok2, lines2, runner = compile_assembly(csc, "UnityEngine.TestRunner", tf_src, base + [engine, known["nunit.framework.dll"]], [], ("1591",))
    if not (ok0 and ok1 and ok2):
        print("\n".join(lines0 + lines + lines2))
        print("compile-as-unity: the stand-ins do not compile")
        return 1

    assemblies = discover()
    order, seen = [], set()

    def visit(name, trail=()):
        if name in seen: return
        if name in trail: sys.exit(f"compile-as-unity: reference cycle through {name}")
        for r in assemblies[name]["data"].get("references", []):
            if r in assemblies: visit(r, trail + (name,))
        seen.add(name); order.append(name)
    for n in sorted(assemblies): visit(n)

    for name in order:
        a = assemblies[name]; d = a["data"]
        refs, problems = [], []
        for r in d.get("references", []):
            if r in assemblies: refs.append(built[r])
            elif r in TEST_FRAMEWORK: refs.append(runner)
            else: problems.append(f"{a['asmdef']}: reference {r} is neither a package asmdef nor the Test Framework")
        # Without overrideReferences an asmdef gets every auto-referenced plugin: the package ships none. A project's own
        # MathNet would be added too; compiling without it is the stricter case (code naming MathNet types would fail in a
        # fresh project, and only such code could be ambiguous with it), so it is left out here.
        precompiled = d.get("precompiledReferences", []) if d.get("overrideReferences", False) else []
        for p in precompiled:
            if p in known: refs.append(known[p])
            else: problems.append(f"{a['asmdef']}: unknown precompiled reference {p}")
        if problems:
            print("\n".join(problems)); failed += 1; continue
        tests = [c for c in d.get("defineConstraints", []) if c == "UNITY_INCLUDE_TESTS"]
        engine_refs = [] if d.get("noEngineReferences", False) else [engine]
        print(f"{name} ({a['asmdef']})")
        unsafe = d.get("allowUnsafeCode", False)
        run(name, a["sources"], refs + engine_refs, EDITOR_DEFINES + tests, unsafe=unsafe)
        # Engine-free assemblies cannot reach UnityEditor: for them a player pass would only repeat the compile.
        if d.get("includePlatforms") != ["Editor"] and not d.get("noEngineReferences", False):
            # The player builds of referenced package assemblies (engine-free ones have only their one build).
            player_refs = [built_player.get(os.path.basename(r)[:-4], r) for r in refs]
            run(name, a["sources"], player_refs + [engine_player], PLAYER_DEFINES + tests, player=True, unsafe=unsafe)

    # Samples~: imported under Assets/Samples/, so compiled into the predefined assemblies, which reference every
    # auto-referenced asmdef (editor-only ones from Assembly-CSharp-Editor only) and auto-referenced plugins (MathNet).
    samples = os.path.join(ROOT, "Samples~")
    if os.path.isdir(samples):
        every = sources_under(samples, set())
        editor = [s for s in every if "Editor" in os.path.relpath(s, samples).split(os.sep)[:-1]]
        runtime = [s for s in every if s not in editor]
        auto = [n for n in order if assemblies[n]["data"].get("autoReferenced", True)]
        editor_only = {n for n in auto if assemblies[n]["data"].get("includePlatforms") == ["Editor"]}
        for project, extra in (("", []), (" + project MathNet", [project_mathnet])):
            print(f"Assembly-CSharp (Samples~{project})")
            run("Assembly-CSharp" + project, runtime, [built[n] for n in auto if n not in editor_only] + [engine] + extra, EDITOR_DEFINES)
            run("Assembly-CSharp" + project, runtime, [built_player.get(n, built[n]) for n in auto if n not in editor_only] + [engine_player] + extra,
                PLAYER_DEFINES, player=True)
            print(f"Assembly-CSharp-Editor (Samples~{project})")
            run("Assembly-CSharp-Editor" + project, editor, [built[n] for n in auto] + [built["Assembly-CSharp" + project], engine] + extra, EDITOR_DEFINES)

    for name, n, w, e, ok in results:
        print(f"  {name}: {n} files, {w} warnings, {e} errors")
    print(f"compile-as-unity: {len(results)} assemblies, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

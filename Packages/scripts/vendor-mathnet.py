#!/usr/bin/env python3
"""Vendors MathNet.Numerics for the Unity editor: the netstandard2.0 DLL of the NuGet package MathNet.Numerics 5.0.0
(MIT, Math.NET Project), renamed to the assembly MotionStyle.MathNet.Numerics in Editor/Authoring/Plugins/ (its
Editor-only, explicitly referenced PluginImporter .meta comes from ensure-meta.py). Why renamed: Unity refuses two
precompiled assemblies with the same file name on one platform ("Multiple precompiled assemblies with the same name",
grouped by file name in EditorCompilation), and Mono binds an unsigned assembly by its simple name, so a project that
already has MathNet.Numerics.dll (UnityNuGet, NuGetForUnity) would otherwise stop compiling or load the other version.
The types keep their namespaces; only MotionStyle.Authoring (overrideReferences) references this file.
Run after a MathNet version change: python3 Packages/scripts/vendor-mathnet.py (needs the package in the NuGet cache:
dotnet restore Packages/MotionStyle.slnx, and Mono.Cecil from the feed)."""
import os, subprocess, sys, tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
VERSION = "5.0.0"
NAME = "MotionStyle.MathNet.Numerics"
OUT = os.path.join(ROOT, "Editor", "Authoring", "Plugins", NAME + ".dll")
RENAME = """#:package Mono.Cecil@0.11.6
using Mono.Cecil;
var asm = AssemblyDefinition.ReadAssembly(args[0]);
asm.Name.Name = args[2];
asm.MainModule.Name = args[2] + ".dll";
asm.Write(args[1]);
System.Console.WriteLine(asm.FullName);
"""

def main():
    cache = os.environ.get("NUGET_PACKAGES") or os.path.join(os.path.expanduser("~"), ".nuget", "packages")
    source = os.path.join(cache, "mathnet.numerics", VERSION, "lib", "netstandard2.0", "MathNet.Numerics.dll")
    if not os.path.exists(source):
        sys.exit(f"vendor-mathnet: {source} not found; run dotnet restore Packages/MotionStyle.slnx first")
    # Outside the repository: Packages/ has central package management, which a file-based app must not pick up.
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "rename.cs")
        with open(script, "w") as fh: fh.write(RENAME)
        os.makedirs(os.path.dirname(OUT), exist_ok=True)
        proc = subprocess.run(["dotnet", "run", script, "--", source, OUT, NAME], cwd=tmp, capture_output=True, text=True)
        if proc.returncode != 0:
            sys.exit("vendor-mathnet: renaming failed\n" + proc.stdout + proc.stderr)
        print(f"vendor-mathnet: {os.path.relpath(OUT, ROOT)} = {proc.stdout.strip()} ({os.path.getsize(OUT)} bytes, from {os.path.getsize(source)})")

if __name__ == "__main__":
    main()

#!/usr/bin/env bash
# Runs the Core tests on Mono, the runtime of Unity's Editor: Tests/Core compiled as Unity compiles its asmdef
# (netstandard2.1, Packages/MotionStyle.Core.Tests.Mono), driven by a small NUnit runner (Packages/MotionStyle.MonoTestRunner),
# after the signature patch Debian's Mono 6.8 needs for Roslyn-compiled span code where that Mono lacks the modreq
# (Packages/MotionStyle.MonoSignaturePatch). Everything is restored from NuGet; nothing outside the repository is used
# but the shared corpus where it exists (those tests skip elsewhere). Adapted from ../shared/tools/mono-bench (MIT).
# Usage: bash Packages/scripts/core-tests-on-mono.sh [RESULTS.trx [--where FULL.NAME.PREFIX]]   (exit 0: every test passed)
set -euo pipefail
cd "$(dirname "$0")/../.."
trx=${1:-.artifacts/test-results/mono/core-tests-mono.trx}
command -v mono >/dev/null 2>&1 || { echo "error: mono is not installed (Debian: apt-get install mono-runtime mono-devel)" >&2; exit 3; }
q=(-c Release -nologo -v q -clp:ErrorsOnly)
dotnet build Packages/MotionStyle.Core.Tests.Mono "${q[@]}"
dotnet build Packages/MotionStyle.MonoTestRunner "${q[@]}"
dotnet build Packages/MotionStyle.MonoSignaturePatch "${q[@]}"
out=.artifacts/mono-tests
rm -rf "$out" && mkdir -p "$out"
cp .artifacts/bin/MotionStyle.MonoTestRunner/release/* "$out/"   # the runner and its net45 NUnit
tests=.artifacts/bin/MotionStyle.Core.Tests.Mono/release
cp "$tests"/MotionStyle.*.dll "$tests"/MotionStyle.*.pdb "$tests"/MathNet.Numerics.dll "$out/"
mscorlib="$(dirname "$(dirname "$(readlink -f "$(command -v mono)")")")/lib/mono/4.5/mscorlib.dll"
dotnet .artifacts/bin/MotionStyle.MonoSignaturePatch/release/MotionStyle.MonoSignaturePatch.dll "$mscorlib" "$out" \
  MotionStyle.Core.dll MotionStyle.Authoring.dll MotionStyle.Core.Tests.dll
mono --debug "$out/MotionStyle.MonoTestRunner.exe" "$out/MotionStyle.Core.Tests.dll" --trx "$trx" "${@:2}"

#!/usr/bin/env bash
# The player's per-frame cost on Mono (the runtime of Unity's Editor and Mono players) beside CoreCLR:
# PlaybackFrameBenchmarks (Packages/MotionStyle.Benchmarks) built once per runtime against the same netstandard2.1 Core
# (for Mono with the signature patch Debian's Mono 6.8 needs, Packages/MotionStyle.MonoSignaturePatch), each build run
# in a fresh process per runtime, the builds and runtimes interleaved ROUNDS times; prints the minimum and median ns per
# frame (thread CPU time, 5 batches of 5e4 frames a run) and the bytes allocated per frame.
# Usage: bash Packages/scripts/playback-bench.sh [--rounds N] [REV ...]
#   REV: git revisions to measure beside each other (each with its own benchmark file); none: the working tree.
#   Runs of one build are comparable only within one call: the machine's speed drifts.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
rounds=3
if [ "${1:-}" = "--rounds" ]; then rounds=$2; shift 2; fi
revs=("$@"); [ ${#revs[@]} -eq 0 ] && revs=(.)
command -v mono >/dev/null 2>&1 || { echo "error: mono is not installed (Debian: apt-get install mono-runtime mono-devel)" >&2; exit 3; }
q=(-c Release -nologo -v q -clp:ErrorsOnly)
out=$root/.artifacts/playback-bench
mkdir -p "$out"
# Other revisions are unpacked outside the repository: a second copy of the projects under it would confuse tools that
# search it for a project by name (BenchmarkDotNet finds MotionStyle.Benchmarks.csproj that way).
sources=$(mktemp -d); trap 'rm -rf "$sources"' EXIT
dotnet build Packages/MotionStyle.MonoSignaturePatch "${q[@]}" >/dev/null
mscorlib="$(dirname "$(dirname "$(readlink -f "$(command -v mono)")")")/lib/mono/4.5/mscorlib.dll"
names=()
for rev in "${revs[@]}"; do
  if [ "$rev" = . ]; then name=worktree; src=$root
  else
    name=$(git rev-parse --short "$rev"); src=$sources/$name
    rm -rf "$src" && mkdir -p "$src" && git archive "$rev" | tar -x -C "$src"
  fi
  names+=("$name"); v=$out/$name
  rm -rf "$v" && mkdir -p "$v/core" "$v/core-mono"
  dotnet build "$src/Packages/MotionStyle.Core" "${q[@]}" >/dev/null
  cp "$src"/.artifacts/bin/MotionStyle.Core/release/MotionStyle.Core.dll "$v/core/"
  cp "$v/core/MotionStyle.Core.dll" "$v/core-mono/"
  dotnet .artifacts/bin/MotionStyle.MonoSignaturePatch/release/MotionStyle.MonoSignaturePatch.dll "$mscorlib" "$v/core-mono" MotionStyle.Core.dll >/dev/null
  for tfm in net472 net10.0; do
    core=$v/core; [ $tfm = net472 ] && core=$v/core-mono
    dotnet build Packages/MotionStyle.PlaybackBench "${q[@]}" -p:BenchTfm=$tfm -p:CoreDir="$core" \
      -p:BenchSource="$src/Packages/MotionStyle.Benchmarks/PlaybackFrameBenchmarks.cs" -p:UseArtifactsOutput=false \
      -p:BaseIntermediateOutputPath="$v/obj-$tfm/" -o "$v/$tfm" > "$v/build-$tfm.log" || { cat "$v/build-$tfm.log"; exit 1; }
  done
  echo "built $name ($rev)"
done
log=$out/times.tsv; : > "$log"
for r in $(seq 1 "$rounds"); do
  for name in "${names[@]}"; do
    dotnet "$out/$name/net10.0/MotionStyle.Benchmarks.dll" time "$name" 5 | sed 's/^T\t/T\tcoreclr\t/' >> "$log"
    mono "$out/$name/net472/MotionStyle.Benchmarks.exe" time "$name" 5 | sed 's/^T\t/T\tmono\t/' >> "$log"
  done
done
for name in "${names[@]}"; do
  echo "allocation on Mono, $name: $(mono "$out/$name/net472/MotionStyle.Benchmarks.exe" alloc | paste -sd ';')"
done
python3 - "$log" "${names[@]}" <<'PY'
import sys, statistics, collections
times = collections.defaultdict(list)
for line in open(sys.argv[1]):
    p = line.rstrip('\n').split('\t')
    if p[0] == 'T': times[(p[2], p[1], p[3])].append(float(p[4]))
names = sys.argv[2:]
methods = list(dict.fromkeys(k[2] for k in times))
print('ns per frame, min / median:')
print('| benchmark | runtime | ' + ' | '.join(names) + ' |')
print('| --- | --- |' + ' ---: |' * len(names))
for m in methods:
    for rt in ('coreclr', 'mono'):
        cells = [f"{min(times[(n, rt, m)]):.0f} / {statistics.median(times[(n, rt, m)]):.0f}" if (n, rt, m) in times else '-' for n in names]
        print(f'| {m} | {rt} | ' + ' | '.join(cells) + ' |')
PY

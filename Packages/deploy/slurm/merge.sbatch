#!/usr/bin/env bash
# The merge of a studio batch: after every shard task succeeded (submit.sh submits it with
# --dependency=afterok:SHARDS_JOB), joins WORK/shard-1..N into OUT, which then holds exactly what one unsharded
# `motionstyle batch` writes (sets, styled clips, summary.md, summary.json; timings.json holds each clip's measured
# time). By hand: sbatch --dependency=afterok:JOBID merge.sbatch WORK OUT N. The CLI: $MOTIONSTYLE_CLI, else
# `motionstyle` on PATH. batch-merge names a missing shard (exit 2) and exits 1 when a clip failed.
#SBATCH --job-name=motionstyle-merge
set -euo pipefail
if [ $# -ne 3 ]; then echo "usage: sbatch merge.sbatch WORK OUT N" >&2; exit 2; fi
work=$1 out=$2 n=$3
cli=${MOTIONSTYLE_CLI:-motionstyle}
folders=()
for k in $(seq 1 "$n"); do folders+=("$work/shard-$k"); done
echo "merging $n shards of $work into $out: $cli"
exec "$cli" batch-merge "${folders[@]}" -o "$out"

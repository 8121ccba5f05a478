#!/usr/bin/env bash
# One shard of a studio batch as a task of a Slurm array job: task K of an array 1-N runs
# `motionstyle batch --shard K/N` into WORK/shard-K. Submitted by submit.sh; by hand (the same arguments):
#
#   sbatch --array=1-8 --cpus-per-task=2 shard.sbatch STYLES NEUTRALS WORK
#
# K is SLURM_ARRAY_TASK_ID (the array must be 1-based), N is SLURM_ARRAY_TASK_COUNT, or MOTIONSTYLE_SHARDS when set:
# rerunning one failed shard alone is `sbatch --array=K --export=ALL,MOTIONSTYLE_SHARDS=N shard.sbatch ...` (an array
# of one task counts 1). Cores: SLURM_CPUS_PER_TASK (1 when --cpus-per-task is not given). The CLI: $MOTIONSTYLE_CLI,
# else `motionstyle` on the node's PATH. Exit status: the batch's (0 done, 1 a clip failed, 2 bad input such as an
# unreadable neutral), so a dependent merge (--dependency=afterok) runs only after every shard exited 0.
#SBATCH --job-name=motionstyle-shards
set -euo pipefail
if [ $# -ne 3 ]; then echo "usage: sbatch --array=1-N shard.sbatch STYLES NEUTRALS WORK" >&2; exit 2; fi
styles=$1 neutrals=$2 work=$3
k=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}
n=${MOTIONSTYLE_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?SLURM_ARRAY_TASK_COUNT unset}}
if [ "$k" -lt 1 ] || [ "$k" -gt "$n" ]; then
  echo "error: array task $k is not a shard of 1..$n (submit the array as --array=1-N)" >&2; exit 2
fi
cli=${MOTIONSTYLE_CLI:-motionstyle}
echo "shard $k/$n on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} core(s): $cli"
exec "$cli" batch --styles "$styles" --neutrals "$neutrals" -o "$work/shard-$k" -j "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$n"

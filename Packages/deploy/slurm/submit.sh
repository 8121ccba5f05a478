#!/usr/bin/env bash
# submit.sh STYLES NEUTRALS OUT N: a studio batch on a Slurm cluster. Submits an array job of N shards
# (shard.sbatch: task K runs `motionstyle batch --shard K/N` into OUT.shards/shard-K) and a merge job that runs only
# after every shard succeeded (merge.sbatch, --dependency=afterok), waits for both, and exits
#   0  when the merge succeeded: OUT then holds exactly what one unsharded `motionstyle batch` writes
#      (OUT.shards is deleted; MOTIONSTYLE_KEEP_SHARDS=1 keeps it);
#   1  when a shard or the merge failed: each failed shard is named with its state, exit code, log and last line,
#      and the merge did not run (OUT.shards is kept: rerun a shard alone, see shard.sbatch, then merge.sbatch);
#   2  on bad usage or a refused submission; 3 when MOTIONSTYLE_WAIT_SECONDS passed first (both jobs cancelled).
# The jobs run $MOTIONSTYLE_CLI if set, else `motionstyle` on the node's PATH. Paths must be on a file system every
# node sees. Environment: MOTIONSTYLE_CPUS_PER_TASK (cores per shard, default 1), MOTIONSTYLE_SHARDS_DIR (instead of
# OUT.shards), MOTIONSTYLE_WAIT_SECONDS (default 86400), MOTIONSTYLE_POLL_SECONDS (default 10); sbatch's own
# SBATCH_PARTITION, SBATCH_TIMELIMIT, SBATCH_ACCOUNT, ... apply to both jobs. Ctrl-C cancels both jobs.
set -uo pipefail
if [ $# -ne 4 ]; then echo "usage: submit.sh STYLES NEUTRALS OUT N" >&2; exit 2; fi
here=$(cd "$(dirname "$0")" && pwd)
abs() { case $1 in /*) printf '%s\n' "$1" ;; *) printf '%s/%s\n' "$PWD" "$1" ;; esac; }
styles=$(abs "$1") neutrals=$(abs "$2") out=$(abs "${3%/}") n=$4
work=$(abs "${MOTIONSTYLE_SHARDS_DIR:-$out.shards}")
cpus=${MOTIONSTYLE_CPUS_PER_TASK:-1} wait_s=${MOTIONSTYLE_WAIT_SECONDS:-86400} poll=${MOTIONSTYLE_POLL_SECONDS:-10}
case $n in ''|*[!0-9]*|0) echo "error: N must be a positive whole number, not '$n'" >&2; exit 2 ;; esac
for p in "$styles" "$neutrals"; do [ -e "$p" ] || { echo "error: $p does not exist" >&2; exit 2; }; done
if [ -e "$work" ]; then
  echo "error: $work exists (the shards of an earlier run?): remove it, or set MOTIONSTYLE_SHARDS_DIR" >&2; exit 2
fi
mkdir -p "$work/logs" || exit 2

submit() { # sbatch ARGS...: prints the job id, or fails with sbatch's message
  local id
  if ! id=$(sbatch --parsable "$@" 2>"$work/logs/sbatch.err"); then
    echo "error: sbatch refused the job: $(tr '\n' ' ' < "$work/logs/sbatch.err")" >&2; return 1
  fi
  printf '%s\n' "${id%%;*}"
}
shards=$(submit --array="1-$n" --cpus-per-task="$cpus" --output="$work/logs/shard-%a.out" \
  "$here/shard.sbatch" "$styles" "$neutrals" "$work") || { rm -rf "$work"; exit 2; }
merge=$(submit --dependency="afterok:$shards" --kill-on-invalid-dep=yes --output="$work/logs/merge.out" \
  "$here/merge.sbatch" "$work" "$out" "$n") || { scancel "$shards"; echo "cancelled shards job $shards; $work kept for its logs" >&2; exit 2; }
echo "submitted: shards job $shards (array 1-$n, $cpus core(s) each), merge job $merge (afterok:$shards); shards in $work"
trap 'echo "interrupted: cancelling jobs $shards and $merge" >&2; scancel "$shards" "$merge"; exit 130' INT TERM

terminal() { case $1 in COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE) return 0 ;; esac; return 1; }
field() { [[ " $2 " =~ \ $1=([^ ]*)\  ]] && printf '%s\n' "${BASH_REMATCH[1]}"; }
declare -A state code
merge_state=PENDING merge_code= merge_reason=
deadline=$((SECONDS + wait_s))
while :; do
  # States are recorded as seen: Slurm forgets a finished job after MinJobAge (300 s by default), far longer than a poll.
  while IFS= read -r line; do
    k=$(field ArrayTaskId "$line") || continue
    [[ $k =~ ^[0-9]+$ ]] || continue # the not yet started rest of the array ("2-8"): still pending
    state[$k]=$(field JobState "$line"); code[$k]=$(field ExitCode "$line")
  done < <(scontrol show job -o "$shards" 2>/dev/null)
  if line=$(scontrol show job -o "$merge" 2>/dev/null); then
    merge_state=$(field JobState "$line"); merge_code=$(field ExitCode "$line"); merge_reason=$(field Reason "$line")
  fi
  done_shards=0 failed_shards=0
  for k in $(seq 1 "$n"); do
    if terminal "${state[$k]:-PENDING}"; then
      done_shards=$((done_shards + 1))
      [ "${state[$k]}" = COMPLETED ] && [ "${code[$k]}" = 0:0 ] || failed_shards=$((failed_shards + 1))
    fi
  done
  # A cluster without kill_invalid_depend leaves the merge pending for ever once a shard failed: cancel it here.
  if [ "$failed_shards" -gt 0 ] && [ "$merge_state" = PENDING ] && [ "$merge_reason" = DependencyNeverSatisfied ]; then
    scancel "$merge"; merge_state=CANCELLED
  fi
  terminal "$merge_state" && [ "$done_shards" -eq "$n" ] && break
  if [ "$SECONDS" -ge "$deadline" ]; then
    echo "error: not finished after $wait_s s ($done_shards of $n shards done, merge $merge_state): cancelling jobs $shards and $merge" >&2
    scancel "$shards" "$merge"; exit 3
  fi
  sleep "$poll"
done

if [ "$merge_state" = COMPLETED ] && [ "$merge_code" = 0:0 ]; then
  [ "${MOTIONSTYLE_KEEP_SHARDS:-0}" = 1 ] || rm -rf "$work"
  echo "done: $n shards merged into $out"
  exit 0
fi
for k in $(seq 1 "$n"); do
  if [ "${state[$k]:-UNKNOWN}" != COMPLETED ] || [ "${code[$k]:-}" != 0:0 ]; then
    log="$work/logs/shard-$k.out" c=${code[$k]:-?:}
    last=$(grep -v '^\s*$' "$log" 2>/dev/null | tail -n 1)
    echo "failed: shard $k of $n (job ${shards}_$k, ${state[$k]:-UNKNOWN}, exit ${c%%:*}): ${last:-no output}; log $log" >&2
  fi
done
if [ "$failed_shards" -gt 0 ] && [ "$merge_state" = CANCELLED ]; then
  echo "merge did not run (job $merge cancelled): $failed_shards of $n shards failed; $out not written" >&2
else
  echo "failed: the merge (job $merge, $merge_state, exit ${merge_code%%:*}); log $work/logs/merge.out" >&2
fi
exit 1

#!/usr/bin/env bash
# test-slurm.sh CLI: the Slurm deployment run for real on a one-node cluster on localhost (run by .ci/run as root).
# Installs slurm-wlm and munge where missing (apt-get), starts munged (a generated key), slurmctld and slurmd from a
# generated slurm.conf in a temp folder (random free ports, nothing written under /etc), then
#   1. submit.sh on the shipped sample clips with N = 3 equals one unsharded `batch`, file for file, byte for byte
#      (timings.json, which holds measured times, only has to exist);
#   2. a shard given an unreadable neutral fails: submit.sh exits 1 naming that shard alone, the merge job is
#      cancelled without running, and OUT is not written.
# Prints one "passed: ...", "FAILED: ..." or "skipped: ..." line per test (.ci/run counts them); stops the daemons it
# started and deletes the temp folder on any exit. Every wait has a timeout; the cluster part takes well under a minute.
set -uo pipefail
cli=${1:-}
here=$(cd "$(dirname "$0")" && pwd)
clips="$here/../../../Samples~/NpcWalkStyling/Clips"
tests=("sharded Slurm batch equals one unsharded batch" "failed Slurm shard is named and the merge does not run")
skip_all() { for t in "${tests[@]}"; do echo "skipped: $t ($1)"; done; exit 0; }
fail_all() { for t in "${tests[@]}"; do echo "FAILED: $t ($1)"; done; exit 1; }

[ -n "$cli" ] && [ -x "$cli" ] || skip_all "no motionstyle CLI given"
have_slurm() { command -v slurmctld && command -v slurmd && command -v sbatch && command -v munged; } >/dev/null 2>&1
if ! have_slurm; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "note: installing slurm-wlm and munge"
    (timeout 60 apt-get update -qq; timeout 150 apt-get install -y -qq --no-install-recommends -o DPkg::Lock::Timeout=60 \
      slurm-wlm munge) >/dev/null 2>&1
  fi
  have_slurm || skip_all "slurm-wlm and munge are not installed and could not be installed here"
fi
[ "$(id -u)" = 0 ] || skip_all "a local cluster needs root"

t=$(mktemp -d /tmp/motionstyle-slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do timeout 15 tail --pid="$p" -f /dev/null 2>/dev/null || kill -9 "$p" 2>/dev/null; done
  rm -rf "$t"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
logs() { for f in "$@" "$t"/*d.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }; done; }
until_ok() { # SECONDS COMMAND...: retries every 0.5 s
  local end=$((SECONDS + $1)); shift
  until "$@" >/dev/null 2>&1; do [ "$SECONDS" -ge "$end" ] && return 1; sleep 0.5; done
}

# munged with its own key and socket (the system's munged, if any, is left alone).
mkdir -p "$t/munge" "$t/spool" "$t/state"
head -c 1024 /dev/urandom > "$t/munge/munge.key" && chmod 400 "$t/munge/munge.key"
sock="$t/munge/munge.socket"
munged -F --force --socket="$sock" --key-file="$t/munge/munge.key" --pid-file="$t/munge/munged.pid" \
  --seed-file="$t/munge/seed" --log-file="$t/munged.log" >"$t/munged.out" 2>&1 &
pids+=($!)
until_ok 20 bash -c "munge -n -S '$sock' | unmunge -S '$sock'" || { logs; fail_all "munged did not start"; }

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(free_port) slurmd_port=$(free_port)
host=$(hostname -s)
export SLURM_CONF="$t/slurm.conf"
cat > "$SLURM_CONF" <<EOF
ClusterName=motionstyle-ci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool/%n
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=kill_invalid_depend
MpiDefault=none
ReturnToService=2
MinJobAge=600
SlurmdParameters=config_overrides
NodeName=motionstyle-ci NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=10 State=UP
EOF
slurmctld -D -c -f "$SLURM_CONF" >"$t/slurmctld.out" 2>&1 &
pids+=($!)
until_ok 30 scontrol ping || { logs "$t/slurmctld.out"; fail_all "slurmctld did not start"; }
slurmd -D -f "$SLURM_CONF" -N motionstyle-ci >"$t/slurmd.out" 2>&1 &
pids+=($!)
node_idle() { sinfo -h -n motionstyle-ci -o %T | grep -qx idle; }
until_ok 60 node_idle || { logs "$t/slurmd.out"; fail_all "slurmd did not join the cluster"; }
echo "note: one-node Slurm cluster up ($(sinfo -V), ports $ctld_port/$slurmd_port)"

mkdir -p "$t/clips/styles" "$t/clips/neutrals"
for f in "$clips"/*.bvh; do
  case $(basename "$f") in *_normal_*) cp "$f" "$t/clips/neutrals/" ;; *) cp "$f" "$t/clips/styles/" ;; esac
done
export MOTIONSTYLE_POLL_SECONDS=1 MOTIONSTYLE_WAIT_SECONDS=90 SBATCH_TIMELIMIT=3
failed=0

# 1. Three shards and the merge on the cluster, against one unsharded batch.
timeout 90 "$cli" batch --styles "$t/clips/styles" --neutrals "$t/clips/neutrals" -o "$t/single" -j 2 >"$t/single.log" 2>&1
MOTIONSTYLE_CLI="$cli" timeout 100 bash "$here/submit.sh" "$t/clips/styles" "$t/clips/neutrals" "$t/sharded" 3 >"$t/submit1.log" 2>&1
rc=$?
list() { (cd "$1" && find . -type f | LC_ALL=C sort); }
why=
if [ "$rc" -ne 0 ]; then why="submit.sh exited $rc"
elif [ ! -f "$t/single/summary.json" ]; then why="the unsharded batch wrote no summary"
elif [ "$(list "$t/single")" != "$(list "$t/sharded")" ]; then why="the folders hold different files"
elif [ -e "$t/sharded.shards" ]; then why="the shards folder was left behind"
else
  for f in $(list "$t/single"); do
    [ "$f" = ./timings.json ] || cmp -s "$t/single/$f" "$t/sharded/$f" || { why="$f differs"; break; }
  done
fi
if [ -z "$why" ]; then
  echo "passed: sharded Slurm batch equals one unsharded batch ($(list "$t/single" | wc -l) files, 3 shards + merge via sbatch)"
else
  echo "FAILED: sharded Slurm batch equals one unsharded batch: $why"; logs "$t/submit1.log" "$t/single.log"; failed=1
fi

# 2. Shard 2 alone reads a neutral library with a truncated clip (as from a broken mount on its node).
cp -r "$t/clips/neutrals" "$t/clips/neutrals-bad"
bad=$(ls "$t/clips/neutrals-bad"/*.bvh | head -n 1)
head -c 2000 "$bad" > "$bad.part" && mv "$bad.part" "$bad"
cat > "$t/cli-bad-shard-2" <<EOF
#!/usr/bin/env bash
args=()
for a in "\$@"; do [ "\$a" = "$t/clips/neutrals" ] && [[ " \$* " == *" --shard 2/3 "* ]] && a="$t/clips/neutrals-bad"; args+=("\$a"); done
exec "$cli" "\${args[@]}"
EOF
chmod +x "$t/cli-bad-shard-2"
MOTIONSTYLE_CLI="$t/cli-bad-shard-2" timeout 100 bash "$here/submit.sh" "$t/clips/styles" "$t/clips/neutrals" "$t/failing" 3 >"$t/submit2.log" 2>&1
rc=$?
merge_job=$(sed -n 's/.*merge job \([0-9]*\) .*/\1/p' "$t/submit2.log")
merge_state=$(scontrol show job -o "$merge_job" 2>/dev/null | grep -o 'JobState=[A-Z_]*')
why=
if [ "$rc" -ne 1 ]; then why="submit.sh exited $rc, not 1"
elif ! grep -q "^failed: shard 2 of 3 .*exit 2" "$t/submit2.log"; then why="submit.sh did not name shard 2"
elif grep -q "^failed: shard [13] of 3" "$t/submit2.log"; then why="submit.sh named a shard that succeeded"
elif ! grep -q "^merge did not run" "$t/submit2.log"; then why="submit.sh did not say the merge did not run"
elif [ "$merge_state" != JobState=CANCELLED ]; then why="merge job $merge_job is ${merge_state:-unknown}, not cancelled"
elif [ -e "$t/failing" ] || [ -e "$t/failing.shards/logs/merge.out" ]; then why="the merge ran"
elif [ ! -f "$t/failing.shards/shard-1/shard-1-of-3.json" ] || [ ! -f "$t/failing.shards/shard-3/shard-3-of-3.json" ]; then
  why="the other shards did not finish"
fi
if [ -z "$why" ]; then
  echo "passed: failed Slurm shard is named and the merge does not run ($(grep '^failed: shard' "$t/submit2.log" | cut -c1-160))"
else
  echo "FAILED: failed Slurm shard is named and the merge does not run: $why"; logs "$t/submit2.log"; failed=1
fi
exit "$failed"

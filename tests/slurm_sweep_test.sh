#!/usr/bin/env bash
# A one-node Slurm cluster on this machine (munged, slurmctld and slurmd on 127.0.0.1 only, a
# generated slurm.conf, everything in a temporary folder): submits a 4-task array sweep with
# scripts/slurm/sweep.sh, waits for it and its merge step, and checks that the merged result
# equals the same sweep run unsharded; then resubmits task 3 alone, which must resume shard 3/4
# with nothing to do (and refuse to guess the shard count without AIF_SHARDS). Exits 77 (CTest: skipped) with a message when Slurm or
# munge is not installed or the daemons cannot start here; 1 when the sweep itself fails.
#
#   tests/slurm_sweep_test.sh build/aif
set -uo pipefail
aif=$(realpath "${1:-build/aif}")
root=$(cd "$(dirname "$0")/.." && pwd)
skip() { echo "SKIP: $*" >&2; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }

for tool in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$tool" >/dev/null 2>&1 ||
    skip "$tool not found (Debian packages slurmctld slurmd slurm-client munge; scripts/install-deps.sh installs them)"
done
[ "$(id -u)" -eq 0 ] || skip "the test cluster runs its daemons as root; run as root"

tmp=$(mktemp -d /tmp/aif-slurm.XXXXXX)
chmod 700 "$tmp"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  rm -rf "$tmp"
}
trap cleanup EXIT
logs() { for f in "$tmp"/*.log; do echo "--- $f" >&2; tail -n 15 "$f" >&2; done; }

# munge with its own key and socket.
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
munged --foreground --force --key-file="$tmp/munge.key" --socket="$tmp/munge.sock" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" \
  >"$tmp/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge.sock" ] && break; sleep 0.1; done
[ -S "$tmp/munge.sock" ] || { cat "$tmp/munged.out" >&2; logs; skip "munged does not start here"; }

# Two free ports on the loopback interface.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
base=$((20000 + ($$ % 400) * 20))
while ! port_free "$base" || ! port_free $((base + 1)); do base=$((base + 2)); done
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=aiftest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf

slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 150); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null | head -n 1)
  case "$state" in idle*|mixed*|allocated*) break ;; esac
  sleep 0.2
done
case "$state" in
  idle*|mixed*|allocated*) ;;
  *) cat "$tmp/slurmctld.out" "$tmp/slurmd.out" >&2; logs
     skip "slurmctld/slurmd do not bring the node up here (state '${state:-none}')" ;;
esac
echo "one-node cluster up: node $host ($cpus CPUs), ports $base/$((base + 1))"

# The sweep: 12 random rooms. Unsharded, then as a 4-task array plus the merge step.
sweep=(--episodes 12 --scenes random --seed 5 --max-steps 1500)
"$aif" eval "${sweep[@]}" --jobs 2 --quiet --out "$tmp/full" || fail "the unsharded sweep failed"
"$aif" report "$tmp/full" --no-plots --out "$tmp/full-report" >"$tmp/full-table.md" || fail "report of the unsharded sweep"

cd "$tmp"
submitted=$(AIF="$aif" SBATCH_ARGS="--cpus-per-task=1" "$root/scripts/slurm/sweep.sh" "$tmp/sweep" 4 "${sweep[@]}") || { logs; fail "sbatch refused the sweep"; }
echo "$submitted"
for _ in $(seq 900); do
  [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -o %i)" ] || { squeue >&2; logs; fail "the jobs did not finish within 180 s"; }
for k in 1 2 3 4; do
  [ -s "$tmp/sweep/shard-$k/summary.json" ] || { cat "$tmp"/sweep/slurm-*.out >&2; logs; fail "shard $k wrote no summary"; }
done
[ -s "$tmp/sweep/report/episodes/aif.jsonl" ] || { cat "$tmp"/sweep/slurm-*.out >&2; logs; fail "the merge step wrote no report"; }

# Equal to the unsharded run: every episode (but its wall time), and the table (but s/episode).
strip() { sed -E 's/,"wall_time_s":[^}]*\}$/}/' "$1" | sort; }
diff <(strip "$tmp/full/episodes.jsonl") <(strip "$tmp/sweep/report/episodes/aif.jsonl") >&2 ||
  fail "the merged episodes differ from the unsharded run"
[ "$(strip "$tmp/full/episodes.jsonl" | wc -l)" -eq 12 ] || fail "expected 12 episodes"
table() { grep '^| aif ' "$1" | sed -E 's/\| [^|]* \|$//'; }
diff <(table "$tmp/full-table.md") <(table "$tmp/sweep/report/report.md") >&2 ||
  fail "the merged table differs from the unsharded run"
grep '^| aif ' "$tmp/sweep/report/report.md"

# Resubmitting one finished task on its own (--array=3, as after a lost node) resumes shard 3/4:
# nothing left to run, no line changed.
before=$(cat "$tmp/sweep/shard-3/episodes.jsonl")
again=$(sbatch --parsable --cpus-per-task=1 --array=3 --output="$tmp/sweep/slurm-again-%A_%a.out" \
  --export=ALL,AIF="$aif",AIF_OUT="$tmp/sweep",AIF_SHARDS=4 "$root/scripts/slurm/eval-array.sbatch" \
  "${sweep[@]}") || { logs; fail "sbatch refused the resubmitted task"; }
again=${again%%;*}
for _ in $(seq 300); do
  [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -o %i)" ] || { squeue >&2; logs; fail "the resubmitted task did not finish within 60 s"; }
[ -s "$tmp/sweep/shard-3/summary.json" ] || { cat "$tmp"/sweep/slurm-again-*.out >&2; fail "the resubmitted task wrote no summary"; }
grep -q '"shard": "3/4"' "$tmp/sweep/shard-3/run.json" || fail "the resubmitted task changed the shard"
[ "$(cat "$tmp/sweep/shard-3/episodes.jsonl")" = "$before" ] ||
  { cat "$tmp"/sweep/slurm-again-*.out >&2; fail "resuming the finished shard changed its episodes"; }
# Without AIF_SHARDS the task refuses to guess N (the array's own count, 1, would make it 3/1).
lone=$(env -u AIF_SHARDS sbatch --parsable --cpus-per-task=1 --array=3 --output="$tmp/sweep/slurm-lone-%A_%a.out" \
  --export=ALL,AIF="$aif",AIF_OUT="$tmp/sweep" "$root/scripts/slurm/eval-array.sbatch" "${sweep[@]}") ||
  { logs; fail "sbatch refused the task without AIF_SHARDS"; }
for _ in $(seq 300); do
  [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
  sleep 0.2
done
grep -q "AIF_SHARDS" "$tmp"/sweep/slurm-lone-*.out ||
  { cat "$tmp"/sweep/slurm-lone-*.out >&2; fail "a task without AIF_SHARDS did not ask for it"; }
[ "$(cat "$tmp/sweep/shard-3/episodes.jsonl")" = "$before" ] || fail "the task without AIF_SHARDS changed shard 3"
echo "PASS: 4 Slurm array tasks + merge == the unsharded run (12 episodes); task 3 resubmitted alone resumes with nothing to do"

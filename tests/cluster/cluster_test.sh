#!/usr/bin/env bash
# cluster_test.sh TFSERVO_CAMPAIGN SOURCE_DIR WORK_DIR [PYTHONPATH]
# Starts a single-node Slurm cluster on this machine from Debian's slurm-wlm
# and munge, nothing of the system's configuration used or touched: its own
# munge key and socket, its own slurm.conf (this machine's CPUs and memory,
# proctrack/linuxproc, task/none, no accounting database), state, spool,
# pid and log files in a temporary folder, free ports. munged, slurmctld and
# slurmd are started here and stopped by their pids on every exit (trap).
# Then:
#   1. a 40-run summary-only campaign (4 methods x 10 paired random starts)
#      with --backend slurm --slurm-array-size 4 --wait, against the same
#      campaign on the local backend: campaign.csv, runs.jsonl, report.md
#      and report.html's runs identical but for the wall times;
#   2. the same campaign submitted held, array tasks 2 and 3 cancelled, the
#      rest released: the collect job reports the 20 runs of the cancelled
#      tasks not run, `--resume --wait` submits exactly those 20 and ends
#      with the local backend's tables;
#   3. with the Python package's folder (PYTHONPATH): the same campaign
#      through tfservo.run_campaign(backend="slurm", options={...,
#      "wait": True}), against the local backend.
# Exit 77 (skipped) when not root or without the Slurm and munge commands.
set -euo pipefail
exe=$1 src=$2 work=$3 python_path=${4:-}

if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the cluster test starts slurmd, which must run as root to run jobs: run it as root"
  exit 77
fi
for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$tool" >/dev/null || {
    echo "SKIP: $tool not found (bash packaging/install-deps.sh installs slurm-wlm and munge)"
    exit 77
  }
done

fail() { echo "FAIL: $*"; exit 1; }

rm -rf "$work" && mkdir -p "$work"
# The munge socket's path must stay short (sockaddr_un): a folder in /tmp.
tmp=$(mktemp -d /tmp/tfservo-cluster.XXXXXX)
chmod 0755 "$tmp"  # munged wants its socket's folder open to all (execute)
stop() {
  local code=$?
  for daemon in slurmd slurmctld munged; do
    [ -f "$tmp/$daemon.pid" ] || continue
    pid=$(cat "$tmp/$daemon.pid")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -9 "$pid" 2>/dev/null || true
    echo "stopped $daemon (pid $pid)"
  done
  if [ $code -ne 0 ]; then
    for log in "$tmp"/log/*.log "$tmp"/munged.log; do
      [ -f "$log" ] && { echo "--- tail $log"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit $code
}
trap stop EXIT

# A port nothing listens on.
free_port() {
  local p
  while true; do
    p=$((20000 + RANDOM % 40000))
    (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return; }
  done
}

echo "--- munged"
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 0400 "$tmp/munge.key"
munged --key-file="$tmp/munge.key" --socket="$tmp/munge.sock" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed"
for _ in $(seq 50); do [ -S "$tmp/munge.sock" ] && break; sleep 0.1; done
munge -S "$tmp/munge.sock" -n | unmunge -S "$tmp/munge.sock" | grep -q "Success" ||
  fail "munge -n | unmunge did not say Success"

echo "--- slurm.conf"
node=$(hostname -s)
cpus=$(nproc)
memory=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/log"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=tfservotest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=tfservo Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
cat "$tmp/slurm.conf"
export SLURM_CONF="$tmp/slurm.conf"

echo "--- slurmctld, slurmd"
slurmctld -f "$SLURM_CONF"
for _ in $(seq 50); do [ -f "$tmp/slurmctld.pid" ] && break; sleep 0.1; done
slurmd -f "$SLURM_CONF" -N "$node"
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.5
done
sinfo
[ "$state" = idle ] || fail "the node is not idle after 30 s (sinfo: '$state')"

# 4 methods x 10 paired random starts, summary-only, exact projection.
campaign="$work/c40.ini"
cat > "$campaign" <<INI
[campaign]
name = cluster40
run_outputs = summary
[random.m]
base = $src/ini/paper-guessed/table1_thresholds.ini
count = 10
seed = 3
set = [features.source=projection]
controller.secondary = none position velocity thresholds
INI

# A campaign's results without its wall times: campaign.csv without the
# wall_time_s column, runs.jsonl without its wall_time_s members, sorted
# (the local backend appends in completion order), report.md without its
# wall-time line, report.html's runs without their wall times.
without_wall_times() {
  local dir=$1
  cut -d, -f1-7,9- "$dir/campaign.csv"
  sed -E 's/"wall_time_s": [^,]*, //' "$dir/runs.jsonl" | sort
  grep -v ' s wall time' "$dir/report.md"
  /usr/bin/python3 -c 'import json, sys
page = open(sys.argv[1]).read()
runs = json.loads(page.split("id=\"tfservo-data\">")[1].split("</script>")[0])
runs.pop("wall")
print(json.dumps(runs, sort_keys=True))' "$dir/report.html"
}
plan_field() { sed -nE "s/^ *\"$2\": \"?([^\",]*)\"?,?$/\1/p" "$1/slurm/plan.json"; }

echo "--- local backend"
"$exe" "$campaign" --out "$work/local" -j 2 --quiet

echo "--- 1. tfservo-campaign --backend slurm --slurm-array-size 4 --wait"
"$exe" "$campaign" --out "$work/slurm" --backend slurm --slurm-array-size 4 --wait ||
  fail "--backend slurm --wait exited with $?"
array=$(plan_field "$work/slurm" array_job)
echo "array job $array:"
scontrol show job -o "$array" |
  sed -E 's/.*(JobId=[0-9]+ ArrayJobId=[0-9]+ ArrayTaskId=[0-9]+).*(JobState=[A-Z]+).*(ExitCode=[0-9:]+).* (NodeList=[^ ]+).*/\1 \2 \3 \4/'
grep -h "task .* of 4 (Slurm job" "$work/slurm/slurm/logs"/task-*.log
[ "$(grep -l "task .* done" "$work/slurm/slurm/logs"/task-"$array"_*.log | wc -l)" -eq 4 ] ||
  fail "not every array task of job $array logged its end"
cat "$work/slurm/slurm/logs"/collect-*.log
diff <(without_wall_times "$work/local") <(without_wall_times "$work/slurm") > "$work/diff1.txt" ||
  { cat "$work/diff1.txt"; fail "the Slurm backend's results differ from the local backend's"; }
echo "identical to the local backend but for the wall times: $(($(wc -l < "$work/local/campaign.csv") - 1)) runs"

echo "--- 2. held, tasks 2 and 3 cancelled, released; then --resume --wait"
"$exe" "$campaign" --out "$work/resume" --backend slurm --slurm-array-size 4 --slurm-sbatch-arg=--hold
array=$(plan_field "$work/resume" array_job)
collect=$(plan_field "$work/resume" collect_job)
scancel "${array}_2" "${array}_3"
scontrol release "$array"
scontrol release "$collect"
for _ in $(seq 120); do
  [ -z "$(squeue -h -j "$array,$collect" 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$array,$collect" 2>/dev/null)" ] || fail "jobs $array $collect still queued after 60 s"
scontrol show job -o "$collect" | sed -E 's/.*(JobId=[0-9]+).*(JobState=[A-Z]+).*(ExitCode=[0-9:]+).*/collect \1 \2 \3/'
cat "$work/resume/slurm/logs/collect-$collect.log"
grep -q "20 runs not run or interrupted" "$work/resume/slurm/logs/collect-$collect.log" ||
  fail "the collect job after the cancelled tasks did not report their 20 runs"
[ "$(grep -c ',not_run,' "$work/resume/campaign.csv")" -eq 20 ] || fail "campaign.csv has not 20 not_run runs"
"$exe" "$campaign" --out "$work/resume" --backend slurm --resume --wait || fail "--resume --wait exited with $?"
resubmitted=$(sed -n '/"todo": \[/,/\]/p' "$work/resume/slurm/plan.json" | grep -c '^ *[0-9]')
[ "$resubmitted" -eq 20 ] || fail "--resume submitted $resubmitted runs, not the 20 missing ones"
echo "--resume submitted the $resubmitted missing runs (submission $(plan_field "$work/resume" submission), array job $(plan_field "$work/resume" array_job))"
diff <(without_wall_times "$work/local") <(without_wall_times "$work/resume") > "$work/diff2.txt" ||
  { cat "$work/diff2.txt"; fail "the resumed Slurm campaign differs from the local backend's"; }
echo "resumed: identical to the local backend but for the wall times"

if [ -n "$python_path" ]; then
  echo "--- 3. tfservo.run_campaign(backend=\"slurm\", options={\"slurm-array-size\": 2, \"wait\": True})"
  # Its jobs run the tfservo-campaign of PATH: this build's.
  PATH="$(dirname "$exe"):$PATH" PYTHONPATH="$python_path" /usr/bin/python3 -c 'import sys, tfservo
result = tfservo.run_campaign(sys.argv[1], out=sys.argv[2], backend="slurm", options={"slurm-array-size": 2, "wait": True})
s = result.submission
assert (s.runs, s.array_size) == (40, 2), s
assert sum(g["runs"] for g in result.groups) == 40, result.groups
print("submitted", s)' "$campaign" "$work/python" || fail "tfservo.run_campaign(backend=\"slurm\") failed"
  diff <(without_wall_times "$work/local") <(without_wall_times "$work/python") > "$work/diff3.txt" ||
    { cat "$work/diff3.txt"; fail "the Slurm campaign from Python differs from the local backend's"; }
  echo "from Python: identical to the local backend but for the wall times"
fi
echo "cluster_test: passed"

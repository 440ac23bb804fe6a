#!/usr/bin/env bash
# The Slurm backend against a real Slurm: a single-node cluster (munged, slurmctld, slurmd) in a
# temporary folder, a small experiment (small room, 2 seeds, 2 conditions, one `from` stage) run
# through `--backend slurm` and through `--backend local`, and the two folders compared: the same
# cells, byte for byte, apart from the time measurements (`experiment compare`). Needs root.
# Usage: scripts/slurm_test.sh [RLPR_LAB_BINARY]   (default build/ci/rlpr-lab)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-build/ci/rlpr-lab}")
[ -x "$bin" ] || { echo "slurm_test: no rlpr-lab binary at $bin" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || { echo "slurm_test: needs root (it starts munged and the Slurm daemons)" >&2; exit 1; }

missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -q
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

tmp=$(mktemp -d /tmp/rlpr-slurm.XXXXXX)
chmod 755 "$tmp"
teardown() {
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 1
  rm -rf "$tmp"
}
trap teardown EXIT

# munged with its own key and socket in the temporary folder (nothing in /etc changes).
mkdir -p "$tmp/munge"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed"

# Ports of their own, so two tests on one machine do not meet.
port=$((17000 + RANDOM % 2000))
host=$(hostname)
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF="$tmp/slurm.conf"
cat > "$SLURM_CONF" <<EOF
ClusterName=rlprtest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) RealMemory=100 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -L "$tmp/slurmctld.log"
slurmd -L "$tmp/slurmd.log"
for i in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  [ "$i" -eq 60 ] && { echo "slurm_test: the node never became idle" >&2; cat "$tmp"/*.log >&2; exit 1; }
  sleep 0.5
done

cat > "$tmp/slurm-test.json" <<'EOF'
{
  "format": "rlpr-experiment", "version": 1, "name": "slurm-test", "title": "Slurm backend test",
  "seeds": 2,
  "set": {"map": "tests/app/data/small_room.json", "episodes": 300, "eval.every": 100,
          "eval.starts": 10},
  "groups": [
    {"name": "learn", "axes": [{"name": "method", "levels": [
      {"name": "tstc", "set": {"method": "tstc"}}, {"name": "plain", "set": {"method": "plain"}}]}]},
    {"name": "noisy", "kind": "eval", "from": "learn", "set": {"motion.zeta": 0.3},
     "axes": [{"name": "method", "levels": [{"name": "tstc"}, {"name": "plain"}]}]}
  ]
}
EOF

"$bin" experiment run "$tmp/slurm-test.json" --backend slurm --slurm-args "--time=10" \
  --out "$tmp/slurm-run"
for i in $(seq 240); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  [ "$i" -eq 240 ] && { echo "slurm_test: jobs still queued after 2 minutes" >&2; squeue >&2; exit 1; }
  sleep 0.5
done
grep -q "8 cells: 8 done" "$tmp/slurm-run/slurm/report.out" &&
  [ -f "$tmp/slurm-run/report.md" ] || {
  echo "slurm_test: the report job did not see every cell done or wrote no report.md" >&2
  cat "$tmp/slurm-run/slurm/"*.out >&2
  exit 1
}
"$bin" experiment run "$tmp/slurm-test.json" --backend local --quiet --out "$tmp/local-run"
"$bin" experiment compare "$tmp/slurm-run" "$tmp/local-run"
echo "slurm_test: ok (the Slurm backend's cells equal the local backend's)"

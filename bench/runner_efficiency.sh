#!/bin/bash
# Parallel efficiency of the experiment runner's local backend: the same eight cells
# (bench/runner-efficiency.json) with --jobs 1 and with --jobs 2, wall time of each, their ratio,
# and the runner's own overhead per cell. Run it on an otherwise quiet machine with two cores.
#
#   bash bench/runner_efficiency.sh [RLPR_LAB_BINARY]   (default build/release/rlpr-lab)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/release/rlpr-lab}
[ -x "$bin" ] || { echo "runner_efficiency: $bin: no such program (build it first)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A wall
for jobs in 1 2; do
  start=$(date +%s.%N)
  "$bin" experiment run bench/runner-efficiency.json --jobs "$jobs" --out "$tmp/j$jobs" \
    > "$tmp/j$jobs.log" 2>&1
  end=$(date +%s.%N)
  wall[$jobs]=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  printf 'jobs %d: %.1f s wall; %s\n' "$jobs" "${wall[$jobs]}" \
    "$(grep -o 'runner overhead.*' "$tmp/j$jobs.log" || echo 'no overhead line')"
done
# The same cells whatever the number of workers: identical curves.
for c in "$tmp"/j1/cells/*/; do
  k=$(basename "$c")
  cmp -s "$c/eval.csv" "$tmp/j2/cells/$k/eval.csv" ||
    { echo "runner_efficiency: cell $k differs between 1 and 2 jobs" >&2; exit 1; }
done
printf 'speed-up of 2 jobs over 1: %.2f x (target >= 1.8)\n' \
  "$(awk -v a="${wall[1]}" -v b="${wall[2]}" 'BEGIN { print a / b }')"

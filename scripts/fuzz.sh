#!/usr/bin/env bash
# Builds the libFuzzer targets (clang 14, ASan + UBSan; only the loader libraries and the
# targets) and runs each for SECONDS (default 60) from the seed corpus in fuzz/corpus/NAME.
# New inputs go to build/fuzz/corpus/NAME (kept between runs), crashes to build/fuzz/artifacts.
# Prints executions, corpus size and the outcome per target; exits 1 if any target failed.
#   scripts/fuzz.sh [SECONDS]        FUZZ_TARGETS="map_json config" scripts/fuzz.sh 600
#   FUZZ_RUNS=1000000 scripts/fuzz.sh   runs each target for a number of executions instead
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
targets=${FUZZ_TARGETS:-"map_json ros_map image config agent_table mesh_slice"}
source scripts/ccache_launcher.sh
cmake --preset fuzz "${launcher[@]}" >/dev/null
build=()
for t in $targets; do build+=("fuzz_$t"); done
cmake --build build/fuzz -j "$(nproc)" --target "${build[@]}"
mkdir -p build/fuzz/artifacts
failed=0
for t in $targets; do
  work=build/fuzz/corpus/$t
  mkdir -p "$work"
  log=build/fuzz/fuzz_$t.log
  limit=(-max_total_time="$seconds")
  [ -n "${FUZZ_RUNS:-}" ] && limit=(-runs="$FUZZ_RUNS")
  start=$(date +%s)
  # -timeout: one input taking longer is a hang; -rss_limit_mb: memory blow-ups are crashes.
  if ./build/fuzz/fuzz/fuzz_$t "$work" "fuzz/corpus/$t" "${limit[@]}" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="build/fuzz/artifacts/${t}-" >"$log" 2>&1; then
    outcome=ok
  else
    outcome=FAILED
    failed=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  printf 'fuzz %-12s %-6s %10s executions in %4ss, corpus %s files\n' "$t" "$outcome" \
    "${execs:-?}" "$(( $(date +%s) - start ))" "$(find "$work" -type f | wc -l)"
  if [ "$outcome" != ok ]; then grep -E "ERROR|SUMMARY|violated|artifact" "$log" | head -20; fi
done
exit $failed

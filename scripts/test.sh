#!/usr/bin/env bash
# The test command: installs the dependencies, builds with warnings as errors and runs every test,
# then builds again with AddressSanitizer + UndefinedBehaviorSanitizer and runs the tests there
# (long learning runs excluded), then runs each extra check in scripts/ci/ (in name order).
# Prints the time of every step at the end.
#   RLPR_SKIP_ASAN=1      leave the sanitizer pass out
#   RLPR_CI_SKIP=REGEX    leave out the extra checks whose name matches (e.g. 'slurm|fuzz')
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
times=()
report() {
  [ ${#times[@]} -eq 0 ] && return
  echo "step times:"
  printf '%s\n' "${times[@]}"
}
trap report EXIT
step() {
  local name=$1 start=$SECONDS
  shift
  echo "== $name"
  "$@"
  times+=("$(printf '  %-24s %5d s' "$name" $((SECONDS - start)))")
}
build() { cmake --preset "$1" >/dev/null && cmake --build --preset "$1" -j "$jobs"; }

step setup bash scripts/setup.sh
step layers bash scripts/check_layers.sh
step build-ci build ci
step test-ci ctest --preset ci -j "$jobs"
if [ "${RLPR_SKIP_ASAN:-0}" != "1" ]; then
  step build-asan build asan
  # Every suite runs here, the GL and GUI ones included, with LeakSanitizer on (the preset's
  # LSAN_OPTIONS: scripts/lsan.supp, Mesa frames only); RLPR_ASAN_EXCLUDE=REGEX leaves suites
  # out by hand.
  step test-asan ctest --preset asan -j "$jobs" ${RLPR_ASAN_EXCLUDE:+-E "$RLPR_ASAN_EXCLUDE"}
fi
# Extra checks: each script builds only the targets it runs (the ci tree is built already).
for check in scripts/ci/*.sh; do
  [ -e "$check" ] || continue
  name=$(basename "$check" .sh)
  if [ -n "${RLPR_CI_SKIP:-}" ] && [[ "$name" =~ $RLPR_CI_SKIP ]]; then
    echo "== $name (skipped: RLPR_CI_SKIP)"
    continue
  fi
  step "$name" bash "$check"
done

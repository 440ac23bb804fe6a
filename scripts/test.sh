#!/usr/bin/env bash
# Installs dependencies, builds with warnings as errors, runs the whole test suite, then runs the
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer (long learning runs excluded).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_layers.sh
jobs=$(nproc)
cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs"
if [ "${RLPR_SKIP_ASAN:-0}" != "1" ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  # Every suite runs here, the GL and GUI ones included (the preset sets detect_leaks=0 for
  # Mesa's allocations); RLPR_ASAN_EXCLUDE=REGEX leaves suites out by hand.
  ctest --preset asan -j "$jobs" ${RLPR_ASAN_EXCLUDE:+-E "$RLPR_ASAN_EXCLUDE"}
fi

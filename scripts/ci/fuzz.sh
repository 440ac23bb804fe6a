#!/usr/bin/env bash
# CI pass: builds only the libFuzzer targets and runs each for RLPR_FUZZ_SECONDS (default 15)
# from the seed corpus; fails on any crash, hang, leak or sanitizer report. The long run of the
# same targets: scripts/fuzz.sh 3600, or FUZZ_RUNS=1000000 scripts/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$(date +%s)
bash scripts/fuzz.sh "${RLPR_FUZZ_SECONDS:-15}"
echo "fuzz pass: $(( $(date +%s) - start )) s wall"

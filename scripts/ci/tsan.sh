#!/usr/bin/env bash
# CI pass: ThreadSanitizer (gcc, preset tsan) on the threaded code: the live trainer and the live
# view driven headless (LiveTrainer.*, LiveVideo.*, LiveTest.*), `train --runs` (Cli.*Runs*,
# Resume.*), the experiment runner with its worker processes (ExperimentRunner.*,
# ExperimentCommand.*) and `video`, whose frames encode on a worker thread
# (RenderCli.TrainedRunGivesQFieldPlotAndVideo). Builds only the build preset's targets (those test binaries and the
# rlpr-lab they run); the test preset's filter picks the tests. Any report fails its test
# (TSAN_OPTIONS halt_on_error=1; suppressions: scripts/tsan.supp, Mesa frames only).
# Cost on 2 cores (shared while measured): the 28 tests 186 s wall; the build from an empty
# ccache about 900 s CPU (lab, gui, engine, rl, rlpr-lab and four test programs), a few tens of
# seconds with a warm one.
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$SECONDS
source scripts/ccache_launcher.sh
cmake --preset tsan "${launcher[@]}" >/dev/null
cmake --build --preset tsan -j "$(nproc)"
built=$SECONDS
ctest --preset tsan -j "$(nproc)"
echo "tsan pass: build $((built - start)) s, tests $((SECONDS - built)) s wall"

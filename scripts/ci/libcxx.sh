#!/usr/bin/env bash
# CI pass: determinism across standard libraries. Builds the determinism check
# (tests/determinism/determinism_check.cpp) with clang 14 and libc++ (preset libcxx: only base,
# rl, engine_map, engine_sim and lab_train, -O2, warnings as errors) and runs it: the world hash
# and the eval.csv and episode hashes of the pinned training run must equal the pins the gcc +
# libstdc++ build is held to (tests/determinism/pins.h). Cost: docs/reliability.md,
# "Determinism across standard libraries".
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$SECONDS
source scripts/ccache_launcher.sh
cmake --preset libcxx "${launcher[@]}" >/dev/null
cmake --build --preset libcxx -j "$(nproc)"
built=$SECONDS
build/libcxx/tests/determinism/determinism_check
echo "libcxx pass: build $((built - start)) s, check $((SECONDS - built)) s wall"

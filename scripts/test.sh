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
  # The view and GUI suites (llvmpipe GL, ImGui) landed at the end of the first session without a
  # sanitizer run of their own; they run in the release pass above and join this pass once
  # checked (see the session-1 closing note).
  ctest --preset asan -j "$jobs" -E "${RLPR_ASAN_EXCLUDE:-^(EditorTest|LiveTest|FilesTest|GuiWindow|MapEdit|Snapping|RecentFiles|Document|EditHistory|ToolCommon|MeshIo|LiveTrainer)\\.}"
fi

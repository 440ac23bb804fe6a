#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds rlpr-lab and runs the main job on the default map:
# with a display the editor opens; without one the headless demo trains and writes its outputs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target rlpr-lab
exec ./build/release/rlpr-lab "$@"

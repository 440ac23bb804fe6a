#!/usr/bin/env bash
# Writes the sweep's generated floors, maps/sweep/NAME.json, from maps/sweep/sweep.txt, and
# prints each floor's episode cap (episode.max_steps, maps/README.md).
# Usage: scripts/gen_sweep.sh [RLPR_LAB_BINARY] [OUT_DIR]   (defaults: build/ci/rlpr-lab, maps/sweep)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/ci/rlpr-lab}"
out="${2:-$root/maps/sweep}"
mkdir -p "$out"
while read -r name flags; do
  case "$name" in ''|'#'*) continue ;; esac
  # shellcheck disable=SC2086  # the flags are words of the manifest line
  "$bin" map generate $flags --name "$name" --out "$out/$name.json"
done < "$root/maps/sweep/sweep.txt"

#!/usr/bin/env bash
# Every shipped experiment (experiments/*.json) end to end in --quick, into one folder, then its
# reports without figures: each claim file parses, expands, runs and is reported. Budget: 6
# minutes wall on 2 cores.
set -euo pipefail
out=$(mktemp -d /tmp/rlpr-experiments.XXXXXX)
trap 'rm -rf "$out"' EXIT
build/ci/rlpr-lab experiment run all --quick --out "$out/all"
build/ci/rlpr-lab experiment report "$out/all" --no-figures

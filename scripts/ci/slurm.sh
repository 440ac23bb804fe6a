#!/usr/bin/env bash
# The Slurm backend against a real single-node Slurm (root; installs slurm-wlm and munge itself).
set -euo pipefail
exec bash scripts/slurm_test.sh build/ci/rlpr-lab

#!/usr/bin/env bash
# The README's main command: set up, build, and run the validation report on the shipped data
# sets. The report goes to out/report (this script's own output folder, replaced each run); the
# exit code is the report's: 0 all accuracy gates passed, 1 a gate failed, 2 bad input.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
build/bin/roughsphere report --out out/report --force

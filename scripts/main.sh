#!/usr/bin/env bash
# The README's main command: set up, build, and run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
# Until the validation report exists (issue 6), the main job demonstrates `solve`.
build/bin/roughsphere solve --model hertz --rho 25mm --Eprime 112GPa --sigma 1um --F 50N
build/bin/roughsphere solve --model compact --rho 25mm --Eprime 112GPa --sigma 1um --F 50N

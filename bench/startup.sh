#!/usr/bin/env bash
# Start-up of a fresh `roughsphere` process (issue 16: `solve --model compact` in at most 5 ms),
# beside /bin/true as the machine's floor, with the load average before and after (the machine
# is shared: quote the load with every figure). Needs hyperfine (scripts/setup.sh installs it).
# Usage: bash bench/startup.sh [build/bin/roughsphere]
set -euo pipefail
cli=${1:-build/bin/roughsphere}
contact="--rho 25mm --Eprime 112GPa --sigma 1um --F 50N"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
hyperfine -N --warmup 5 --runs 40 /bin/true \
  "$cli solve --model compact $contact" \
  "$cli solve --model hertz $contact"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
# Where the time goes: the dynamic loader's share and the libraries mapped.
LD_DEBUG=statistics "$cli" solve --model compact $contact 2>&1 >/dev/null | grep -E "startup time|relocation|load objects" || true
echo "shared libraries mapped: $(ldd "$cli" | wc -l)"

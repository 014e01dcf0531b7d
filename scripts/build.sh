#!/usr/bin/env bash
# Configures and builds roughsphere into build/ (Release). Extra arguments go to cmake's configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/compiler_cache.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${compiler_cache_args[@]}" "$@" >/dev/null
cmake --build build -j "$(nproc)"

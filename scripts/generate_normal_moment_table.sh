#!/usr/bin/env bash
# Regenerates model/src/normal_moment_3_2_table.inc, the F_{3/2} table of the Greenwood-Tripp law
# (normal_moment_table.hpp), from its quadrature. Run after changing the quadrature or the table's
# span; tests/model/test_normal_moment_table.cpp fails until the shipped file matches.
# Usage: bash scripts/generate_normal_moment_table.sh [build-dir, default build]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cmake --build "$build" --target print_normal_moment_table
"$build/bin/print_normal_moment_table" > model/src/normal_moment_3_2_table.inc.new
mv model/src/normal_moment_3_2_table.inc.new model/src/normal_moment_3_2_table.inc
echo "wrote model/src/normal_moment_3_2_table.inc ($(wc -l < model/src/normal_moment_3_2_table.inc) lines)"

#!/usr/bin/env bash
# Installs the Debian 12 packages roughsphere builds and tests with. Idempotent: when every
# package is already installed it only checks (well under a second) and changes nothing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev        # model: dense linear algebra (full numerical model)
  libceres-dev         # fitting: least squares with automatic derivatives
  libhdf5-dev hdf5-tools  # datasets: the store, and h5dump for its tests
  python3-h5py         # datasets tests: the files are readable and writable by h5py
  catch2               # tests (v2.13 on Debian 12)
  libbenchmark-dev     # bench/: Google Benchmark
  libfmt-dev           # formatting of tables and messages
  libcli11-dev         # the roughsphere command line
  nlohmann-json3-dev   # JSON output (the CLI contract) and coefficient files
  libtoml11-dev        # TOML metadata, gates and scene files
  nettle-dev           # datasets: SHA-256 of an imported CSV, stored in the set's provenance
  gnuplot-nox          # reports: SVG plots
  chromium             # tests: the report page rendered headless
  clang libclang-rt-14-dev  # scripts/harden.sh: ASan/UBSan build and the libFuzzer harnesses
  ccache               # scripts/compiler_cache.sh: unchanged files are not compiled again
  pybind11-dev python3-pybind11  # python/: the Python module roughsphere
  python3-numpy        # python/: array inputs and results of the Python module
  python3-pytest       # tests/python: the Python module's test suite (run by CTest)
  python3-matplotlib   # examples/python/compare_models.py, run by tests/python
  hyperfine            # bench/startup.sh: start-up time of a fresh roughsphere process (issue 16)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

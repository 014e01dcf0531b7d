#!/usr/bin/env bash
# Runs every libFuzzer harness (BUILD_DIR/bin/fuzz_*) for a bounded time, one after another, each
# on a COPY of its seed corpus and regression inputs (fuzz/corpus/<name>, fuzz/regressions/<name>),
# so the repository is never modified, and with its dictionary fuzz/dict/<name>.dict if any.
# Prints the executions and the result per harness and exits non-zero when any harness found a
# crash, a leak, a timeout or an out-of-memory, printing where the offending input was kept.
#
# usage: scripts/fuzz.sh BUILD_DIR SECONDS_PER_HARNESS [NAME...]
#   BUILD_DIR   a build configured with CC=clang CXX=clang++ -DROUGHSPHERE_FUZZ=ON
#   NAME        run only these harnesses (e.g. csv_import scene); default: every fuzz_* binary.
#               NAME:RUNS sets that harness's execution budget (overrides ROUGHSPHERE_FUZZ_RUNS).
# Environment: ROUGHSPHERE_FUZZ_WORK=DIR keeps the working corpora and artifacts there (created if
# needed) instead of a fresh temporary directory that is removed when every harness passed.
#   ROUGHSPHERE_FUZZ_SEED=N   libFuzzer's -seed (default: a new random seed each run)
#   ROUGHSPHERE_FUZZ_RUNS=N   stop each harness after N executions (-runs); SECONDS still caps it.
# With both set, a run is reproducible: the same code tries the same inputs in the same order, so
# a gate built on it (scripts/harden.sh) passes or fails by the code, not by luck or machine speed
# (a slower machine that hits the time cap tries a prefix of the same sequence). Exploratory
# fuzzing leaves them unset and runs longer.
set -euo pipefail

if [[ $# -lt 2 ]] || ! [[ $2 =~ ^[0-9]+$ ]] || [[ $2 -eq 0 ]]; then
  echo "usage: $0 BUILD_DIR SECONDS_PER_HARNESS [NAME...]" >&2
  exit 2
fi
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
seconds=$2
shift 2
seed=${ROUGHSPHERE_FUZZ_SEED:-}
runs=${ROUGHSPHERE_FUZZ_RUNS:-}
for value in "$seed" "$runs"; do
  if [[ -n $value ]] && ! [[ $value =~ ^[0-9]+$ && $value -gt 0 ]]; then
    echo "fuzz.sh: ROUGHSPHERE_FUZZ_SEED and ROUGHSPHERE_FUZZ_RUNS must be positive integers (got '$value')" >&2
    exit 2
  fi
done

declare -A runs_of=()
if [[ $# -gt 0 ]]; then
  binaries=()
  for arg in "$@"; do
    name=${arg%%:*}
    if [[ $arg == *:* ]]; then
      runs_of[$name]=${arg#*:}
      if ! [[ ${runs_of[$name]} =~ ^[0-9]+$ && ${runs_of[$name]} -gt 0 ]]; then
        echo "fuzz.sh: '$arg': the runs after ':' must be a positive integer" >&2
        exit 2
      fi
    fi
    binaries+=("$build/bin/fuzz_$name")
  done
else
  shopt -s nullglob
  binaries=("$build"/bin/fuzz_*)
  shopt -u nullglob
fi
if [[ ${#binaries[@]} -eq 0 ]]; then
  echo "fuzz.sh: no fuzz_* binaries in $build/bin (configure with -DROUGHSPHERE_FUZZ=ON and build)" >&2
  exit 2
fi
for bin in "${binaries[@]}"; do
  [[ -x $bin ]] || { echo "fuzz.sh: $bin is not built" >&2; exit 2; }
done

if [[ -n ${ROUGHSPHERE_FUZZ_WORK:-} ]]; then
  work=$ROUGHSPHERE_FUZZ_WORK
  mkdir -p "$work"
  keep=1
else
  work=$(mktemp -d "${TMPDIR:-/tmp}/roughsphere-fuzz.XXXXXX")
  keep=0
fi

failed=0
summary=()
for bin in "${binaries[@]}"; do
  name=$(basename "$bin")
  name=${name#fuzz_}
  runs=${runs_of[$name]:-${ROUGHSPHERE_FUZZ_RUNS:-}}
  corpus=$work/$name/corpus
  artifacts=$work/$name/artifacts
  log=$work/$name/fuzz.log
  rm -rf "${work:?}/$name"
  mkdir -p "$corpus" "$artifacts" "$work/$name/tmp"
  # The harnesses' per-process scratch directories (left behind by a crash) go here too.
  export ROUGHSPHERE_FUZZ_TMPDIR=$work/$name/tmp
  # The seeds and the regression inputs, copied flat (libFuzzer adds its finds to this directory).
  for dir in "$repo/fuzz/corpus/$name" "$repo/fuzz/regressions/$name"; do
    if [[ -d $dir ]]; then
      find "$dir" -type f -exec cp {} "$corpus/" \;
    fi
  done

  timeout=10
  options=()
  if [[ $name == hdf5 ]]; then
    # The seeds are whole HDF5 files (up to about 140 KB). Each reader probes the input in a forked
    # child first, stopped after the harness's ReadOptions deadline (2 s) with a DataError. The
    # harness calls two readers, so an input on which HDF5 loops takes 2 x 2 s by design:
    # libFuzzer's timeout lies above that, or the library's documented containment of an HDF5
    # hang would be reported as a hang of ours.
    timeout=15
    options+=(-max_len=160000)
  fi
  if [[ -f $repo/fuzz/dict/$name.dict ]]; then
    options+=(-dict="$repo/fuzz/dict/$name.dict")
  fi
  [[ -z $seed ]] || options+=(-seed="$seed")
  [[ -z $runs ]] || options+=(-runs="$runs")
  options+=(-max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix="$artifacts/")

  echo "=== fuzz_$name: $seconds s${runs:+ or $runs runs}${seed:+, seed $seed}, corpus $(find "$corpus" -type f | wc -l) files"
  status=0
  "$bin" "${options[@]}" "$corpus" >"$log" 2>&1 || status=$?

  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  # Any artifact is a finding, even when libFuzzer exited 0 (a forked child, such as the HDF5
  # readers' probe, can still write one: libFuzzer's -malloc_limit_mb check runs there too).
  # slow-unit-* files are reported but are not failures.
  findings=$(find "$artifacts" -type f ! -name 'slow-unit-*' | sort)
  slow=$(find "$artifacts" -type f -name 'slow-unit-*' | wc -l)
  if [[ $status -ne 0 || -n $findings ]]; then
    result="FAILED (exit $status)"
    failed=1
    echo "fuzz_$name FAILED (exit $status); log: $log"
    grep -E '^(==[0-9]+==ERROR|SUMMARY|roughsphere fuzz:|ALARM|.*deadly signal)' "$log" | head -20 || true
    for f in $findings; do echo "  input kept: $f"; done
    [[ -n $findings ]] || echo "  (no artifact: see the log)"
  else
    result="ok"
  fi
  [[ $slow -eq 0 ]] || result="$result, $slow slow unit(s) in $artifacts"
  if [[ -n $runs && -n ${execs:-} && $execs -lt $runs && $status -eq 0 ]]; then
    result="$result (time cap: $execs of $runs runs)"
  fi
  line=$(printf '%-12s %10s execs%s %8s exec/s  %s' "$name" "${execs:-?}" "${runs:+ of $runs}" "${rate:-?}" "$result")
  echo "$line"
  summary+=("$line")
done

echo "=== summary (at most $seconds s per harness${seed:+, seed $seed})"
printf '%s\n' "${summary[@]}"
if [[ $failed -ne 0 ]]; then
  echo "fuzz.sh: findings kept in $work"
  exit 1
fi
if [[ $keep -eq 0 ]]; then
  rm -rf "$work"
else
  echo "fuzz.sh: working corpora in $work"
fi

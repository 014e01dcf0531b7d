"""Overhead of the Python bindings against the C++ figures of bench/bench_compact.cpp.

Not a test: run it by hand on a quiet machine and compare with
    build/bench/bench_compact --benchmark_filter=BM_compact_full_evaluation \\
        --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py
It prints medians over repetitions, wall and CPU time (on a loaded machine the CPU time is the
fairer figure; Google Benchmark prints both too): one scalar compact() call, and one array call
of 10^6 compact contacts on 1 and 2 threads (per contact), and the same contacts
through hertz() for the cost of the array machinery around the cheapest model. An array call
writes 12 result arrays of 10^6 doubles (96 MB, first-touch page faults included).
"""
import statistics
import time

import numpy as np

import roughsphere as rs

CASE = (25e-3, 112e9, 1e-6, 0.1, 50.0)  # bench_compact's reference case (F 50 N)


def median_seconds(fn, repeat, number=1):
    """Median wall time and median CPU time (all threads of the process) per call."""
    wall, cpu = [], []
    for _ in range(repeat):
        w, c = time.perf_counter(), time.process_time()
        for _ in range(number):
            fn()
        wall.append((time.perf_counter() - w) / number)
        cpu.append((time.process_time() - c) / number)
    return statistics.median(wall), statistics.median(cpu)


def main():
    wall, cpu = median_seconds(lambda: rs.compact(*CASE), repeat=7, number=20000)
    print(f"scalar compact() call                  {wall * 1e6:8.2f} us wall, {cpu * 1e6:8.2f} us CPU per call")
    loads = np.linspace(1.0, 100.0, 1_000_000)
    for threads in (1, 2):
        wall, cpu = median_seconds(lambda: rs.compact(25e-3, 112e9, 1e-6, 0.1, loads, threads=threads), repeat=5)
        name = f"{threads} thread" + ("s" if threads > 1 else "")
        print(f"compact(), 10^6 contacts, {name:10s}   {wall * 1e9 / loads.size:8.1f} ns wall, "
              f"{cpu * 1e9 / loads.size:8.1f} ns CPU per contact")
    wall, cpu = median_seconds(lambda: rs.hertz(25e-3, 112e9, 1e-6, 0.1, loads, threads=1), repeat=5)
    print(f"hertz(), 10^6 contacts, 1 thread         {wall * 1e9 / loads.size:8.1f} ns wall, "
          f"{cpu * 1e9 / loads.size:8.1f} ns CPU per contact")
    print(f"(time.perf_counter resolution {time.get_clock_info('perf_counter').resolution:g} s)")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Mutation check: do the tests catch a wrong number?

Applies each fault of tests/mutations.tsv alone (an exact text replaced in one source file),
rebuilds (make/ninja rebuild only what depends on the changed file), runs the test suite without
the golden byte-for-byte tests, records which tests failed, and restores the file. A mutation is
caught when at least one test fails. Writes a Markdown table (default tests/MUTATIONS.md's
results block) and exits 1 when any mutation survived.

  scripts/mutate.sh                       every mutation, the whole suite (about 1-3 min each)
  scripts/mutate.sh --only eq20-c2,unit-mm
  scripts/mutate.sh --binaries A,B --first   per fault, build and run A, then B, ... only until one
                                          test fails (Catch2 --abort): "caught by" names the first
                                          catcher; the full list of 29 in minutes, not hours
  scripts/mutate.sh --quick               CI's subset (tests/MUTATIONS.md, "## CI subset"): each
                                          mutation against one test binary and Catch2 filter
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Golden files compare bytes with a stored copy: any change at all fails them, so they prove
# nothing about whether a wrong number would be noticed. They are excluded.
GOLDEN = "byte for byte"


def read_mutations(path):
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            cells = line.split("\t")
            if len(cells) != 5:
                sys.exit(f"{path}:{number}: expected 5 tab-separated cells, found {len(cells)}")
            rows.append(dict(zip(("id", "file", "old", "new", "what"), cells)))
    return rows


def run(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, text=True, capture_output=True, **kw)


def build(build_dir, targets=None):
    cmd = ["cmake", "--build", build_dir, "-j", str(os.cpu_count() or 2)]
    for t in targets or []:
        cmd += ["--target", t]
    r = run(cmd)
    return r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]


def failed_tests(build_dir, timeout=900):
    """Runs ctest (minus the golden tests); returns (names of failed tests, number run)."""
    junit = os.path.join(build_dir, "mutate-ctest.xml")
    cmd = ["ctest", "--test-dir", build_dir, "-j", str(os.cpu_count() or 2), "-E", GOLDEN,
           "--timeout", "600", "--output-junit", junit, "--no-tests=error"]
    try:
        run(cmd, timeout=timeout)
    except subprocess.TimeoutExpired:
        return ["(ctest timed out)"], 0
    if not os.path.exists(junit):
        return ["(ctest wrote no result)"], 0
    cases = ET.parse(junit).getroot().iter("testcase")
    failed, count = [], 0
    for case in cases:
        count += 1
        if case.get("status") not in ("run", "passed") or case.find("failure") is not None:
            failed.append(case.get("name"))
    os.remove(junit)
    return failed, count


def failed_in_binaries(build_dir, binaries, first=False):
    """Runs whole test binaries (Catch2's JUnit reporter); returns 'binary: test case' per failure.
    first: build each binary just before it runs, abort it at its first failure and stop there."""
    failed = []
    for binary in binaries:
        exe = os.path.join(build_dir, "bin", binary)
        report = os.path.join(build_dir, f"mutate-{binary}.xml")
        if first:
            ok, _ = build(build_dir, [binary])
            if not ok:
                return [f"{binary}: (does not compile)"]
        try:
            r = run([exe, "--reporter", "junit", "--out", report] + (["--abort"] if first else []), timeout=900)
        except subprocess.TimeoutExpired:
            failed.append(f"{binary}: (timed out)")
            continue
        if r.returncode == 0:
            continue
        try:
            names = [c.get("name") for c in ET.parse(report).getroot().iter("testcase")
                     if c.find("failure") is not None or c.find("error") is not None]
        except (ET.ParseError, OSError):
            names = []
        failed += [f"{binary}: {n}" for n in names] or [f"{binary}: (exit {r.returncode})"]
        if first:
            break
    return failed


def apply(m):
    path = os.path.join(ROOT, m["file"])
    with open(path, encoding="utf-8") as f:
        text = f.read()
    n = text.count(m["old"])
    if n != 1:
        raise SystemExit(f"mutation {m['id']}: the text occurs {n} times in {m['file']} (must be once)")
    backup = path + ".mutate-backup"
    shutil.copy2(path, backup)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text.replace(m["old"], m["new"]))
    return path, backup


def restore(path, backup):
    shutil.copy2(backup, path)
    os.remove(backup)
    os.utime(path)  # newer than the mutated objects: the next build recompiles them


def quick_subset(md_path):
    """CI's subset, from the section '## CI subset' of MUTATIONS.md: lines
    - `ID`: TEST_BINARY CATCH_FILTER
    Mutation id -> (binary, Catch2 test-name filter). Only that binary is rebuilt and run."""
    subset, inside = {}, False
    with open(md_path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("## "):
                inside = line.strip() == "## CI subset"
                continue
            m = re.match(r"^- `([^`]+)`: (\S+) (.+)$", line.strip())
            if inside and m:
                subset[m.group(1)] = (m.group(2), m.group(3).strip().strip('"'))
    return subset


def quick_caught(build_dir, binary, test_filter):
    ok, log = build(build_dir, [binary])
    if not ok:
        return ["(does not compile)"]
    r = run([os.path.join(build_dir, "bin", binary), test_filter], timeout=600)
    if "No test cases matched" in r.stdout + r.stderr:
        sys.exit(f"mutate: the CI subset's filter matches no test: {binary} {test_filter}")
    return [f"{binary} {test_filter}"] if r.returncode != 0 else []


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default="build", help="a configured, built build folder (default build)")
    p.add_argument("--list", default="tests/mutations.tsv")
    p.add_argument("--only", default="", help="comma-separated mutation ids")
    p.add_argument("--quick", action="store_true", help="CI's subset (rows marked ci in tests/MUTATIONS.md)")
    p.add_argument("--binaries", default="",
                   help="comma-separated test binaries: build and run only these, not the whole ctest suite")
    p.add_argument("--first", action="store_true",
                   help="with --binaries: stop each fault at the first failing test (its first catcher)")
    p.add_argument("--out", default="", help="write the result table to this file")
    a = p.parse_args()

    mutations = read_mutations(os.path.join(ROOT, a.list))
    known = {m["id"] for m in mutations}
    quick = {}
    if a.quick:
        quick = quick_subset(os.path.join(ROOT, "tests/MUTATIONS.md"))
        mutations = [m for m in mutations if m["id"] in quick]
        if not mutations:
            sys.exit("mutate: no mutation is marked 'ci' in tests/MUTATIONS.md")
    if a.only:
        wanted = a.only.split(",")
        unknown = [w for w in wanted if w not in known]
        if unknown:
            sys.exit("mutate: unknown mutation id(s): " + ", ".join(unknown))
        mutations = [m for m in mutations if m["id"] in wanted]

    binaries = [b for b in a.binaries.split(",") if b]
    targets = sorted({b for b, _ in quick.values()}) if a.quick else binaries or None
    ok, log = build(a.build, targets)
    if not ok:
        sys.exit("mutate: the unmutated tree does not build:\n" + log)
    if a.quick:
        for ident, (binary, test_filter) in quick.items():
            r = run([os.path.join(a.build, "bin", binary), test_filter], timeout=600)
            if "No test cases matched" in r.stdout + r.stderr:
                sys.exit(f"mutate: the CI subset's filter matches no test: {binary} {test_filter}")
            if r.returncode != 0:
                sys.exit(f"mutate: unmutated, {binary} {test_filter} fails already")
    elif binaries:
        failed = failed_in_binaries(a.build, binaries)
        if failed:
            sys.exit("mutate: the unmutated binaries fail already: " + ", ".join(failed))
        print(f"mutate: unmutated binaries green ({', '.join(binaries)})", flush=True)
    else:
        failed, count = failed_tests(a.build)
        if failed:
            sys.exit("mutate: the unmutated suite fails already: " + ", ".join(failed))
        print(f"mutate: unmutated suite green ({count} tests, golden ones excluded)", flush=True)

    rows, survived = [], []
    for m in mutations:
        start = time.time()
        path, backup = apply(m)
        try:
            if a.quick:
                caught = quick_caught(a.build, *quick[m["id"]])
            elif a.first and binaries:
                caught = failed_in_binaries(a.build, binaries, first=True)
            else:
                ok, log = build(a.build, targets)
                if not ok:
                    caught = ["(does not compile)"]
                else:
                    caught = failed_in_binaries(a.build, binaries) if binaries else failed_tests(a.build)[0]
        finally:
            restore(path, backup)
        seconds = time.time() - start
        verdict = "caught" if caught else "SURVIVED"
        if not caught:
            survived.append(m["id"])
        print(f"mutate: {m['id']:20s} {verdict:8s} {seconds:5.0f} s  {', '.join(caught[:6])}", flush=True)
        rows.append((m, caught))
    # Leave the build folder matching the restored sources.
    build(a.build, targets)

    table = ["| mutation | fault | caught by |", "|---|---|---|"]
    for m, caught in rows:
        shown = ", ".join(f"`{c}`" for c in caught[:4]) + (f" and {len(caught) - 4} more" if len(caught) > 4 else "")
        table.append(f"| `{m['id']}` | {m['what']} | {shown or '**not caught**'} |")
    text = "\n".join(table) + "\n"
    if a.out:
        with open(os.path.join(ROOT, a.out), "w", encoding="utf-8") as f:
            f.write(text)
    print(text)
    if survived:
        print("mutate: survived: " + ", ".join(survived))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Every option of every roughsphere subcommand is named by some test (issue 18's guard).

Reads each subcommand's options from its --help, then looks for test files (tests/**) that name
both the subcommand and the option (`--NAME` as a whole word). Prints one line per option with the
files found; exits 1 when an option is named by no test. Naming is necessary, not sufficient: that
the test would fail if the option were ignored is the reviewer's check (tests/cli/
test_cli_option_effects.cpp holds the cases this audit first found).

  python3 scripts/option_audit.py build/bin/roughsphere [SOURCE_DIR]
"""
import os
import re
import subprocess
import sys


def help_text(exe, path):
    r = subprocess.run([exe, *path, "--help"], capture_output=True, text=True, timeout=60)
    return r.stdout + r.stderr


def subcommands(exe, path=()):
    """Yields (subcommand path, its options) for the executable and every nested subcommand."""
    text = help_text(exe, list(path))
    options = [o for o in re.findall(r"^\s+(?:-\w,)?--([A-Za-z][\w-]*)", text, re.M) if o != "help"]
    yield list(path), options
    listed = text.split("Subcommands:", 1)[1] if "Subcommands:" in text else ""
    for name in re.findall(r"^  (\w[\w-]*)\s", listed, re.M):
        yield from subcommands(exe, (*path, name))


def test_files(root):
    for folder, _, names in os.walk(os.path.join(root, "tests")):
        for name in names:
            if name.endswith((".cpp", ".hpp", ".py", ".sh")):
                path = os.path.join(folder, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    yield os.path.relpath(path, root), f.read()


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    exe = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    files = list(test_files(root))
    unnamed = []
    for path, options in subcommands(exe):
        # The test must name the subcommand's last word (e.g. "envelope" for scene envelope); the
        # top level's options count wherever they appear.
        word = re.compile(r"\b" + re.escape(path[-1]) + r"\b") if path else None
        for option in options:
            pattern = re.compile(r"--" + re.escape(option) + r"(?![\w-])")
            hits = [name for name, text in files if pattern.search(text) and (word is None or word.search(text))]
            label = " ".join(path) or "roughsphere"
            print(f"{label:20s} --{option:24s} {len(hits):3d}  {', '.join(hits[:3])}")
            if not hits:
                unnamed.append(f"{label} --{option}")
    if unnamed:
        print("options named by no test: " + ", ".join(unnamed))
        return 1
    print("every option is named by at least one test")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Runs every case of the bad-input corpus (cases.tsv, written by
make_corpus.py): the exit code must be the expected one, a failure must print
one line on stderr holding the fragment and leave no output files, and no case
may take over 10 s or 1 GiB.   run_corpus.py BINARY"""
import pathlib
import resource
import shlex
import subprocess
import sys
import tempfile

here = pathlib.Path(__file__).resolve().parent
binary = sys.argv[1]
passed = failed = 0


def resolve(token):
    if token == "@good":
        return str(here / "good.json")
    if token.startswith("@"):
        return str(here / token[1:])
    return token


for line in (here / "cases.tsv").read_text().splitlines():
    if line.startswith("#") or not line.strip():
        continue
    name, args, code, fragment = line.split("\t")
    first = name if name.startswith("/") or name == "." else str(here / name)
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "out"
        cmd = [binary, first] + [resolve(t) for t in shlex.split(args)] + ["-o", str(out), "-q"]
        try:
            run = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=10)
        except subprocess.TimeoutExpired:
            failed += 1
            print(f"FAILED: {name} {args}: over 10 s", file=sys.stderr)
            continue
        problems = []
        if run.returncode != int(code):
            problems.append(f"exit {run.returncode}, expected {code} ({run.stderr.strip()[:200]})")
        if int(code) != 0:
            lines = run.stderr.strip().splitlines()
            if len(lines) != 1:
                problems.append(f"{len(lines)} lines on stderr")
            if fragment and fragment not in run.stderr:
                problems.append(f"no '{fragment}' in: {run.stderr.strip()[:200]}")
            if out.exists() and any(out.iterdir()):
                problems.append("left files behind")
        if problems:
            failed += 1
            print(f"FAILED: {name} {args}: " + "; ".join(problems), file=sys.stderr)
        else:
            passed += 1
peak_mib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
if peak_mib > 1024:
    failed += 1
    print(f"FAILED: peak memory {peak_mib:.0f} MiB over 1 GiB", file=sys.stderr)
print(f"bad inputs: {passed} passed, {failed} failed (peak {peak_mib:.0f} MiB)")
sys.exit(1 if failed else 0)

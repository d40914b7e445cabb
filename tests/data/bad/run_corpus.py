#!/usr/bin/env python3
"""Runs every case of the bad-input corpus (cases.tsv, written by
make_corpus.py): the exit code must be the expected one, a failure must print
one line on stderr holding the fragment and leave no output files, and no case
may take over 10 s or 1 GiB.   run_corpus.py BINARY

A case's file may name a subcommand first ("register:a.json"); in its
arguments @out/NAME is a path in the case's output folder, and ">full" /
">closed" run it with stdout on /dev/full / closed, and @no-o gives no -o
(the run's own output folder: a scene's)."""
import os
import pathlib
import resource
import shlex
import subprocess
import sys
import tempfile

here = pathlib.Path(__file__).resolve().parent
binary = sys.argv[1]
passed = failed = 0


def resolve(token, out):
    if token.startswith("@out/"):
        return str(out / token[5:])
    if token == "@good":
        return str(here / "good.json")
    if token.startswith("@"):
        return str(here / token[1:])
    return token


for line in (here / "cases.tsv").read_text().splitlines():
    if line.startswith("#") or not line.strip():
        continue
    name, args, code, fragment = line.split("\t")
    subcommand, _, file = name.rpartition(":")
    first = file if file.startswith("/") or file == "." else str(here / file)
    tokens = shlex.split(args)
    stdout_to = next((t for t in tokens if t in (">full", ">closed")), None)
    no_output_option = "@no-o" in tokens
    tokens = [t for t in tokens if t not in (stdout_to, "@no-o")]
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "out"
        target = str(out / "lattice.json") if subcommand == "register" else str(out)
        cmd = [binary] + ([subcommand] if subcommand else []) + [first] + [resolve(t, out) for t in tokens] + (
            [] if no_output_option else ["-o", target]) + ["-q"]
        stdout = subprocess.PIPE
        if stdout_to == ">full":
            stdout = open("/dev/full", "w")
        try:
            run = subprocess.run(cmd, stdout=stdout, stderr=subprocess.PIPE, text=True, errors="replace", timeout=10,
                                 preexec_fn=(lambda: os.close(1)) if stdout_to == ">closed" else None)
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

#!/usr/bin/python3
"""Runs `rigscope inspect --json` and `rigscope render` on every model file it is given (every file
under the given folders) and on a mutation corpus it makes itself, and `rigscope inspect --solve`
(the solving schemes, heat and voxel, too) on the mutated models and their mutants, and checks
what issue 5 asks:
each run exits 0, or exits 2 with one stderr line naming the file; none dies by a signal or takes
more than the time limit; no inspect report holds a NaN or an infinity. The skinned models and
their mutants are also rendered with dual quaternion skinning in the lbs-dqs view. Render runs need a display
(run the script under xvfb-run).

Usage: file_sweep.py --rigscope EXE --work DIR [--mutate FILE ...] [--jobs N] [--limit S] FOLDER...
Prints one line per failure and a summary; exits 1 when anything failed."""

import argparse
import concurrent.futures
import json
import os
import random
import subprocess
import sys
import time

SEED = 20261214  # the mutation corpus is the same on every run


def files_under(folders):
    out = []
    for folder in folders:
        for root, _, names in os.walk(folder):
            out.extend(os.path.join(root, n) for n in names)
    return sorted(out)


def mutation_corpus(models, work):
    """Truncated copies (10, 50, 90 %) and byte-flipped copies of each model, in `work`."""
    rng = random.Random(SEED)
    out = []
    os.makedirs(work, exist_ok=True)
    for path in models:
        if not os.path.isfile(path):
            continue
        with open(path, "rb") as f:
            data = f.read()
        stem, ext = os.path.splitext(os.path.basename(path))
        for pct in (10, 50, 90):
            name = os.path.join(work, "%s.cut%d%s" % (stem, pct, ext))
            with open(name, "wb") as f:
                f.write(data[: len(data) * pct // 100])
            out.append(name)
        for copy in range(4):
            flipped = bytearray(data)
            for _ in range(max(1, len(data) // 1000)):
                i = rng.randrange(len(flipped))
                flipped[i] ^= 1 << rng.randrange(8)
            name = os.path.join(work, "%s.flip%d%s" % (stem, copy, ext))
            with open(name, "wb") as f:
                f.write(bytes(flipped))
            out.append(name)
    return out


def reject_constant(value):
    raise ValueError("the report holds " + value)


def timed_check(kind, cmd, path, limit):
    """Returns (a failure sentence or None, the seconds the run took)."""
    start = time.monotonic()
    failure = check(kind, cmd, path, limit)
    return failure, time.monotonic() - start


def check(kind, cmd, path, limit):
    """Returns a failure sentence, or None."""
    try:
        run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=limit)
    except subprocess.TimeoutExpired:
        return "%s %s: took more than %g s" % (kind, path, limit)
    if kind == "render" and os.path.exists(cmd[4]):
        os.remove(cmd[4])
    err = run.stderr.decode("utf-8", "replace")
    if run.returncode < 0:
        return "%s %s: died by signal %d" % (kind, path, -run.returncode)
    if run.returncode == 2:
        lines = err.splitlines()
        if len(lines) != 1:
            return "%s %s: exit 2 with %d stderr lines: %r" % (kind, path, len(lines), err[:300])
        if path not in lines[0]:
            return "%s %s: the message does not name the file: %s" % (kind, path, lines[0])
        return None
    if run.returncode != 0:
        return "%s %s: exit %d: %s" % (kind, path, run.returncode, err[:300])
    if kind in ("inspect", "solve"):
        try:
            json.loads(run.stdout.decode("utf-8", "replace"), parse_constant=reject_constant)
        except ValueError as e:
            return "%s %s: bad report: %s" % (kind, path, e)
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rigscope", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--mutate", nargs="*", default=[])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--limit", type=float, default=20.0)
    ap.add_argument("--no-render", action="store_true")
    ap.add_argument("folders", nargs="*")
    args = ap.parse_args()

    mutants = mutation_corpus(args.mutate, os.path.join(args.work, "mutants"))
    files = files_under(args.folders) + mutants
    solved = set(args.mutate) | set(mutants)
    jobs = []
    for path in files:
        jobs.append(("inspect", [args.rigscope, "inspect", path, "--json"], path))
        if path in solved:
            jobs.append(("solve", [args.rigscope, "inspect", path, "--json", "--solve"], path))
        if not args.no_render:
            # One output name per file: the two workers must not write the same PNG.
            out = os.path.join(args.work, "render-%d.png" % len(jobs))
            jobs.append(("render", [args.rigscope, "render", path, "--output", out, "--resolution", "160,120"], path))
            if path in solved:
                # Dual quaternions and the view that runs both methods on the CPU, on the skinned
                # models and their mutants (a mutated matrix must not break the polar split).
                out = os.path.join(args.work, "render-%d.png" % len(jobs))
                jobs.append(("render", [args.rigscope, "render", path, "--output", out, "--resolution", "160,120",
                                        "--skinning", "dqs", "--view", "lbs-dqs"], path))
    failures = []
    slowest = (0.0, "")
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for job, (result, seconds) in zip(jobs, pool.map(lambda j: timed_check(j[0], j[1], j[2], args.limit), jobs)):
            slowest = max(slowest, (seconds, "%s %s" % (job[0], job[2])))
            if result:
                failures.append(result)
                print(result, flush=True)
    print("file sweep: %d files (%d mutants), %d runs, %d failures; slowest run %.1f s of the %g s allowed (%s)" %
          (len(files), len(files) - len(files_under(args.folders)), len(jobs), len(failures), slowest[0],
           args.limit, slowest[1]))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

# SPDX-License-Identifier: MIT
"""Batch runs: the shards of a frame range (vac-slice --frames --shard I/N --block K) give
exactly the files of the unsharded run; vac-validate --jobs N --format jsonl gives one JSON
report per line, in the order of the files, equal to the sequential report; vac-convert -d
converts many files into a folder.
usage: batch_test.py --tools BUILD/tools --work DIR --conformance DIR"""
import argparse
import filecmp
import glob
import json
import os
import shutil
import subprocess
import sys

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    return subprocess.run(list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tools", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--conformance", required=True)
    a = ap.parse_args()
    tool = lambda name: os.path.join(a.tools, name)  # noqa: E731
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    gen = os.path.join(a.work, "gen.vac")
    check(run(tool("vac-gen"), "--strokes", "6", "--faces", "2", "--events", "4", "--keys", "3", "-o", gen).returncode == 0, "vac-gen")

    # Shards of frames 0..20 (21 frames) against the whole range, for several N and K.
    whole = os.path.join(a.work, "whole")
    os.makedirs(whole)
    r = run(tool("vac-slice"), gen, "--frames", "0:20", "-o", os.path.join(whole, "f_%04d.svg"))
    check(r.returncode == 0, "vac-slice --frames 0:20 " + r.stderr.strip())
    expected = sorted(os.listdir(whole))
    check(len(expected) == 21, "the whole range gives 21 frames")
    for n, k in ((1, 1), (3, 1), (4, 2), (5, 3), (25, 1)):
        out = os.path.join(a.work, "shards-%d-%d" % (n, k))
        os.makedirs(out)
        seen = []
        for i in range(n):
            before = set(os.listdir(out))
            r = run(tool("vac-slice"), gen, "--frames", "0:20", "--shard", "%d/%d" % (i, n), "--block", str(k),
                    "-o", os.path.join(out, "f_%04d.svg"))
            if r.returncode != 0:
                check(False, "shard %d/%d: %s" % (i, n, r.stderr.strip()))
            seen += sorted(set(os.listdir(out)) - before)
        same = sorted(seen) == expected and len(seen) == len(set(seen))
        same = same and all(filecmp.cmp(os.path.join(out, f), os.path.join(whole, f), shallow=False) for f in expected)
        check(same, "--shard I/%d --block %d: every frame once, the same bytes as the whole run" % (n, k))
    check(run(tool("vac-slice"), gen, "--frames", "0:20", "--shard", "3/3", "-o", os.path.join(a.work, "x%d.svg")).returncode == 2,
          "--shard 3/3 is refused")
    check(run(tool("vac-slice"), gen, "--time", "1", "--shard", "0/2").returncode == 2, "--shard without --frames is refused")

    # Many files at once: --jobs and JSON lines.
    files = sorted(glob.glob(os.path.join(a.conformance, "invalid", "*", "*.vac")))[:24]
    files += sorted(glob.glob(os.path.join(a.conformance, "valid", "*.vac")))[:8]
    seq = run(tool("vac-validate"), "--format", "json", *files)
    par = run(tool("vac-validate"), "--format", "jsonl", "--jobs", "3", *files)
    lines = par.stdout.splitlines()
    check(len(lines) == len(files), "jsonl: one line per file (%d)" % len(lines))
    whole_report = json.loads(seq.stdout)["files"]
    one = [json.loads(l)["files"][0] for l in lines]
    check(one == whole_report, "jsonl with --jobs 3 equals the sequential JSON report, file by file")
    check(par.returncode == seq.returncode, "the same exit status with --jobs (%d)" % par.returncode)
    text1 = run(tool("vac-validate"), *files).stdout
    text3 = run(tool("vac-validate"), "--jobs", "3", *files).stdout
    check(text1 == text3 and text1, "the text report does not depend on --jobs")
    # Threads per file (spec 9.8): the same report on one thread and on several, also with
    # --jobs, and with the limit on the number of issues.
    for args in (["--format", "json"], ["--max-issues", "2"]):
        one_thread = run(tool("vac-validate"), "--threads", "1", *args, *files).stdout
        for extra in (["--threads", "4"], ["--threads", "3", "--jobs", "2"], ["--threads", "0"]):
            got = run(tool("vac-validate"), *extra, *args, *files).stdout
            check(got == one_thread and one_thread, "%s %s: the report of --threads 1" % (" ".join(extra), " ".join(args)))

    # vac-convert many files into a folder.
    valid = sorted(glob.glob(os.path.join(a.conformance, "valid", "*.vac")))[:5]
    out = os.path.join(a.work, "converted")
    r = run(tool("vac-convert"), "--to", "binary", "-d", out, *valid)
    names = sorted(os.listdir(out)) if os.path.isdir(out) else []
    want = sorted(os.path.splitext(os.path.basename(f))[0] + ".vacb" for f in valid)
    check(r.returncode == 0 and names == want, "vac-convert -d: one .vacb per input " + r.stderr.strip())
    back = run(tool("vac-validate"), *[os.path.join(out, n) for n in names])
    check(back.returncode == 0, "the converted files are valid")
    print("%d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

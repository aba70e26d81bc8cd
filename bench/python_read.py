#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""vac.read() from Python against vac::readDocumentFile from C++ (bench/read_bench.cpp) on the
same corpus file, runs interleaved, CPU time (bench/README.md).

    PYTHONPATH=build/python python3 bench/python_read.py --cpp build/bench/read_bench \\
        [--file /tmp/vac-bench/gen-huge-50mb.vac] [--rounds 3] [--repeat 3]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import vac


def python_read(path, repeat):
    """CPU seconds of each of `repeat` reads (each with the destruction of its document)."""
    times = []
    for _ in range(repeat):
        start = time.process_time()
        doc = vac.read(path)
        del doc  # timed, as the C++ loop destroys its result
        times.append(time.process_time() - start)
    return times


def cpp_read(binary, mb, repeat):
    env = dict(os.environ, VAC_BENCH_SIZES=str(mb), VAC_BENCH_LONG="0")
    out = subprocess.run([binary, "--benchmark_format=json", f"--benchmark_repetitions={repeat}",
                          "--benchmark_report_aggregates_only=false", "--benchmark_min_time=1"],
                         check=True, capture_output=True, text=True, env=env).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    return [b["cpu_time"] / 1000.0 for b in runs]  # ms -> s


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cpp", required=True, help="the read_bench program")
    p.add_argument("--file", default=os.path.join(os.environ.get("VAC_BENCH_DIR", "/tmp/vac-bench"),
                                                  "gen-huge-50mb.vac"))
    p.add_argument("--mb", type=int, default=50, help="corpus size read_bench uses (gen-huge-MBmb.vac)")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--repeat", type=int, default=3)
    o = p.parse_args(argv)
    py, cpp = [], []
    python_read(o.file, 1)  # warm the page cache and the allocator
    for _ in range(o.rounds):
        py += python_read(o.file, o.repeat)
        cpp += cpp_read(o.cpp, o.mb, o.repeat)
    size = os.path.getsize(o.file) / 1e6
    print(f"{o.file}: {size:.1f} MB")
    for name, runs in (("python vac.read", py), ("C++ readDocumentFile", cpp)):
        print(f"{name:22} min {min(runs) * 1000:7.1f} ms  median {statistics.median(runs) * 1000:7.1f} ms"
              f"  (runs: {', '.join(f'{t * 1000:.0f}' for t in runs)})")
    # On a shared machine the least disturbed run (min) compares best; the median is given too.
    print(f"ratio python / C++     min {min(py) / min(cpp):.3f}  median "
          f"{statistics.median(py) / statistics.median(cpp):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Exports every frame of an animation to SVG: one file per playback frame (spec 2.4), or per
whole time between the first and last key times when the file has no playback settings.

    python3 export_frames.py ANIM OUT_DIR [--pattern frame_%04d.svg]

The frames are the time slices (spec 6.12) drawn as vac-slice draws them.
"""
import argparse
import os
import sys

import vac


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("animation")
    p.add_argument("out_dir")
    p.add_argument("--pattern", default="frame_%04d.svg", help="file name of frame N (default frame_%%04d.svg)")
    args = p.parse_args(argv)
    doc = vac.read(args.animation)
    report = vac.validate(doc)
    if not report.valid:
        for d in report:
            print(f"{args.animation}: {d}", file=sys.stderr)
        return 1
    os.makedirs(args.out_dir, exist_ok=True)
    times = doc.playback_times()
    for t in times:
        frame = doc.slice(t)
        for skip in frame.skipped:
            print(f"t={t}: layer {skip.layer} cell {skip.cell} left out: {skip.error}", file=sys.stderr)
        name = args.pattern % round(t) if t == round(t) else args.pattern % times.index(t)
        with open(os.path.join(args.out_dir, name), "w", encoding="utf-8") as f:
            f.write(frame.svg())
    print(f"{len(times)} frames written to {args.out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

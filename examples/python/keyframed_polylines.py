#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Builds an animation from keyframed polylines, the way a drawing tool holds them: a wave
that moves, a blob that grows and changes colour, and a stroke that appears at the second key
(it grows from a point, spec 13.3). Writes it and checks that it is valid.

    python3 keyframed_polylines.py OUT.vac [--keys 4]
"""
import argparse
import math
import sys

import numpy as np

import vac


def wave(phase, n=24):
    x = np.linspace(20, 300, n)
    y = 60 + 20 * np.sin(x / 40 + phase)
    return np.column_stack([x, y, np.full(n, 4.0)])  # x, y, width


def blob(radius, n=16):
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    return np.column_stack([160 + radius * np.cos(a), 180 + radius * np.sin(a), np.full(n, 2.0)])


def drawing(k, time):
    strokes = [vac.KeyStroke("wave", wave(k * 0.8), color=(20, 20, 160)),
               vac.KeyStroke("blob", blob(30 + 10 * k), closed=True)]
    if k >= 1:
        strokes.append(vac.KeyStroke("flag", [(280, 120, 3), (300 + 10 * k, 100, 3)], color=(200, 0, 0)))
    fill = vac.KeyRegion("fill", ["blob"], color=(255 - 40 * k, 180, 40 * k, 0.8))
    return vac.KeyDrawing(time, strokes=strokes, regions=[fill])


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("output")
    p.add_argument("--keys", type=int, default=4)
    args = p.parse_args(argv)
    anim = vac.build_animation([drawing(k, 12.0 * k) for k in range(args.keys)], name="polylines")
    doc = anim.document
    doc.playback = vac.Playback(start=0, end=12.0 * (args.keys - 1), fps=24)
    doc.canvas = vac.Canvas(0, 0, 400, 300)
    report = vac.validate(doc)
    if not report.valid:  # the builder promises a valid VAC; say so loudly if not
        for d in report:
            print(d, file=sys.stderr)
        return 1
    vac.write(doc, args.output)
    print(f"{args.output}: {doc.cell_count} cells, key cells of the wave: "
          f"{[keys['wave'] for keys in anim.key_cells]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

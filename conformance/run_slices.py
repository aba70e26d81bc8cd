#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs the golden slices of the VAC conformance suite (conformance/slices/manifest.json)
against a slicer.

    python3 conformance/run_slices.py [options] -- COMMAND [ARGS...]

For every (file, time) of the manifest, in each encoding that has a copy (XML valid/, binary
binary/valid/), the runner calls COMMAND ARGS... FILE TIME in the current directory and
reads the canonical slice text (spec 6.16) on standard output; or, when ARGS contain {file},
{time} or {out}, puts the file, the time and an output path there and reads the text from
{out}. Exit status 3 means "not implemented" for that input. A slice PASSes when its text
agrees with the golden one: same lines and tokens, words equal, numbers a, b within
1e-6 + 1e-9 * max(|a|, |b|) (spec 6.16). One level: must.

libvac:  run_slices.py -- build/tools/vac-slice {file} --time {time} -o {out}

"""
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), 'tools'))
import harness  # noqa: E402

from harness import PASS, FAIL, NOT_IMPLEMENTED  # noqa: E402

__doc__ += harness.COMMON_HELP
NUMBER = re.compile(r'-?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$')
ABS_TOL, REL_TOL = 1e-6, 1e-9


def agree(expected, actual):
    """None when the two canonical texts agree (spec 6.16), else where they differ."""
    a, b = expected.split('\n'), actual.split('\n')
    if a and a[-1] == '':
        a.pop()
    if b and b[-1] == '':
        b.pop()
    for n in range(max(len(a), len(b))):
        if n >= len(a) or n >= len(b):
            return 'line %d: one text ends before the other' % (n + 1)
        x, y = a[n].split(), b[n].split()
        same = len(x) == len(y)
        for u, v in zip(x, y):
            if u == v:
                continue
            if NUMBER.match(u) and NUMBER.match(v):
                fu, fv = float(u), float(v)
                if abs(fu - fv) <= ABS_TOL + REL_TOL * max(abs(fu), abs(fv)):
                    continue
            same = False
        if not same:
            return "line %d: expected '%s', got '%s'" % (n + 1, a[n], b[n])
    return None


def rows(manifest):
    """One row per (encoding copy, time)."""
    out = []
    for e in manifest['slices']:
        for enc, path in (('xml', e['file']), ('binary', e.get('binary'))):
            if path:
                out.append({'file': '%s@%s' % (path, e['time']), 'path': path, 'time': e['time'],
                            'golden': e['golden'], 'features': sorted(set(e['features']) | {enc}),
                            'clauses': e['clauses'], 'covers': 'slice of %s at t=%s' % (path, e['time'])})
    return out


def main(argv):
    o = harness.parse(argv[1:], __doc__)
    manifest = harness.load_manifest('slices/manifest.json')
    entries = harness.select(rows(manifest), o, lambda e: [])
    if o.list:
        for e in entries:
            print(e['file'])
        return 0
    results = harness.Results('run_slices', manifest, o, ['must'])
    with tempfile.TemporaryDirectory() as tmp:
        out_path = os.path.join(tmp, 'slice.txt')
        for e in entries:
            gaps = ['feature %s is not in the profile' % f for f in harness.missing_features(e, o)]
            if gaps:
                results.add(e, {'must': (NOT_IMPLEMENTED, gaps)})
                continue
            if os.path.exists(out_path):
                os.remove(out_path)
            fields = {'file': os.path.join(harness.HERE, e['path']), 'time': e['time'], '_out': out_path}
            uses_out = any('{out}' in a for a in o.command)
            cmd = [a.replace('{file}', fields['file']).replace('{time}', e['time']).replace('{out}', out_path)
                   for a in o.command]
            if not any(p in a for a in o.command for p in ('{file}', '{time}', '{out}')):
                cmd = o.command + [fields['file'], e['time']]
            r = harness.run(cmd, o.timeout)
            if r.timed_out:
                results.add(e, {'must': (FAIL, ['timed out after %g s' % o.timeout])})
                continue
            if r.status == harness.NOT_IMPLEMENTED_EXIT:
                results.add(e, {'must': (NOT_IMPLEMENTED, ['the implementation exited 3 (not implemented)'])})
                continue
            if r.status != 0:
                results.add(e, {'must': (FAIL, ['the slicer failed: ' + r.describe()])})
                continue
            try:
                if uses_out:
                    with open(out_path, encoding='utf-8') as f:
                        text = f.read()
                else:
                    text = r.stdout.decode('utf-8')
            except (OSError, UnicodeDecodeError) as err:
                results.add(e, {'must': (FAIL, ['no slice text: %s' % err])})
                continue
            with open(os.path.join(harness.HERE, e['golden']), encoding='utf-8') as f:
                why = agree(f.read(), text)
            results.add(e, {'must': (FAIL, [why, 'golden ' + e['golden']]) if why else (PASS, [])})
    return results.emit()


if __name__ == '__main__':
    sys.exit(harness.main_wrapper('run_slices', __doc__, lambda: main(sys.argv)))

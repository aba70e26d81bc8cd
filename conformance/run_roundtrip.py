#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs the round trips of the VAC conformance suite (manifest.json, "roundtrip") against a
converter.

    python3 conformance/run_roundtrip.py [options] -- COMMAND [ARGS...]

The converter contract: COMMAND ARGS... IN OUT reads IN (any encoding) and writes OUT in the
encoding OUT's extension names (.vac XML, .vacb binary), exit 0; or, when ARGS contain {in}
and {out}, the paths go there. Exit status 3 means "not implemented". For each entry:

  A = convert(FILE, a.vac)      the implementation's XML writing of the file
  B = convert(FILE, b.vacb)     its binary encoding (spec chapter 10)
  C = convert(B, c.vac)         back to XML
  D = convert(BINARY, d.vac)    the suite's binary copy of FILE, where there is one

must: every conversion succeeds, C is byte for byte A (XML -> binary -> XML loses nothing,
12.1, 10.5), and D is A (the implementation reads the suite's binary files as their XML
sources). reference: A is also byte for byte libvac's canonical form (7.10) of FILE, kept in
canonical/.

libvac:  run_roundtrip.py --level reference -- build/tools/vac-convert

"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), 'tools'))
import harness  # noqa: E402

from harness import PASS, FAIL, NOT_IMPLEMENTED  # noqa: E402

__doc__ += harness.COMMON_HELP


class Declined(Exception):
    pass


def convert(o, src, dst):
    if any('{in}' in a or '{out}' in a for a in o.command):
        cmd = [a.replace('{in}', src).replace('{out}', dst) for a in o.command]
    else:
        cmd = o.command + [src, dst]
    r = harness.run(cmd, o.timeout)
    if r.timed_out:
        raise RuntimeError('converting %s to %s timed out after %g s' % (os.path.basename(src),
                                                                       os.path.basename(dst), o.timeout))
    if r.status == harness.NOT_IMPLEMENTED_EXIT:
        raise Declined('the implementation exited 3 (not implemented)')
    if r.status != 0 or not os.path.exists(dst):
        raise RuntimeError('converting %s to %s failed: %s' % (os.path.basename(src), os.path.basename(dst),
                                                               r.describe()))
    with open(dst, 'rb') as f:
        return f.read()


def first_difference(a, b):
    la, lb = a.split(b'\n'), b.split(b'\n')
    for n in range(max(len(la), len(lb))):
        x = la[n] if n < len(la) else b'(end)'
        y = lb[n] if n < len(lb) else b'(end)'
        if x != y:
            return 'line %d: %s / %s' % (n + 1, x.decode('utf-8', 'replace')[:120], y.decode('utf-8', 'replace')[:120])
    return 'same lines'


def main(argv):
    o = harness.parse(argv[1:], __doc__)
    manifest = harness.load_manifest('manifest.json')
    entries = harness.select(manifest['roundtrip'], o, lambda e: [])
    if o.list:
        for e in entries:
            print(e['file'])
        return 0
    levels = [l for l in ('must', 'reference') if l in o.levels()]
    results = harness.Results('run_roundtrip', manifest, o, levels)
    for e in entries:
        e.setdefault('covers', 'XML -> binary -> XML')
        gaps = ['feature %s is not in the profile' % f for f in harness.missing_features(e, o)]
        if gaps:
            results.add(e, {l: (NOT_IMPLEMENTED, gaps) for l in levels})
            continue
        src = os.path.join(harness.HERE, e['file'])
        with tempfile.TemporaryDirectory() as tmp:
            t = lambda n: os.path.join(tmp, n)
            try:
                a = convert(o, src, t('a.vac'))
                b = convert(o, src, t('b.vacb'))
                c = convert(o, t('b.vacb'), t('c.vac'))
                probs = []
                if c != a:
                    probs.append('XML -> binary -> XML differs from XML -> XML: ' + first_difference(a, c))
                if e.get('binary'):
                    d = convert(o, os.path.join(harness.HERE, e['binary']), t('d.vac'))
                    if d != a:
                        probs.append('%s read as XML differs from %s: %s' % (e['binary'], e['file'],
                                                                             first_difference(a, d)))
                del b
            except Declined as err:
                results.add(e, {l: (NOT_IMPLEMENTED, [str(err)]) for l in levels})
                continue
            except RuntimeError as err:
                probs = [str(err)]
        outcomes = {'must': (FAIL if probs else PASS, probs)}
        if 'reference' in levels:
            if probs:
                outcomes['reference'] = (FAIL, ['fails the level below'])
            elif not e.get('canonical'):
                outcomes['reference'] = (FAIL, ['no canonical copy of %s in the suite' % e['file']])
            else:
                with open(os.path.join(harness.HERE, e['canonical']), 'rb') as f:
                    want = f.read()
                outcomes['reference'] = (PASS, []) if a == want else \
                    (FAIL, ['the XML written differs from %s: %s' % (e['canonical'], first_difference(want, a))])
        results.add(e, outcomes)
    return results.emit()


if __name__ == '__main__':
    sys.exit(harness.main_wrapper('run_roundtrip', __doc__, lambda: main(sys.argv)))

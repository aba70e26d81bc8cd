#!/usr/bin/env python3
"""Writes conformance/binary/valid/NAME.vacb, the binary encoding (spec chapter 10), and
conformance/canonical/NAME.vac, the canonical XML (spec 7.10), of every conformance/valid/NAME.vac
with libvac's converter; then rerun generate.py to list them.

    python3 conformance/tools/make_binary_valid.py build/tools/vac-convert

The round-trip runner checks that each binary copy converts back to the XML its source gives,
and (reference level) that libvac still writes the canonical copies, so a stale copy fails CI.
"""
import os
import subprocess
import sys

HERE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    convert = os.path.abspath(argv[1])
    binary, canonical = os.path.join(HERE, 'binary', 'valid'), os.path.join(HERE, 'canonical')
    os.makedirs(binary, exist_ok=True)
    os.makedirs(canonical, exist_ok=True)
    for name in sorted(os.listdir(os.path.join(HERE, 'valid'))):
        if name.endswith('.vac'):
            src = os.path.join(HERE, 'valid', name)
            subprocess.run([convert, '--to', 'binary', src, os.path.join(binary, name + 'b')], check=True)
            subprocess.run([convert, '--to', 'xml', src, os.path.join(canonical, name)], check=True)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""spec/vac.xsd and the XML reader accept the same lexical forms (spec 7.3, 7.6-7.8): every
conformance XML file is valid against the schema (xmllint --schema) exactly when the reader
reports no grammar-level code for it. Files the reader refuses before the grammar (not
well-formed, DTD, encoding, not a VAC, another version) and files only the reader can judge
(value ranges, limits) are left out of the comparison, as listed below.
  xsd_agreement.py XMLLINT VAC_VALIDATE SCHEMA CONFORMANCE_DIR"""
import json
import os
import subprocess
import sys

# Codes that say the attribute or element grammar is broken: the schema says so too.
GRAMMAR = {'BAD_NUMBER', 'BAD_ID', 'BAD_VALUE', 'BAD_VERSION', 'MISSING_ATTRIBUTE', 'ELEMENT_ORDER',
           'UNEXPECTED_TEXT', 'UNKNOWN_ELEMENT', 'UNKNOWN_ATTRIBUTE'}
# Refusals before the grammar, or of a version the schema does not describe: not compared.
BEFORE = {'XML_SYNTAX', 'XML_DTD', 'XML_ENCODING', 'NOT_VAC', 'UNSUPPORTED_VERSION', 'NEWER_MINOR_VERSION'}


def main():
    xmllint, validator, schema, root = sys.argv[1:5]
    files = []
    for d, _, names in os.walk(root):
        files += [os.path.join(d, n) for n in names if n.endswith('.vac')]
    compared = skipped = 0
    wrong = []
    for f in sorted(files):
        with open(f, 'rb') as fh:
            head = fh.read(3)
        if head[:1] != b'<' and head != b'\xef\xbb\xbf':
            continue  # a binary container
        out = subprocess.run([validator, '--format', 'json', '--max-issues', '0', '--no-evaluated', f],
                             capture_output=True, text=True).stdout
        codes = {i['code'] for r in json.loads(out)['files'] for i in r['issues']}
        if codes & BEFORE:
            skipped += 1
            continue
        schema_ok = subprocess.run([xmllint, '--noout', '--nonet', '--schema', schema, f],
                                   capture_output=True, text=True).returncode == 0
        reader_ok = not (codes & GRAMMAR)
        compared += 1
        if schema_ok != reader_ok:
            wrong.append('%s: schema %s, reader %s (%s)' % (os.path.relpath(f, root),
                         'accepts' if schema_ok else 'rejects', 'accepts' if reader_ok else 'rejects',
                         ', '.join(sorted(codes)) or 'no codes'))
    print('%d files compared, %d refused before the grammar, %d disagree' % (compared, skipped, len(wrong)))
    for w in wrong:
        print('  ' + w)
    return 1 if wrong or compared < 50 else 0


if __name__ == '__main__':
    sys.exit(main())

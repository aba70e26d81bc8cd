#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Every report is valid UTF-8 and every JSON report is JSON that matches its schema, whatever
the input (spec 9.4, 9.6, 6.12.1).

    check_reports.py VAC_VALIDATE VAC_SLICE VAC_CONVERT SOURCE_DIR WORK_DIR

Runs vac-validate (text and JSON) on every conformance file and on inputs holding bytes that
are not UTF-8 in every place a message or path can quote (ids, attribute values, unknown
element and attribute names, root names, .vec content, binary strings), and vac-slice's JSON
on the conformance slices. Checks each JSON report against spec/report.schema.json and each
JSON slice against spec/slice.schema.json when python3-jsonschema is installed (else it
checks that they parse, and says so).
"""
import glob
import json
import os
import struct
import subprocess
import sys
import zlib

try:
    import jsonschema
except ImportError:  # the schema check needs python3-jsonschema (scripts/deps.sh)
    jsonschema = None

FAILURES = []


def fail(what):
    FAILURES.append(what)
    print('FAIL: ' + what)


HEADER = b'<?xml version="1.0" encoding="UTF-8"?>\n'


def vac(cells, root_extra=b''):
    return HEADER + b'<vac version="1.0"' + root_extra + b'>\n<layer>\n' + cells + b'\n</layer>\n</vac>\n'


# Input bytes that are not UTF-8: a lone continuation byte, a truncated sequence, an overlong
# form, a surrogate and a byte that never occurs in UTF-8.
BAD = [b'\x80', b'\xc3', b'\xc0\xaf', b'\xed\xa0\x80', b'\xff']


def hostile_inputs():
    """(name, bytes, escaped): escaped = the report must show a \\xNN escape."""
    out = []
    for k, b in enumerate(BAD):
        out += [
            ('id-%d.vac' % k, vac(b'<key-vertex id="1' + b + b'" time="0" position="0 0"/>'), True),
            ('colour-%d.vac' % k, vac(b'<key-vertex id="1" time="0" position="0 0" color="rgba(' + b + b')"/>'), True),
            ('number-%d.vac' % k, vac(b'<key-vertex id="1" time="0' + b + b'" position="0 0"/>'), True),
            ('element-%d.vac' % k, vac(b'<key-vertex id="1" time="0" position="0 0"/><x' + b + b'y/>'), True),
            ('attribute-%d.vac' % k, vac(b'<key-vertex id="1" time="0" position="0 0" a' + b + b'="1"/>'), True),
            ('name-%d.vac' % k, HEADER + b'<vac version="1.0"><layer name="n' + b + b'"/></vac>\n', False),
            ('meta-%d.vac' % k, HEADER + b'<vac version="1.0"><meta key="k' + b + b'" value="v"/></vac>\n', False),
            ('root-%d.vac' % k, HEADER + b'<r' + b + b'oot/>\n', True),
            ('version-%d.vac' % k, HEADER + b'<vac version="1.' + b + b'"/>\n', True),
            ('vec-%d.vec' % k, b'<vec version="1.6"><playback/><canvas/><layer><objects>'
                               b'<vertex id="1' + b + b'" position="0 0' + b + b'"/>'
                               b'<edge id="2" startvertex="1" endvertex="1" curve="xywdense(5 ' + b + b')"/>'
                               b'</objects></layer></vec>', True),
            ('control-%d.vac' % k, vac(b'<key-vertex id="1" time="0" position="0 0" color="\x01' + b + b'"/>'), False),
        ]
    return out


def binary_with_string(convert, work, raw):
    """A .vacb whose layer name is `raw` (patched into a valid file, CRC recomputed)."""
    marker = b'LAYERNAMEMARKER'
    assert len(raw) <= len(marker)
    src = os.path.join(work, 'marker.vac')
    with open(src, 'wb') as f:
        f.write(HEADER + b'<vac version="1.0"><layer name="' + marker + b'"/></vac>\n')
    dst = os.path.join(work, 'marker.vacb')
    subprocess.run([convert, src, dst], check=True)
    data = bytearray(open(dst, 'rb').read())
    at = data.index(marker)
    data[at:at + len(marker)] = raw.ljust(len(marker), b'A')
    struct.pack_into('<I', data, 20, zlib.crc32(bytes(data[40:])) & 0xFFFFFFFF)
    return bytes(data)


def load_schema(source, name):
    with open(os.path.join(source, 'spec', name)) as f:
        return json.load(f)


def check_json(what, raw, schema):
    try:
        text = raw.decode('utf-8')
    except UnicodeDecodeError as e:
        fail('%s: the JSON output is not UTF-8 (%s)' % (what, e))
        return None
    try:
        doc = json.loads(text)
    except ValueError as e:
        fail('%s: the output is not JSON (%s)' % (what, e))
        return None
    if jsonschema is not None:
        try:
            jsonschema.validate(doc, schema)
        except jsonschema.ValidationError as e:
            fail('%s: does not match the schema: %s at %s' % (what, e.message, list(e.absolute_path)))
    return doc


def validate_file(validate, path, schema, escaped=False):
    what = os.path.basename(path)
    j = subprocess.run([validate, '--format', 'json', '--max-issues', '0', path], capture_output=True)
    doc = check_json(what, j.stdout, schema)
    t = subprocess.run([validate, '--max-issues', '0', path], capture_output=True)
    try:
        text = t.stdout.decode('utf-8')
    except UnicodeDecodeError as e:
        fail('%s: the text report is not UTF-8 (%s)' % (what, e))
        text = ''
    if any(ord(c) < 0x20 and c != '\n' for c in text):
        fail('%s: the text report holds a control character' % what)
    if escaped and doc is not None:
        messages = ' '.join(i['message'] + ' ' + i['location'].get('path', '')
                            for f in doc['files'] for i in f['issues'])
        if '\\x' not in messages:
            fail('%s: no \\xNN escape in the messages: %s' % (what, messages))
    return doc


def main(argv):
    if len(argv) != 6:
        print(__doc__, file=sys.stderr)
        return 2
    validate, slicer, convert, source, work = argv[1:]
    os.makedirs(work, exist_ok=True)
    report_schema = load_schema(source, 'report.schema.json')
    slice_schema = load_schema(source, 'slice.schema.json')
    files = sorted(p for p in glob.glob(os.path.join(source, 'conformance', '**', '*'), recursive=True)
                   if os.path.isfile(p) and os.path.splitext(p)[1] in ('.vac', '.vacb', '.vec', '.png', '.txt', '')
                   and '/slices/' not in p)
    for p in files:
        validate_file(validate, p, report_schema)
    for name, data, escaped in hostile_inputs():
        p = os.path.join(work, name)
        with open(p, 'wb') as f:
            f.write(data)
        validate_file(validate, p, report_schema, escaped)
    for k, b in enumerate(BAD):
        p = os.path.join(work, 'string-%d.vacb' % k)
        with open(p, 'wb') as f:
            f.write(binary_with_string(convert, work, b'n' + b))
        validate_file(validate, p, report_schema)
    # The file name itself is input too.
    odd = os.path.join(work, 'file-\xff.vac'.encode('latin-1').decode('utf-8', 'surrogateescape'))
    with open(odd, 'wb') as f:
        f.write(b'')
    validate_file(validate, odd, report_schema)
    # JSON slices of every conformance file that has golden slices, at each golden time.
    slices = 0
    for d in sorted(glob.glob(os.path.join(source, 'conformance', 'slices', '*'))):
        if not os.path.isdir(d):
            continue
        src = os.path.join(source, 'conformance', 'valid', os.path.basename(d) + '.vac')
        for txt in sorted(glob.glob(os.path.join(d, 't*.txt'))):
            t = os.path.basename(txt)[1:-4]
            out = os.path.join(work, 'slice.json')
            r = subprocess.run([slicer, src, '--time', t, '-o', out], capture_output=True)
            if r.returncode != 0:
                fail('vac-slice %s --time %s: exit %d %s' % (src, t, r.returncode, r.stderr.decode('utf-8', 'replace')))
                continue
            doc = check_json('slice of %s at %s' % (os.path.basename(src), t), open(out, 'rb').read(), slice_schema)
            if doc is not None and doc.get('time') != float(t):
                fail('slice of %s at %s: time %r' % (src, t, doc.get('time')))
            slices += 1
    if slices == 0:
        fail('no conformance slice was checked')
    print('%d conformance files, %d hostile inputs, %d JSON slices checked%s' %
          (len(files), len(hostile_inputs()) + len(BAD) + 1, slices,
           '' if jsonschema else ' (python3-jsonschema missing: JSON parsed, schemas not checked)'))
    return 1 if FAILURES else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))

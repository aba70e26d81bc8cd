#!/usr/bin/env python3
"""A deliberately partial VAC validator, written from spec/vac-format.md and spec/codes.json
alone (no libvac), to show how the suite treats an implementation that does a few things:
declared in partial_impl.profile.json, it gets PASS for those and NOT-IMPLEMENTED for the rest.

    partial_impl.py FILE     # prints a report of spec/report.schema.json; exit 0, 1, 2 (9.5),
                             # or 3 for input it does not implement (binary, .vec)

What it checks: XML well-formedness (7.1, by Python's expat), the root element (7.2), the
version attribute (7.3), unique ids in each layer (3.2) and open-edge start/end references
(3.2). Nothing else.
"""
import json
import re
import sys
import xml.parsers.expat

SEVERITY = {'XML_SYNTAX': 'fatal', 'NOT_VAC': 'fatal', 'BAD_VERSION': 'fatal', 'UNSUPPORTED_VERSION': 'fatal',
            'NEWER_MINOR_VERSION': 'warning', 'DUPLICATE_ID': 'error', 'UNRESOLVED_REFERENCE': 'error'}
CELLS = ('key-vertex', 'key-open-edge', 'key-closed-edge', 'key-face', 'inbetween-vertex', 'inbetween-open-edge',
         'inbetween-closed-edge', 'inbetween-face')


def issue(code, message, line=None, column=None, layer=None, cells=()):
    i = {'code': code, 'severity': SEVERITY[code], 'message': message, 'location': {}, 'cells': list(cells),
         'count': 1}
    if line:
        i['location'] = {'line': line, 'column': column + 1}
    if layer is not None:
        i['layer'] = layer
    return i


def not_vac(data):
    """Spec 7.1.1: input that is no .vac at all (empty, not XML, another root element)."""
    text = data[3:] if data.startswith(b'\xef\xbb\xbf') else data
    text = text.lstrip(b' \t\r\n')
    if not text or not text.startswith(b'<'):
        return True
    m = re.search(rb'<([^?!\s/>][^\s/>]*)', re.sub(rb'<!--.*?-->', b'', text, flags=re.S))
    return bool(m) and m.group(1) != b'vac'


def check(data):
    if not_vac(data):
        return [issue('NOT_VAC', 'the input is not a .vac document', 1, 1)]
    issues = []
    layers = []          # per layer: {id: line}, [(edge id, attribute, referenced id, line)]
    stack = []
    p = xml.parsers.expat.ParserCreate()

    def start(name, attrs):
        line, col = p.CurrentLineNumber, p.CurrentColumnNumber
        if not stack:
            if name != 'vac':
                issues.append(issue('NOT_VAC', 'the root element is <%s>, not <vac>' % name, line, col))
                raise StopIteration
            m = re.fullmatch(r'(\d+)\.(\d+)', attrs.get('version', ''))
            if not m or int(m.group(1)) > 65535 or int(m.group(2)) > 65535:  # 7.3: each part 0..65535
                issues.append(issue('BAD_VERSION', 'version is not MAJOR.MINOR', line, col))
                raise StopIteration
            if int(m.group(1)) != 1:
                issues.append(issue('UNSUPPORTED_VERSION', 'major version %s' % m.group(1), line, col))
                raise StopIteration
            if int(m.group(2)) > 0:
                issues.append(issue('NEWER_MINOR_VERSION', 'minor version %s' % m.group(2), line, col))
        elif name == 'layer' and stack == ['vac']:
            layers.append(({}, []))
        elif name in CELLS and stack[-1:] == ['layer'] and layers:
            ids, refs = layers[-1]
            cid = attrs.get('id', '')
            if cid.isdigit():
                if int(cid) in ids:
                    issues.append(issue('DUPLICATE_ID', 'id %s is used twice' % cid, line, col, len(layers) - 1,
                                        [int(cid)]))
                else:
                    ids[int(cid)] = line
                if name == 'key-open-edge':
                    for a in ('start', 'end'):
                        if attrs.get(a, '').isdigit():
                            refs.append((int(cid), int(attrs[a]), line, col))
        stack.append(name)

    p.StartElementHandler = start
    p.EndElementHandler = lambda name: stack.pop()
    try:
        p.Parse(data, True)
    except xml.parsers.expat.ExpatError as e:
        return [issue('XML_SYNTAX', str(e), e.lineno, e.offset)]
    except StopIteration:
        return issues
    for k, (ids, refs) in enumerate(layers):
        for edge, ref, line, col in refs:
            if ref not in ids:
                issues.append(issue('UNRESOLVED_REFERENCE', 'edge %d refers to %d, no cell' % (edge, ref), line, col,
                                    k, [edge, ref]))
    return issues


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    path = argv[1]
    try:
        with open(path, 'rb') as f:
            data = f.read()
    except OSError:
        return 3  # IO_ERROR is not implemented either
    if not data.lstrip().startswith(b'<') or b'<vec' in data[:200]:
        return 3  # binary and VPaint files: not implemented
    issues = check(data)
    counts = {s: sum(1 for i in issues if i['severity'] == s) for s in ('fatal', 'error', 'warning', 'info')}
    report = {'validator': 'partial_impl 0', 'formatVersion': '1.0', 'files': [{
        'file': path, 'format': 'xml', 'readable': not counts['fatal'], 'valid': not counts['fatal'] + counts['error'],
        'counts': counts, 'truncated': False, 'issues': issues}]}
    print(json.dumps(report))
    return 2 if counts['fatal'] else 1 if counts['error'] else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))

#!/usr/bin/env python3
"""The code catalogue as data: spec/codes.json, generated from include/vac/codes.def.

    python3 conformance/tools/codes_json.py           # rewrite spec/codes.json
    python3 conformance/tools/codes_json.py --check   # exit 1 unless codes.def, codes.json
                                                      # and spec/invariants.md agree

codes.def is the source the SDK compiles; spec/invariants.md is the normative list (chapter
11); codes.json is what implementations outside the SDK read. The check compares all three
(code, severity, clause) and the summary of codes.def with codes.json, so a code added to one
and not the others fails CI until this script is rerun.
"""
import json
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
CODES_DEF = os.path.join(ROOT, 'include', 'vac', 'codes.def')
INVARIANTS = os.path.join(ROOT, 'spec', 'invariants.md')
CODES_JSON = os.path.join(ROOT, 'spec', 'codes.json')

DEF_LINE = re.compile(r'^VAC_CODE\(\s*\w+\s*,\s*"(\w+)"\s*,\s*(\w+)\s*,\s*"([^"]*)"\s*,\s*"((?:[^"\\]|\\.)*)"\s*\)')
SPEC_ROW = re.compile(r'^\| `([A-Z0-9_]+)` \| (fatal|error|warning|info) \| ([0-9A-Z][0-9.]*) \|')


def from_codes_def():
    codes = []
    with open(CODES_DEF, encoding='utf-8') as f:
        for line in f:
            m = DEF_LINE.match(line)
            if m:
                summary = re.sub(r'\\(.)', r'\1', m.group(4))
                codes.append({'code': m.group(1), 'severity': m.group(2).lower(), 'clause': m.group(3),
                              'summary': summary})
    return codes


def from_invariants():
    rows = {}
    with open(INVARIANTS, encoding='utf-8') as f:
        for line in f:
            m = SPEC_ROW.match(line)
            if m:
                rows.setdefault(m.group(1), []).append({'severity': m.group(2), 'clause': m.group(3)})
    return rows


def catalogue():
    return {'description': 'The issue codes of the .vac format (spec/invariants.md, chapter 11), generated '
                           'from include/vac/codes.def by conformance/tools/codes_json.py. Codes are '
                           'stable: never renamed or reused.',
            'codes': from_codes_def()}


def text(data):
    return json.dumps(data, indent=1, ensure_ascii=False) + '\n'


def check():
    problems = []
    want = catalogue()
    try:
        with open(CODES_JSON, encoding='utf-8') as f:
            have = f.read()
    except OSError as e:
        have = ''
        problems.append('cannot read spec/codes.json: %s' % e)
    if have and have != text(want):
        problems.append('spec/codes.json is not what codes.def gives (run python3 conformance/tools/codes_json.py)')
        try:
            have_codes = {c['code']: c for c in json.loads(have)['codes']}
        except (ValueError, KeyError, TypeError):
            have_codes = {}
        want_codes = {c['code']: c for c in want['codes']}
        for name in sorted(set(have_codes) | set(want_codes)):
            if have_codes.get(name) != want_codes.get(name):
                problems.append('  %s: codes.json %s, codes.def %s' % (name, have_codes.get(name), want_codes.get(name)))
    spec = from_invariants()
    seen = set()
    for c in want['codes']:
        if c['code'] in seen:
            problems.append('%s is listed twice in codes.def' % c['code'])
        seen.add(c['code'])
        rows = spec.get(c['code'])
        if not rows:
            problems.append('%s is in codes.def but not in spec/invariants.md' % c['code'])
            continue
        if len(rows) > 1:
            problems.append('%s is listed %d times in spec/invariants.md' % (c['code'], len(rows)))
        if rows[0]['severity'] != c['severity'] or rows[0]['clause'] != c['clause']:
            problems.append('%s: spec/invariants.md says %s %s, codes.def %s %s'
                            % (c['code'], rows[0]['severity'], rows[0]['clause'], c['severity'], c['clause']))
    for name in sorted(set(spec) - seen):
        problems.append('%s is in spec/invariants.md but not in codes.def' % name)
    return problems


def main(argv):
    if argv[1:] == ['--check']:
        problems = check()
        for p in problems:
            print('codes_json: ' + p, file=sys.stderr)
        if not problems:
            print('codes_json: codes.def, spec/codes.json and spec/invariants.md agree (%d codes)'
                  % len(from_codes_def()))
        return 1 if problems else 0
    if argv[1:]:
        print(__doc__, file=sys.stderr)
        return 2
    with open(CODES_JSON, 'w', encoding='utf-8') as f:
        f.write(text(catalogue()))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))

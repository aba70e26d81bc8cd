#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs the VAC conformance suite (conformance/manifest.json) against a validator.

    python3 conformance/run_conformance.py [options] -- COMMAND [ARGS...]

For every selected file the runner calls COMMAND ARGS... [LIMIT ARGS] FILE in the current
directory (FILE is an absolute path; write {file} in ARGS to put it elsewhere) and reads a JSON
report in the schema of spec/report.schema.json on standard output. conformance/README.md is
the contract: the levels, the manifest fields, profiles, limits and exit statuses.

Validator options:
  --limit-format TEXT    how a limit of the manifest is passed (default '--limit {name}={value}';
                         the text is split on spaces)
  --write-golden         (libvac only) write each report as FILE.report.json; refuses unless
                         COMMAND is libvac's vac-validate
  --check-golden         the same as --level reference

"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), 'tools'))
import harness  # noqa: E402
import schema_check  # noqa: E402

from harness import PASS, FAIL, NOT_IMPLEMENTED  # noqa: E402

__doc__ += harness.COMMON_HELP
BAD = ('error', 'fatal')


def essence(report, path):
    """The parts of a report that must stay stable, for golden comparisons (Reference level)."""
    out = []
    for f in report.get('files', []):
        issues = []
        for i in f.get('issues', []):
            kept = {k: i.get(k) for k in ('code', 'severity', 'cells', 'time', 'count')}
            kept['line'] = i.get('location', {}).get('line')
            issues.append(kept)
        out.append({'file': path, 'readable': f.get('readable'), 'valid': f.get('valid'), 'issues': issues})
    return out


def codes_of(e):
    ex = e['expect']
    return sorted(set(ex['must']['codes']) | {c for s in ex['should']['codeSets'] for c in s})


def profile_gaps(e, o, level):
    """Why `e` is outside the profile at `level` (empty: inside)."""
    why = ['feature %s is not in the profile' % f for f in harness.missing_features(e, o)]
    if o.codes is None:
        return why
    ex = e['expect']
    if level == 'must':
        if not ex['must']['valid'] and not set(ex['must']['codes']) & o.codes:
            why.append('code %s is not in the profile' % ' or '.join(ex['must']['codes']))
    else:
        if not any(set(s) <= o.codes for s in ex['should']['codeSets']):
            best = min(ex['should']['codeSets'], key=lambda s: len(set(s) - o.codes))
            why.append('codes %s are not in the profile' % ' '.join(sorted(set(best) - o.codes)))
    return why


def check_must(e, run, report, schema, codes):
    """MUST: a schema-valid report of one file, the right exit status; a valid file gets no
    error or fatal; an invalid one gets one of its codes at error/fatal, blaming its cell."""
    must = e['expect']['must']
    probs = []
    if run.status not in must['exit']:
        probs.append('exit status %s, expected %s' % (run.status, ' or '.join(map(str, must['exit']))))
    if report is None:
        return probs
    try:
        bad_schema = schema_check.errors(schema, report)
    except schema_check.SchemaError as err:
        bad_schema = [str(err)]
    probs += ['report does not follow spec/report.schema.json: ' + p for p in bad_schema[:5]]
    files = report.get('files') if isinstance(report, dict) else None
    if not isinstance(files, list) or len(files) != 1:
        probs.append('the report must hold exactly one file, it holds %s'
                     % (len(files) if isinstance(files, list) else 'none'))
        return probs
    f = files[0] if isinstance(files[0], dict) else {}
    issues = [i for i in f.get('issues', []) if isinstance(i, dict)]
    for i in issues:
        c = i.get('code')
        if c not in codes and ':' not in str(c):
            probs.append('code %s is neither in spec/codes.json nor namespaced (vendor:NAME)' % c)
    errors = [i for i in issues if i.get('severity') in BAD and ':' not in str(i.get('code'))]
    if must['valid']:
        if errors:
            probs.append('a valid file got %s' % ', '.join(sorted({'%s (%s)' % (i.get('code'), i.get('severity'))
                                                                     for i in errors})))
        if f.get('valid') is not True:
            probs.append('"valid" is %s for a valid file' % json.dumps(f.get('valid')))
        return probs
    if f.get('valid') is not False:
        probs.append('"valid" is %s for an invalid file' % json.dumps(f.get('valid')))
    mine = [i for i in errors if i.get('code') in must['codes']]
    if not mine:
        probs.append('expected %s at error or fatal severity, got %s'
                     % (' or '.join(must['codes']), ', '.join(sorted({str(i.get('code')) for i in issues})) or 'nothing'))
    elif must['cell'] is not None:
        blamed = sorted({i['cells'][0] for i in mine if i.get('cells')})
        if must['cell'] not in blamed:
            probs.append('%s blames cells %s, expected cell %d first' % (mine[0].get('code'), blamed, must['cell']))
    return probs


def check_should(e, report, codes):
    """SHOULD: the exact set of codes (one of the accepted sets, optional codes aside), the
    exact blamed cells, default severities, one issue per (code, layer, blamed cell), the line."""
    should = e['expect']['should']
    issues = [i for i in report['files'][0].get('issues', []) if ':' not in str(i.get('code'))]
    got = {i.get('code') for i in issues}
    core = got - set(should['optional'])
    probs = []
    if not any(core == set(s) for s in should['codeSets']):
        probs.append('codes %s, expected %s%s' % (sorted(got), ' or '.join(str(sorted(s)) for s in should['codeSets']),
                                                  ' (and optionally %s)' % should['optional'] if should['optional'] else ''))
    if should['cells'] is not None:
        cells = sorted({i['cells'][0] for i in issues if i.get('cells') and i.get('code') not in should['optional']})
        if cells != sorted(should['cells']):
            probs.append('blamed cells %s, expected %s' % (cells, sorted(should['cells'])))
    seen = set()
    for i in issues:
        c = i.get('code')
        if c in codes and i.get('severity') != codes[c]['severity']:
            probs.append('%s reported as %s, its default severity is %s' % (c, i.get('severity'), codes[c]['severity']))
        key = (c, i.get('layer'), (i.get('cells') or [None])[0])
        if key in seen:
            probs.append('%s on layer %s, cell %s is reported more than once (fold it, spec 9.3)' % key)
        seen.add(key)
    if should['line'] is not None:
        lines = sorted({i.get('location', {}).get('line') for i in issues if i.get('code') == e['covers']} - {None})
        if lines and should['line'] not in lines:
            probs.append('%s points at line %s, expected line %d' % (e['covers'], lines, should['line']))
    return probs


def check_reference(e, report):
    golden = os.path.join(harness.HERE, e['expect']['reference']['golden'])
    if not os.path.exists(golden):
        return ['no golden report ' + e['expect']['reference']['golden']]
    want = essence(harness.load_json(golden), e['file'])
    got = essence(report, e['file'])
    if got != want:
        return ['report differs from the golden one:', 'got  ' + json.dumps(got), 'want ' + json.dumps(want)]
    return []


def is_libvac(command):
    r = harness.run(command[:1] + ['--version'], 30)
    return r.status == 0 and r.stdout.decode('utf-8', 'replace').startswith('vac-validate (libvac ')


def write_golden(manifest, o, entries):
    """Reference implementation only: writes each report next to its file."""
    command = list(o.command)
    if os.sep in command[0] and not os.path.isabs(command[0]):
        command[0] = os.path.abspath(command[0])
    if not is_libvac(command):
        raise harness.UsageError('--write-golden writes the reference reports: COMMAND must be libvac\'s '
                                 'vac-validate (its --version starts with "vac-validate (libvac ")')
    n = 0
    for e in entries:
        if not e['expect']['reference']:
            continue
        # Run where the golden reports say the file is: they name it relative to conformance/.
        r = harness.run(command_for(e, o, command, e['file']), o.timeout, cwd=harness.HERE)
        with open(os.path.join(harness.HERE, e['expect']['reference']['golden']), 'wb') as g:
            g.write(r.stdout)
        n += 1
    print('wrote %d golden reports' % n)
    return 0


def limit_args(e, o):
    fmt = (o.extra.get('--limit-format') or ['--limit {name}={value}'])[-1]
    out = []
    for name, value in sorted(e.get('limits', {}).items()):
        out += [a.format(name=name, value=value) for a in fmt.split()]
    return out


def command_for(e, o, command, path):
    """COMMAND ARGS [LIMIT ARGS] FILE, or the limit arguments and FILE where ARGS say {file}."""
    extra = limit_args(e, o) + [path]
    if '{file}' not in command:
        return command + extra
    k = command.index('{file}')
    return command[:k] + extra + command[k + 1:]


def every_level(e, levels, gaps, outcome):
    """`outcome` at each level the entry has and the profile covers; NOT-IMPLEMENTED elsewhere."""
    return {l: (NOT_IMPLEMENTED, gaps[l]) if gaps[l] else outcome for l in levels
            if l != 'reference' or e['expect']['reference']}


def judge(e, o, levels, gaps, schema, codes):
    """Runs the implementation on one entry (unless no level is in the profile) and applies
    the checks of each level in order."""
    if all(gaps.values()):
        return every_level(e, levels, gaps, None)
    r = harness.run(command_for(e, o, o.command, os.path.join(harness.HERE, e['file'])), o.timeout)
    if r.timed_out:
        return every_level(e, levels, gaps, (FAIL, ['timed out after %g s' % o.timeout]))
    if r.status is None:
        return every_level(e, levels, gaps, (FAIL, ['cannot run the command: ' + r.stderr.decode('utf-8', 'replace')]))
    if r.status == harness.NOT_IMPLEMENTED_EXIT:
        return every_level(e, levels, {l: [] for l in levels},
                           (NOT_IMPLEMENTED, ['the implementation exited 3 (not implemented)']))
    report, probs = None, []
    try:
        report = json.loads(r.stdout.decode('utf-8'))
    except (ValueError, UnicodeDecodeError) as err:
        probs.append('no JSON report on standard output (%s); %s' % (err, r.describe()))
    probs = check_must(e, r, report, schema, codes) + probs
    outcomes, below_failed = {}, False
    for l in every_level(e, levels, gaps, None):
        if gaps[l]:
            outcomes[l] = (NOT_IMPLEMENTED, gaps[l])
            continue
        if below_failed:
            probs = probs if l == 'must' else ['fails the level below']
        elif l == 'should':
            probs = check_should(e, report, codes)
        elif l == 'reference':
            probs = check_reference(e, report)
        outcomes[l] = (FAIL if probs else PASS, probs)
        below_failed = below_failed or bool(probs)
    return outcomes


def main(argv):
    o = harness.parse(argv[1:], __doc__, flags=('--write-golden', '--check-golden'), valued=('--limit-format',))
    if o.extra.get('--check-golden'):
        o.level = 'reference'
    manifest = harness.load_manifest('manifest.json')
    entries = harness.select(manifest['files'], o, codes_of)
    if o.list:
        for e in entries:
            print(e['file'])
        return 0
    if o.extra.get('--write-golden'):
        return write_golden(manifest, o, entries)
    schema = harness.load_json(os.path.join(harness.ROOT, 'spec', 'report.schema.json'))
    codes = harness.catalogue()
    levels = o.levels()
    results = harness.Results('run_conformance', manifest, o, levels)
    for e in entries:
        gaps = {l: profile_gaps(e, o, l) for l in levels}
        results.add(e, judge(e, o, levels, gaps, schema, codes))
    return results.emit()


if __name__ == '__main__':
    sys.exit(harness.main_wrapper('run_conformance', __doc__, lambda: main(sys.argv)))

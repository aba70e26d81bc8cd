#!/usr/bin/env python3
"""Runs the libvac conformance suite against any validator.

    python3 conformance/run_conformance.py [options] -- COMMAND [ARGS...]

For every file of conformance/manifest.json the runner calls COMMAND ARGS... FILE from the
conformance folder (FILE is relative, e.g. invalid/TIME_ORDER/backward.vac) and reads a JSON
report on stdout in the schema of spec/report.schema.json; it needs, per issue, "code" and
"cells" (the first cell is the one blamed). A file passes when the set of codes reported equals
the manifest's "codes" and the set of blamed cells equals its "cells" (unless "cells" is
null); a valid file must get nothing at Error or Fatal severity, an invalid one something.

Options:
  --write-golden   write each report to FILE.report.json (our implementation only)
  --check-golden   also compare each report with FILE.report.json: code, severity, cells,
                   time, count and line of every issue (messages may change)
  --filter TEXT    run only files whose path contains TEXT
  -v               print every file, not only failures
Exit status: 0 when every file passes, 1 otherwise, 2 on usage errors.
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def essence(report):
    """The parts of a report that must stay stable, for golden comparisons."""
    out = []
    for f in report.get('files', []):
        issues = []
        for i in f.get('issues', []):
            kept = {k: i.get(k) for k in ('code', 'severity', 'cells', 'time', 'count')}
            kept['line'] = i.get('location', {}).get('line')
            issues.append(kept)
        out.append({'file': f.get('file'), 'readable': f.get('readable'), 'valid': f.get('valid'),
                    'issues': issues})
    return out


def main(argv):
    if '--' not in argv:
        print(__doc__, file=sys.stderr)
        return 2
    sep = argv.index('--')
    opts, command = argv[1:sep], argv[sep + 1:]
    if not command:
        print('run_conformance: no command after --', file=sys.stderr)
        return 2
    write_golden = '--write-golden' in opts
    check_golden = '--check-golden' in opts
    verbose = '-v' in opts
    filt = None
    if '--filter' in opts:
        k = opts.index('--filter')
        if k + 1 >= len(opts):
            print('run_conformance: --filter needs a value', file=sys.stderr)
            return 2
        filt = opts[k + 1]
    # Resolve a relative program path against the caller's directory, since we run elsewhere.
    if os.sep in command[0] and not os.path.isabs(command[0]):
        command[0] = os.path.abspath(command[0])
    with open(os.path.join(HERE, 'manifest.json')) as f:
        manifest = json.load(f)

    failures = 0
    count = 0
    for entry in manifest['files']:
        path = entry['file']
        if filt and filt not in path:
            continue
        count += 1
        proc = subprocess.run(command + [path], cwd=HERE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        problems = []
        try:
            report = json.loads(proc.stdout.decode('utf-8'))
        except (ValueError, UnicodeDecodeError) as e:
            report = None
            problems.append('no JSON report on stdout (%s); exit status %d; stderr: %s'
                            % (e, proc.returncode, proc.stderr.decode('utf-8', 'replace').strip()[:300]))
        if report is not None:
            issues = [i for f in report.get('files', []) for i in f.get('issues', [])]
            codes = sorted({i.get('code') for i in issues})
            cells = sorted({i['cells'][0] for i in issues if i.get('cells')})
            if codes != sorted(entry['codes']):
                problems.append('codes %s, expected %s' % (codes, sorted(entry['codes'])))
            if entry.get('cells') is not None and cells != sorted(entry['cells']):
                problems.append('blamed cells %s, expected %s' % (cells, sorted(entry['cells'])))
            errors = [i for i in issues if i.get('severity') in ('error', 'fatal')]
            if entry['valid'] and errors:
                problems.append('a valid file got %d errors' % len(errors))
            if not entry['valid'] and not errors:
                problems.append('an invalid file got no error')
            golden = os.path.join(HERE, path + '.report.json')
            if write_golden and entry.get('golden', True):
                with open(golden, 'w') as g:
                    g.write(proc.stdout.decode('utf-8'))
            elif check_golden and entry.get('golden', True):
                if not os.path.exists(golden):
                    problems.append('no golden report ' + path + '.report.json')
                else:
                    with open(golden) as g:
                        want = essence(json.load(g))
                    if essence(report) != want:
                        problems.append('report differs from the golden one:\n    got  %s\n    want %s'
                                        % (json.dumps(essence(report)), json.dumps(want)))
        if problems:
            failures += 1
            print('FAIL %s\n  %s' % (path, '\n  '.join(problems)))
        elif verbose:
            print('ok   %s' % path)
    print('%d of %d conformance files passed' % (count - failures, count))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))

"""What the three runners of the suite share (conformance/README.md, "Runners"): options,
profiles, selection, running a command with a timeout, outcomes per level, and the text,
JSON and JUnit XML outputs. Python 3 standard library only."""
import fnmatch
import json
import os
import signal
import subprocess
import sys
import xml.sax.saxutils

HERE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
ROOT = os.path.normpath(os.path.join(HERE, '..'))

PASS, FAIL, NOT_IMPLEMENTED = 'PASS', 'FAIL', 'NOT-IMPLEMENTED'
OUTCOMES = (PASS, FAIL, NOT_IMPLEMENTED)
# An implementation exits with this status for an input it does not implement.
NOT_IMPLEMENTED_EXIT = 3
FEATURES = ('xml', 'binary', 'vec', 'inbetween', 'animated-cycles', 'geometry', 'evaluation', 'limits',
            'roundtrip')


class UsageError(Exception):
    pass


def load_json(path):
    with open(path, encoding='utf-8') as f:
        return json.load(f)


FORMAT_MAJOR = '1'   # the manifest layout these runners read (README: "Versions and releases")


def load_manifest(rel):
    m = load_json(os.path.join(HERE, rel))
    if str(m.get('formatVersion', '')).split('.')[0] != FORMAT_MAJOR:
        raise UsageError('%s has formatVersion %s; this runner reads %s.x' % (rel, m.get('formatVersion'),
                                                                            FORMAT_MAJOR))
    return m


def catalogue():
    return {c['code']: c for c in load_json(os.path.join(ROOT, 'spec', 'codes.json'))['codes']}


def split_list(text):
    return [t for t in (s.strip() for s in text.split(',')) if t]


COMMON_HELP = """\
Profile (what the implementation declares it implements; default: everything):
  --profile FILE         a JSON file {"name": ..., "features": [...], "codes": [...] or "all",
                         "level": "must"|"should"|"reference"}; the flags below override it
  --features F,...       features implemented (%s)
  --codes CODE,...       issue codes implemented (spec/codes.json)
  --level LEVEL          the highest level claimed: must (default), should or reference
Selection (an empty selection is an error):
  --include GLOB         only files whose manifest path matches (repeatable)
  --exclude GLOB         leave out files whose path matches (repeatable)
  --feature F            only files that need feature F (repeatable)
  --exclude-feature F    leave out files that need feature F (repeatable)
  --code CODE            only files about CODE (repeatable)
Running and output:
  --timeout SECONDS      per command (default 60); a command that takes longer FAILs
  --format text|json|junit   output format (default text)
  --output FILE          write the output there instead of standard output
  -v, --verbose          list every file, not only failures
  --list                 print the selected files and exit
Exit status: 0 no in-profile failure, 1 some in-profile file FAILs (or none passed),
2 bad usage (unknown option, empty selection, unreadable profile).
""" % ', '.join(FEATURES)

LEVELS = ('must', 'should', 'reference')


class Options:
    def __init__(self):
        self.profile_name = None
        self.features = None        # None: every feature
        self.codes = None           # None: every code
        self.level = 'must'
        self.include, self.exclude, self.only_features, self.no_features, self.only_codes = [], [], [], [], []
        self.timeout = 60.0
        self.format = 'text'
        self.output = None
        self.verbose = False
        self.list = False
        self.extra = {}
        self.command = []

    def levels(self):
        """The levels checked: the one claimed and those below it."""
        return list(LEVELS[:LEVELS.index(self.level) + 1])


def parse(argv, doc, flags=(), valued=()):
    """Parses runner options up to `--`; the rest is the command. `flags` and `valued` are
    the runner's own options (stored in Options.extra)."""
    o = Options()
    own = argv[:argv.index('--')] if '--' in argv else argv
    if '--help' in own or '-h' in own:
        print(doc)
        sys.exit(0)
    if '--' not in argv:
        raise UsageError('no command: put it after --')
    sep = argv.index('--')
    args, o.command = argv[:sep], argv[sep + 1:]
    if not o.command:
        raise UsageError('no command after --')
    profile_file = None
    i = 0

    def value():
        nonlocal i
        if i + 1 >= len(args):
            raise UsageError('%s needs a value' % args[i])
        i += 1
        return args[i]
    overrides = {}
    while i < len(args):
        a = args[i]
        if a == '--profile':
            profile_file = value()
        elif a == '--features':
            overrides['features'] = split_list(value())
        elif a == '--codes':
            overrides['codes'] = split_list(value())
        elif a == '--level':
            overrides['level'] = value()
        elif a == '--include':
            o.include.append(value())
        elif a == '--exclude':
            o.exclude.append(value())
        elif a == '--feature':
            o.only_features.append(value())
        elif a == '--exclude-feature':
            o.no_features.append(value())
        elif a == '--code':
            o.only_codes.append(value())
        elif a == '--timeout':
            try:
                o.timeout = float(value())
            except ValueError:
                raise UsageError('--timeout needs a number of seconds')
            if not o.timeout > 0:
                raise UsageError('--timeout must be positive')
        elif a == '--format':
            o.format = value()
            if o.format not in ('text', 'json', 'junit'):
                raise UsageError('--format must be text, json or junit')
        elif a == '--output':
            o.output = value()
        elif a in ('-v', '--verbose'):
            o.verbose = True
        elif a == '--list':
            o.list = True
        elif a in flags:
            o.extra[a] = True
        elif a in valued:
            o.extra.setdefault(a, []).append(value())
        else:
            raise UsageError('unknown option %s' % a)
        i += 1
    profile = {}
    if profile_file:
        try:
            profile = load_json(profile_file)
        except (OSError, ValueError) as e:
            raise UsageError('cannot read profile %s: %s' % (profile_file, e))
        if not isinstance(profile, dict):
            raise UsageError('profile %s is not a JSON object' % profile_file)
        unknown = set(profile) - {'name', 'features', 'codes', 'level', 'description'}
        if unknown:
            raise UsageError('profile %s: unknown fields %s' % (profile_file, sorted(unknown)))
    profile.update(overrides)
    o.profile_name = profile.get('name')
    codes = catalogue()
    if profile.get('features', 'all') != 'all':
        o.features = set(profile['features'])
        bad = o.features - set(FEATURES)
        if bad:
            raise UsageError('unknown features %s (known: %s)' % (sorted(bad), ', '.join(FEATURES)))
    if profile.get('codes', 'all') != 'all':
        o.codes = set(profile['codes'])
        bad = {c for c in o.codes if c not in codes and ':' not in c}
        if bad:
            raise UsageError('unknown codes %s (see spec/codes.json)' % sorted(bad))
    o.level = profile.get('level', 'must')
    if o.level not in LEVELS:
        raise UsageError('--level must be one of %s' % ', '.join(LEVELS))
    for f in o.only_features + o.no_features:
        if f not in FEATURES:
            raise UsageError('unknown feature %s (known: %s)' % (f, ', '.join(FEATURES)))
    for c in o.only_codes:
        if c not in codes:
            raise UsageError('unknown code %s (see spec/codes.json)' % c)
    return o


def select(entries, o, codes_of):
    """The entries the selection options keep; UsageError when none is left."""
    out = []
    for e in entries:
        path = e['file']
        if o.include and not any(fnmatch.fnmatch(path, g) for g in o.include):
            continue
        if any(fnmatch.fnmatch(path, g) for g in o.exclude):
            continue
        feats = set(e.get('features', []))
        if o.only_features and not feats & set(o.only_features):
            continue
        if feats & set(o.no_features):
            continue
        if o.only_codes and not set(codes_of(e)) & set(o.only_codes):
            continue
        out.append(e)
    if not out:
        raise UsageError('the selection is empty: no manifest entry matches the options')
    return out


def missing_features(entry, o):
    if o.features is None:
        return []
    return sorted(set(entry.get('features', [])) - o.features)


class Run:
    def __init__(self, status, stdout, stderr, timed_out):
        self.status, self.stdout, self.stderr, self.timed_out = status, stdout, stderr, timed_out

    def describe(self):
        err = self.stderr.decode('utf-8', 'replace').strip()
        return 'exit status %s%s' % (self.status, '; stderr: ' + err[:300] if err else '')


def run(command, timeout, cwd=None):
    """Runs `command` in its own process group; kills the group after `timeout` seconds."""
    try:
        p = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                             cwd=cwd, start_new_session=(os.name == 'posix'))
    except OSError as e:
        return Run(None, b'', str(e).encode(), False)
    try:
        out, err = p.communicate(timeout=timeout)
        return Run(p.returncode, out, err, False)
    except subprocess.TimeoutExpired:
        if os.name == 'posix':
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except OSError:
                pass
        else:
            p.kill()
        out, err = p.communicate()
        return Run(None, out, err, True)


class Results:
    """Outcome per (entry, level) and the problems of each failure."""

    def __init__(self, runner, manifest, o, levels):
        self.runner, self.manifest, self.o, self.levels = runner, manifest, o, levels
        self.rows = []

    def add(self, entry, outcomes):
        """outcomes: level -> (outcome, [problems]); a level missing does not apply."""
        self.rows.append((entry, outcomes))

    def summary(self):
        s = {l: {k: 0 for k in OUTCOMES} for l in self.levels}
        for _, outcomes in self.rows:
            for l, (out, _) in outcomes.items():
                s[l][out] += 1
        return s

    def status(self):
        s = self.summary()
        if any(s[l][FAIL] for l in self.levels):
            return 1
        if not s[self.levels[0]][PASS]:
            return 1  # an implementation that passes nothing is not one
        return 0

    def as_json(self):
        files = []
        for e, outcomes in self.rows:
            files.append({'file': e['file'], 'covers': e.get('covers', ''), 'clauses': e.get('clauses', []),
                          'levels': {l: {'outcome': out, 'problems': probs} for l, (out, probs) in outcomes.items()}})
        return {'runner': self.runner, 'suiteVersion': self.manifest.get('suiteVersion'),
                'formatVersion': self.manifest.get('formatVersion'), 'command': self.o.command,
                'profile': {'name': self.o.profile_name,
                            'features': sorted(self.o.features) if self.o.features is not None else 'all',
                            'codes': sorted(self.o.codes) if self.o.codes is not None else 'all',
                            'level': self.o.level},
                'levels': self.levels, 'summary': self.summary(), 'status': self.status(), 'files': files}

    def as_text(self):
        lines = []
        for e, outcomes in self.rows:
            for l in self.levels:
                if l not in outcomes:
                    continue
                out, probs = outcomes[l]
                if out == FAIL or self.o.verbose:
                    lines.append('%-15s %-9s %s  [%s; covers %s]' % (out, l, e['file'], ' '.join(e.get('clauses', [])),
                                                                   e.get('covers', '')))
                    lines += ['    ' + p for p in probs] if out != PASS else []
        s = self.summary()
        for l in self.levels:
            lines.append('%s level: %d PASS, %d FAIL, %d NOT-IMPLEMENTED' % (l, s[l][PASS], s[l][FAIL],
                                                                          s[l][NOT_IMPLEMENTED]))
        lines.append('suite %s (%s), profile %s: %s' % (self.manifest.get('suiteVersion'), self.runner,
                                                       self.o.profile_name or 'everything',
                                                       'conforms' if self.status() == 0 else 'does not conform'))
        return '\n'.join(lines) + '\n'

    def as_junit(self):
        q = xml.sax.saxutils.quoteattr
        s = self.summary()
        out = ['<?xml version="1.0" encoding="UTF-8"?>', '<testsuites name=%s>' % q('vac-conformance ' + self.runner)]
        for l in self.levels:
            n = sum(s[l].values())
            out.append('  <testsuite name=%s tests="%d" failures="%d" skipped="%d">'
                       % (q(l), n, s[l][FAIL], s[l][NOT_IMPLEMENTED]))
            for e, outcomes in self.rows:
                if l not in outcomes:
                    continue
                res, probs = outcomes[l]
                out.append('    <testcase classname=%s name=%s>' % (q('conformance.' + l), q(e['file'])))
                detail = 'clauses %s; covers %s\n%s' % (' '.join(e.get('clauses', [])), e.get('covers', ''),
                                                        '\n'.join(probs))
                if res == FAIL:
                    out.append('      <failure message=%s>%s</failure>'
                               % (q(probs[0] if probs else 'failed'), xml.sax.saxutils.escape(detail)))
                elif res == NOT_IMPLEMENTED:
                    out.append('      <skipped message=%s/>' % q('; '.join(probs) or 'not implemented'))
                out.append('    </testcase>')
            out.append('  </testsuite>')
        out.append('</testsuites>')
        return '\n'.join(out) + '\n'

    def emit(self):
        text = {'text': self.as_text, 'junit': self.as_junit,
                'json': lambda: json.dumps(self.as_json(), indent=1) + '\n'}[self.o.format]()
        if self.o.output:
            with open(self.o.output, 'w', encoding='utf-8') as f:
                f.write(text)
            if self.o.format != 'text':
                sys.stdout.write(self.as_text().splitlines()[-1] + '\n')
        else:
            sys.stdout.write(text)
        return self.status()


def main_wrapper(name, doc, body):
    """Runs body(); usage errors print a message and exit 2."""
    try:
        return body()
    except UsageError as e:
        print('%s: %s (see --help)' % (name, e), file=sys.stderr)
        return 2

#!/usr/bin/env python3
"""Tests of the suite's runners (Python 3 standard library only), run by CTest:

    VAC_VALIDATE=build/tools/vac-validate VAC_SLICE=build/tools/vac-slice \\
    VAC_CONVERT=build/tools/vac-convert python3 conformance/tools/test_runners.py

A null implementation fails, a hanging one times out, a partial one gets NOT-IMPLEMENTED (not
FAIL) for what it does not declare, libvac passes every level, bad usage is exit 2, the
outputs are well-formed, and golden reports cannot be written by another tool.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest
import xml.dom.minidom

TOOLS = os.path.dirname(os.path.abspath(__file__))
HERE = os.path.dirname(TOOLS)
ROOT = os.path.dirname(HERE)
sys.path.insert(0, TOOLS)
import schema_check  # noqa: E402

PY = sys.executable
VALIDATE = os.environ.get('VAC_VALIDATE')
SLICE = os.environ.get('VAC_SLICE')
CONVERT = os.environ.get('VAC_CONVERT')


def runner(name, args, command, cwd=None, timeout=600):
    p = subprocess.run([PY, os.path.join(HERE, name)] + args + ['--'] + command, cwd=cwd, timeout=timeout,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


def as_json(name, args, command, **kw):
    status, out, err = runner(name, args + ['--format', 'json'], command, **kw)
    return status, json.loads(out), err


def results_errors(res):
    with open(os.path.join(HERE, 'results.schema.json')) as f:
        return schema_check.errors(json.load(f), res)


def script(tmp, name, body):
    path = os.path.join(tmp, name)
    with open(path, 'w') as f:
        f.write('#!%s\n%s\n' % (PY, body))
    os.chmod(path, 0o755)
    return path




class Runner(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_null_implementation_fails(self):
        for body in ('print(\'{"files": []}\')', 'pass'):
            null = script(self.tmp, 'null.py', body)
            status, res, _ = as_json('run_conformance.py', ['--include', '*/[A-Fa-f]*'], [null])
            self.assertEqual(status, 1, body)
            s = res['summary']['must']
            self.assertEqual(s['PASS'], 0, body)
            self.assertEqual(s['NOT-IMPLEMENTED'], 0, body)
            self.assertGreater(s['FAIL'], 20, body)

    def test_valid_only_stub_fails_invalid_files(self):
        # A validator that calls everything valid, with a well-formed report.
        stub = script(self.tmp, 'stub.py', 'import json, sys\nprint(json.dumps({"validator": "stub", '
                      '"formatVersion": "1.0", "files": [{"file": sys.argv[-1], "format": "xml", "readable": True, '
                      '"valid": True, "counts": {"fatal": 0, "error": 0, "warning": 0, "info": 0}, '
                      '"truncated": False, "issues": []}]}))')
        status, res, _ = as_json('run_conformance.py', ['--include', 'valid/*', '--include', 'invalid/[S-T]*'], [stub])
        self.assertEqual(status, 1)
        failed = {f['file'] for f in res['files'] if f['levels']['must']['outcome'] == 'FAIL'}
        passed = {f['file'] for f in res['files'] if f['levels']['must']['outcome'] == 'PASS'}
        self.assertIn('invalid/TIME_ORDER/backward.vac', failed)
        self.assertIn('valid/key-cells.vac', passed)

    def test_hanging_implementation_times_out(self):
        hang = script(self.tmp, 'hang.py', 'import time\ntime.sleep(120)')
        start = time.time()
        status, res, _ = as_json('run_conformance.py', ['--timeout', '1', '--include', 'valid/key-cells.vac'], [hang])
        self.assertLess(time.time() - start, 60)
        self.assertEqual(status, 1)
        self.assertEqual(res['files'][0]['levels']['must']['outcome'], 'FAIL')
        self.assertIn('timed out', res['files'][0]['levels']['must']['problems'][0])

    def test_partial_implementation_is_not_implemented_not_fail(self):
        partial = [PY, os.path.join(TOOLS, 'partial_impl.py')]
        profile = ['--profile', os.path.join(TOOLS, 'partial_impl.profile.json')]
        status, res, err = as_json('run_conformance.py', profile, partial)
        self.assertEqual(status, 0, err)
        for level in ('must', 'should'):
            s = res['summary'][level]
            self.assertEqual(s['FAIL'], 0, level)
            self.assertGreater(s['PASS'], 20, level)
            self.assertGreater(s['NOT-IMPLEMENTED'], 100, level)
        outcome = {f['file']: f['levels']['must']['outcome'] for f in res['files']}
        self.assertEqual(outcome['invalid/DUPLICATE_ID/twice.vac'], 'PASS')
        self.assertEqual(outcome['invalid/TIME_ORDER/backward.vac'], 'NOT-IMPLEMENTED')
        self.assertEqual(outcome['binary/valid/key-cells.vacb'], 'NOT-IMPLEMENTED')
        # Without its profile the same implementation FAILs what it does not do.
        status, res, _ = as_json('run_conformance.py', [], partial)
        self.assertEqual(status, 1)
        self.assertEqual({f['file']: f['levels']['must']['outcome'] for f in res['files']}
                         ['invalid/TIME_ORDER/backward.vac'], 'FAIL')

    def test_profile_by_flags(self):
        partial = [PY, os.path.join(TOOLS, 'partial_impl.py')]
        status, res, _ = as_json('run_conformance.py', ['--features', 'xml', '--codes', 'DUPLICATE_ID',
                                                        '--include', 'invalid/*'], partial)
        self.assertEqual(status, 0)
        outcome = {f['file']: f['levels']['must']['outcome'] for f in res['files']}
        self.assertEqual(outcome['invalid/DUPLICATE_ID/twice.vac'], 'PASS')
        self.assertEqual(outcome['invalid/UNRESOLVED_REFERENCE/missing-end.vac'], 'NOT-IMPLEMENTED')

    @unittest.skipUnless(VALIDATE, 'VAC_VALIDATE not set')
    def test_libvac_passes_every_level_with_a_relative_command(self):
        rel = os.path.relpath(VALIDATE, self.tmp)
        # (conformance.suite runs every file; here a relative path from another directory.)
        status, res, err = as_json('run_conformance.py', ['--level', 'reference', '--include', '*/[A-Ea-e]*'],
                                   [rel, '--format', 'json'], cwd=self.tmp)
        self.assertEqual(status, 0, err)
        for level in ('must', 'should', 'reference'):
            self.assertEqual(res['summary'][level]['FAIL'], 0)
            self.assertEqual(res['summary'][level]['NOT-IMPLEMENTED'], 0)
        self.assertGreater(res['summary']['reference']['PASS'], 10)

    @unittest.skipUnless(VALIDATE, 'VAC_VALIDATE not set')
    def test_limits_are_passed(self):
        # Without the limit arguments libvac reads the file: the entry fails.
        status, out, _ = runner('run_conformance.py', ['--include', 'invalid/LIMIT_CELLS/4-cells.vac',
                                                       '--limit-format', '--max-issues {value}'],
                                [VALIDATE, '--format', 'json'])
        self.assertEqual(status, 1, out)
        self.assertIn('expected LIMIT_CELLS', out)
        status, out, _ = runner('run_conformance.py', ['--include', 'invalid/LIMIT_*', '--feature', 'limits'],
                                [VALIDATE, '--format', 'json'])
        self.assertEqual(status, 0, out)

    def test_usage_errors(self):
        stub = [PY, '-c', 'pass']
        self.assertEqual(runner('run_conformance.py', ['--no-such-option'], stub)[0], 2)
        self.assertEqual(runner('run_conformance.py', ['--include', 'nothing/*'], stub)[0], 2)
        self.assertEqual(runner('run_conformance.py', ['--feature', 'telepathy'], stub)[0], 2)
        self.assertEqual(runner('run_conformance.py', ['--codes', 'NOT_A_CODE'], stub)[0], 2)
        self.assertEqual(runner('run_conformance.py', ['--level', 'perfect'], stub)[0], 2)
        self.assertEqual(runner('run_slices.py', ['--exclude', '*'], stub)[0], 2)
        self.assertEqual(runner('run_roundtrip.py', ['--timeout', 'soon'], stub)[0], 2)
        p = subprocess.run([PY, os.path.join(HERE, 'run_conformance.py')], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE)
        self.assertEqual(p.returncode, 2)

    def test_write_golden_refuses_other_tools(self):
        golden = os.path.join(HERE, 'invalid', 'TIME_ORDER', 'backward.vac.report.json')
        with open(golden, 'rb') as f:
            before = f.read()
        status, _, err = runner('run_conformance.py', ['--write-golden', '--include', 'invalid/TIME_ORDER/*'],
                                [PY, os.path.join(TOOLS, 'partial_impl.py')])
        self.assertEqual(status, 2)
        self.assertIn('libvac', err)
        with open(golden, 'rb') as f:
            self.assertEqual(f.read(), before)

    def test_json_output_follows_its_schema_and_junit_parses(self):
        partial = [PY, os.path.join(TOOLS, 'partial_impl.py')]
        args = ['--profile', os.path.join(TOOLS, 'partial_impl.profile.json'), '--include', 'invalid/[A-D]*']
        _, res, _ = as_json('run_conformance.py', args + ['--level', 'must'], partial)
        self.assertEqual(results_errors(res), [])
        self.assertTrue(all(f['clauses'] and f['covers'] for f in res['files']))
        status, out, _ = runner('run_conformance.py', args + ['--format', 'junit'], partial)
        doc = xml.dom.minidom.parseString(out)
        self.assertEqual(len(doc.getElementsByTagName('testsuite')), 2)
        self.assertTrue(doc.getElementsByTagName('skipped'))

    def test_manifests_are_complete(self):
        with open(os.path.join(HERE, 'manifest.json')) as f:
            m = json.load(f)
        with open(os.path.join(ROOT, 'spec', 'codes.json')) as f:
            codes = {c['code'] for c in json.load(f)['codes']}
        covered = set()
        for e in m['files']:
            self.assertTrue(e['clauses'], e['file'])
            self.assertIn(e['encoding'], e['features'], e['file'])
            self.assertEqual(os.path.exists(os.path.join(HERE, e['file'])), not e.get('absent'), e['file'])
            if e['expect']['reference']:
                self.assertTrue(os.path.exists(os.path.join(HERE, e['expect']['reference']['golden'])), e['file'])
            for s in e['expect']['should']['codeSets']:
                covered |= set(s)
            self.assertLessEqual(set(e['expect']['must']['codes']), covered, e['file'])
        self.assertEqual(covered - codes, set())
        self.assertEqual(codes - covered, set(m['noFile']), 'every code has a file or a noFile reason')
        with open(os.path.join(HERE, 'slices', 'manifest.json')) as f:
            for e in json.load(f)['slices']:
                for k in ('file', 'golden', 'binary'):
                    if k in e:
                        self.assertTrue(os.path.exists(os.path.join(HERE, e[k])), e[k])

    def test_schema_checker(self):
        with open(os.path.join(ROOT, 'spec', 'report.schema.json')) as f:
            schema = json.load(f)
        self.assertTrue(schema_check.errors(schema, {'files': []}))
        good = {'validator': 'x', 'formatVersion': '1.0', 'files': []}
        self.assertEqual(schema_check.errors(schema, good), [])
        self.assertTrue(schema_check.errors(schema, dict(good, formatVersion='1')))
        with self.assertRaises(schema_check.SchemaError):
            schema_check.errors({'format': 'email'}, 'a')

    @unittest.skipUnless(SLICE, 'VAC_SLICE not set')
    def test_slices(self):
        libvac = [SLICE, '{file}', '--time', '{time}', '-o', '{out}']
        status, res, err = as_json('run_slices.py', ['--include', '*/faces.vac*'], libvac)
        self.assertEqual(status, 0, err)
        self.assertEqual(res['summary']['must']['FAIL'], 0)
        self.assertEqual({f['file'].split('@')[0] for f in res['files']}, {'valid/faces.vac', 'binary/valid/faces.vacb'})
        self.assertEqual(results_errors(res), [])
        # Numbers moved by 1e-7 still agree; by 1e-3 they do not; exit 3 is NOT-IMPLEMENTED.
        shift = ('import os, re, subprocess, sys, tempfile\nout = os.path.join(tempfile.mkdtemp(), "s.txt")\n'
                 'subprocess.run([%r, sys.argv[1], "--time", sys.argv[2], "-o", out])\ntext = open(out).read()\n'
                 'def f(m):\n    t = m.group(0)\n    return repr(float(t) + %s) if "." in t else t\n'
                 'sys.stdout.write("\\n".join(l if not l.startswith("  ") else re.sub(r"-?[0-9.]+(e-?[0-9]+)?", f, l) '
                 'for l in text.split("\\n")))')
        one = ['--include', 'valid/eval-face-morph.vac@*', '--feature', 'xml']
        for delta, want in (('1e-7', 0), ('1e-3', 1)):
            s = script(self.tmp, 'shift.py', shift % (SLICE, delta))
            status, res, _ = as_json('run_slices.py', one, [s])
            self.assertEqual(status, want, delta)
        declines = script(self.tmp, 'declines.py', 'import sys\nsys.exit(3)')
        status, res, _ = as_json('run_slices.py', one, [declines])
        self.assertEqual(res['summary']['must']['NOT-IMPLEMENTED'], res['summary']['must']['PASS'] +
                         res['summary']['must']['NOT-IMPLEMENTED'])
        self.assertEqual(status, 1)  # nothing passed

    @unittest.skipUnless(CONVERT, 'VAC_CONVERT not set')
    def test_roundtrip(self):
        status, res, err = as_json('run_roundtrip.py', ['--level', 'reference', '--include', 'valid/[a-f]*'], [CONVERT])
        self.assertEqual(status, 0, err)
        self.assertEqual(res['summary']['reference']['PASS'], len(res['files']))
        self.assertEqual(results_errors(res), [])
        # A converter whose binary path drops the layer names is caught.
        lossy = script(self.tmp, 'lossy.py', 'import re, subprocess, sys\nsrc, dst = sys.argv[1:]\n'
                       'subprocess.run([%r, src, dst], check=True)\n'
                       'if src.endswith(".vacb"):\n    t = open(dst).read()\n'
                       '    open(dst, "w").write(re.sub(r\' name="[^"]*"\', "", t))' % CONVERT)
        status, res, _ = as_json('run_roundtrip.py', ['--include', 'valid/layers.vac'], [lossy])
        self.assertEqual(status, 1)
        self.assertIn('differs', res['files'][0]['levels']['must']['problems'][0])


if __name__ == '__main__':
    unittest.main(verbosity=2)

# SPDX-License-Identifier: MIT
"""The conformance manifest run from Python: every file gives its expected codes (must and
should levels) and libvac's reference report (conformance/README.md)."""
import json
import os
import subprocess

import pytest

import vac

HERE = os.path.dirname(os.path.abspath(__file__))
MANIFEST = os.path.join(HERE, "..", "..", "conformance", "manifest.json")
ENTRIES = json.load(open(MANIFEST, encoding="utf-8"))["files"] if os.path.exists(MANIFEST) else []
BAD = (vac.Severity.FATAL, vac.Severity.ERROR)


def issues_of(diagnostics):
    """The parts of each issue the reference level compares (run_conformance.py's essence)."""
    return [{"code": d.code, "severity": str(d.severity), "cells": list(d.cells), "time": d.time,
             "count": d.count, "line": d.line} for d in diagnostics]


def golden_issues(conformance, entry):
    ref = entry["expect"]["reference"]
    if not ref:
        return None
    report = json.load(open(os.path.join(conformance, ref["golden"]), encoding="utf-8"))
    (f,) = report["files"]
    issues = [{"code": i["code"], "severity": i["severity"], "cells": i.get("cells", []), "time": i.get("time"),
               "count": i["count"], "line": i.get("location", {}).get("line")} for i in f["issues"]]
    return f["readable"], f["valid"], issues


@pytest.mark.parametrize("entry", ENTRIES, ids=[e["file"] for e in ENTRIES])
def test_manifest_entry(conformance, entry):
    path = os.path.join(conformance, entry["file"])
    must, should = entry["expect"]["must"], entry["expect"]["should"]
    try:
        doc = vac.read(path, limits=entry.get("limits"))
    except vac.ReadError as e:
        readable, valid, diagnostics = False, False, e.diagnostics
        assert e.status != "ok"
        if entry.get("absent"):
            assert isinstance(e, OSError)
        assert any(d.severity == vac.Severity.FATAL for d in diagnostics)
    else:
        report = vac.validate(doc, max_issues=100)  # vac-validate's default, as in the golden reports
        readable, valid, diagnostics = True, report.valid, list(report)
        assert len(report) == len(diagnostics)
        assert report.codes == {d.code for d in diagnostics}

    # must: the verdict, one of the codes at error or fatal, blaming the cell.
    assert valid == must["valid"]
    if not must["valid"]:
        blamed = [d for d in diagnostics if d.severity in BAD and d.code in must["codes"]]
        assert blamed, f"none of {must['codes']} reported: {diagnostics}"
        if must["cell"] is not None:
            assert any(d.cells and d.cells[0] == must["cell"] for d in blamed)
    # should: the exact set of codes, optional ones left out.
    got = {d.code for d in diagnostics} - set(should["optional"])
    assert any(got == set(s) for s in should["codeSets"]), f"{sorted(got)} not in {should['codeSets']}"
    # reference: libvac's report.
    golden = golden_issues(conformance, entry)
    if golden is not None:
        assert (readable, valid, issues_of(diagnostics)) == golden


@pytest.mark.parametrize("name", ["invalid/DUPLICATE_ID/twice.vac", "valid/figure6.vac",
                                  "invalid/VEC_REPEATED_ELEMENT/two-objects.vec"])
def test_report_json_is_the_tools(conformance, tools, name):
    """Report.json() is vac-validate --format json, word for word."""
    doc = vac.read(os.path.join(conformance, name))
    got = vac.validate(doc, max_issues=100).json(file=name)
    run = subprocess.run([os.path.join(tools, "vac-validate"), "--format", "json", name], cwd=conformance,
                         capture_output=True, text=True, check=False)
    assert run.returncode in (0, 1)
    assert got == run.stdout

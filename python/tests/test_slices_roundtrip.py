# SPDX-License-Identifier: MIT
"""Slices equal to the golden ones and to vac-slice's output; round trips through every
encoding; the canonical XML."""
import json
import os
import subprocess

import pytest

import vac

HERE = os.path.dirname(os.path.abspath(__file__))
CONFORMANCE = os.path.join(HERE, "..", "..", "conformance")


def _load(name):
    path = os.path.join(CONFORMANCE, name)
    return json.load(open(path, encoding="utf-8")) if os.path.exists(path) else {}


SLICES = _load("slices/manifest.json").get("slices", [])
ROUNDTRIPS = _load("manifest.json").get("roundtrip", [])


@pytest.mark.parametrize("entry", SLICES, ids=[f"{e['file']}@{e['time']}" for e in SLICES])
def test_slice_is_the_golden_one(conformance, entry):
    t = float(entry["time"])
    s = vac.read(os.path.join(conformance, entry["file"])).slice(t)
    assert isinstance(s, vac.Slice) and isinstance(s, vac.Document)
    assert s.time == t and s.complete and s.skipped == []
    golden = open(os.path.join(conformance, entry["golden"]), encoding="utf-8").read()
    assert s.text() == golden
    if entry.get("binary"):
        assert vac.read(os.path.join(conformance, entry["binary"])).slice(t).text() == golden


# One slice per file (the first golden time) against the tool, in each of its output forms.
TOOL_SLICES = list({e["file"]: e for e in reversed(SLICES)}.values())


@pytest.mark.parametrize("entry", TOOL_SLICES, ids=[e["file"] for e in TOOL_SLICES])
def test_slice_is_vac_slices(conformance, tools, tmp_path, entry):
    path = os.path.join(conformance, entry["file"])
    doc = vac.read(path)
    s = doc.slice(float(entry["time"]))
    forms = {".txt": s.text(), ".json": s.json(), ".svg": s.svg(), ".vac": vac.to_bytes(s).decode()}
    for suffix, ours in forms.items():
        out = tmp_path / ("slice" + suffix)
        subprocess.run([os.path.join(tools, "vac-slice"), path, "--time", entry["time"], "-o", str(out)],
                       check=True, capture_output=True)
        assert out.read_text(encoding="utf-8") == ours, suffix
    assert doc.svg(float(entry["time"])) == forms[".svg"]


@pytest.mark.parametrize("entry", ROUNDTRIPS, ids=[e["file"] for e in ROUNDTRIPS])
def test_round_trip(conformance, tmp_path, entry):
    doc = vac.read(os.path.join(conformance, entry["file"]))
    if entry.get("canonical"):
        canonical = open(os.path.join(conformance, entry["canonical"]), "rb").read()
        assert vac.to_bytes(doc) == canonical
    if entry.get("binary"):
        assert vac.read(os.path.join(conformance, entry["binary"])) == doc
    for encoding, name in (("xml", "a.vac"), ("binary", "a.vacb")):
        assert vac.read(vac.to_bytes(doc, encoding)) == doc
        lost = vac.write(doc, tmp_path / name)  # encoding from the suffix
        assert lost == []
        back = vac.read(tmp_path / name)
        assert back == doc and back.format == encoding
    z = vac.to_bytes(doc, "binary", compress=True, level=9)
    assert vac.read(z) == doc

# SPDX-License-Identifier: MIT
"""The examples of examples/python, run as a user runs them."""
import csv
import os
import subprocess
import sys

import vac


def run(examples, name, *args):
    env = dict(os.environ)
    return subprocess.run([sys.executable, os.path.join(examples, name), *map(str, args)], capture_output=True,
                          text=True, env=env, check=False)


def test_validate_folder_to_csv(examples, conformance, tmp_path):
    out = tmp_path / "report.csv"
    r = run(examples, "validate_folder.py", os.path.join(conformance, "invalid", "DUPLICATE_ID"), "-o", out)
    assert r.returncode == 1, r.stderr
    rows = list(csv.DictReader(open(out, encoding="utf-8")))
    assert rows and all(row["code"] == "DUPLICATE_ID" and row["valid"] == "False" for row in rows)
    assert rows[0]["line"] and rows[0]["clause"]
    r = run(examples, "validate_folder.py", os.path.join(conformance, "valid"), "-o", out)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(out, encoding="utf-8")))
    assert len({row["file"] for row in rows}) == len([n for n in os.listdir(os.path.join(conformance, "valid"))
                                                      if n.endswith(".vac")])
    r = run(examples, "validate_folder.py", os.path.join(conformance, "invalid", "NOT_VAC"))
    assert r.returncode == 2 and "NOT_VAC" in r.stdout


def test_export_frames_to_svg(examples, conformance, tools, tmp_path):
    anim = os.path.join(conformance, "valid", "figure6.vac")
    r = run(examples, "export_frames.py", anim, tmp_path / "frames")
    assert r.returncode == 0, r.stderr
    frames = sorted(os.listdir(tmp_path / "frames"))
    times = vac.read(anim).playback_times()
    assert len(frames) == len(times) > 1
    # Each frame is what vac-slice draws.
    t = round(times[len(times) // 2])
    subprocess.run([os.path.join(tools, "vac-slice"), anim, "--time", str(t), "-o", tmp_path / "tool.svg"],
                   check=True)
    assert (tmp_path / "frames" / f"frame_{t:04d}.svg").read_text() == (tmp_path / "tool.svg").read_text()


def test_keyframed_polylines(examples, tmp_path):
    out = tmp_path / "polylines.vac"
    r = run(examples, "keyframed_polylines.py", out, "--keys", 3)
    assert r.returncode == 0, r.stderr
    doc = vac.read(out)
    assert vac.validate(doc).valid
    assert doc.layers[0].name == "polylines" and doc.key_times == [0.0, 12.0, 24.0]
    assert any(c.type == "inbetween-face" for c in doc.layers[0])
    assert len(doc.frame(6.0)) >= 3

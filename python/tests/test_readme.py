# SPDX-License-Identifier: MIT
"""The README's Python example runs as written (on a conformance file named anim.vac)."""
import os
import re
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
README = os.path.join(HERE, "..", "..", "README.md")


def test_readme_example_runs(conformance, tmp_path, monkeypatch, capsys):
    text = open(README, encoding="utf-8").read()
    (block,) = re.findall(r"```python\n(.*?)```", text, re.S)
    shutil.copy(os.path.join(conformance, "valid", "inbetween-cells.vac"), tmp_path / "anim.vac")
    monkeypatch.chdir(tmp_path)
    scope = {}
    exec(compile(block, "README.md", "exec"), scope)
    assert scope["report"].valid and len(scope["frame"]) > 0
    assert (tmp_path / "t5.svg").read_text().startswith("<")
    assert (tmp_path / "anim.vacb").exists() and scope["anim"].document.cell_count > 0

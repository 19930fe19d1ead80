"""docs/python.md's tutorial runs as written: the ```python blocks of its section, in
order, in one namespace, from a directory where `docs` is the repository's (so that the
files it writes land there, not in the repository)."""

import os
import pathlib
import re

import humanvib

ROOT = pathlib.Path(__file__).resolve().parents[2]


SECTION = "## Tutorial: a model, its apparent mass, a fit and a population"


def blocks():
    """The tutorial's Python code blocks, in order."""
    text = (ROOT / "docs" / "python.md").read_text()
    start = text.index(SECTION)
    end = text.find("\n## ", start + len(SECTION))
    section = text[start:end if end > 0 else None]
    return re.findall(r"^```python\n(.*?)^```", section, flags=re.S | re.M)


def test_the_tutorial_runs_as_written(tmp_path, monkeypatch, capsys):
    code = blocks()
    assert len(code) == 6
    (tmp_path / "docs").symlink_to(ROOT / "docs")
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "tutorial"}
    for i, block in enumerate(code):
        exec(compile(block, f"docs/python.md, block {i + 1}", "exec"), namespace)
    out = capsys.readouterr().out
    # What it says it prints and writes.
    assert "seated-am: modulus[0] -58.1146 is negative" in out
    assert (tmp_path / "apparent-mass.png").read_bytes().startswith(b"\x89PNG")
    fitted = humanvib.load(tmp_path / "fitted.hvm")
    r = namespace["r"]
    assert r.converged
    assert fitted.parameters == r.model.parameters
    assert os.path.getsize(tmp_path / "apparent-mass.png") > 10_000
    assert namespace["p"]["succeeded"] == 2000

"""The code of docs/python.md's reference of time responses, simulations, ISO 2631-1,
populations and sensitivities runs as written, block after block, and shows what it says."""

import pathlib
import re

import numpy as np

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python.md"
SECTION = "## Time responses, simulations, ISO 2631-1, populations and sensitivities"


def blocks():
    """The section's Python code blocks, in order."""
    text = DOC.read_text()
    start = text.index(SECTION)
    end = text.find("\n## ", start + len(SECTION))
    return re.findall(r"```python\n(.*?)```", text[start:end if end > 0 else None], re.S)


def test_the_reference_s_code_runs_as_written():
    code = blocks()
    assert len(code) == 6
    ns = {}
    for block in code:
        exec(compile(block, str(DOC), "exec"), ns)
    # What the text says of the results.
    assert ns["r"].evaluation.weighting == "Wk" and ns["r"].settle_s == 1.0
    balance = ns["run"].energy_j - ns["run"].work_in_j + ns["run"].dissipated_j
    scale = np.abs(ns["run"].energy_j).max()
    np.testing.assert_allclose(balance, balance[0], rtol=0, atol=1e-6 * scale)
    assert ns["s"].columns == ["k1v", "m1"] and ns["s"].values.shape == (9, 2)
    assert ns["ds"].rows[0]["quantity"] == "modulus" and ns["ds"].normalized
    assert ns["p"]["succeeded"] == 200 and len(ns["f1"]) == 200

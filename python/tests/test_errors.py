"""Errors as Python exceptions with the CLI's messages, a model text's with its place."""

import pytest

import humanvib
from conftest import cli_error

# `kgs` is not a unit: line 3, column 25 (where the unit starts).
BAD = """pub model M {
    coordinates { z }
    bodies { b: point(1 kgs) at (0 m, z); }
}
"""


def test_a_model_text_that_does_not_compile_carries_its_place():
    with pytest.raises(humanvib.ModelError) as e:
        humanvib.parse(BAD, name="bad.hvm")
    assert e.value.file == "bad.hvm"
    assert (e.value.line, e.value.column) == (3, 25)
    assert str(e.value).startswith("bad.hvm:3:25: ")


def test_a_model_file_that_does_not_compile_raises_the_cli_message(tmp_path):
    path = tmp_path / "bad.hvm"
    path.write_text(BAD)
    with pytest.raises(humanvib.ModelError) as e:
        humanvib.load(path)
    assert e.value.file == str(path)
    assert (e.value.line, e.value.column) == (3, 25)
    assert str(e.value) == cli_error("modes", str(path))


def test_a_missing_file_is_a_model_error_without_a_place(tmp_path):
    path = tmp_path / "none.hvm"
    with pytest.raises(humanvib.ModelError) as e:
        humanvib.load(path)
    assert e.value.line is None and e.value.file == str(path)
    assert str(e.value) == cli_error("modes", str(path))


def test_errors_are_exceptions_of_their_own():
    assert issubclass(humanvib.ModelError, Exception)
    assert issubclass(humanvib.DataError, Exception)
    assert not issubclass(humanvib.ModelError, ValueError)

"""`pip install ./python` builds what the tests import: python/pyproject.toml has maturin
as its build backend, and names the module Cargo builds (python/Cargo.toml's [lib]) inside
the package whose Python files are python/humanvib/. (The install itself, a build of
minutes, is not run here; docs/performance.md's Python benchmarks are run on it.)"""

import pathlib

import pytest

import humanvib

tomllib = pytest.importorskip("tomllib")
PYTHON = pathlib.Path(__file__).resolve().parents[1]


def test_pyproject_builds_the_module_the_package_imports():
    project = tomllib.loads((PYTHON / "pyproject.toml").read_text())
    crate = tomllib.loads((PYTHON / "Cargo.toml").read_text())
    assert project["build-system"]["build-backend"] == "maturin"
    maturin = project["tool"]["maturin"]
    package, module = maturin["module-name"].split(".")
    assert module == crate["lib"]["name"] == humanvib._humanvib.__name__.split(".")[-1]
    assert "cdylib" in crate["lib"]["crate-type"]
    source = PYTHON / maturin["python-source"]
    assert maturin["python-packages"] == [package] == [humanvib.__name__]
    for name in ["__init__.py", "__init__.pyi", "py.typed"]:
        assert (source / package / name).is_file(), name
    # One abi3 wheel for the oldest Python the project says it supports.
    assert project["project"]["requires-python"] == ">=3.9"
    assert "abi3-py39" in crate["dependencies"]["pyo3"]["features"]

"""Shared helpers of the Python package's tests: the CLI to compare with, and a one-mass
model written out by hand."""

import json
import os
import subprocess

import pytest

# One mass on a spring and a damper to the seat; its closed forms are in the tests.
BOUNCER = """
/// A 70 kg body on a 35 kN/m spring and a 700 N*s/m damper.
pub model Bouncer {
    parameters { m = 70 kg; k = 35 kN/m; c = 700 N*s/m; }
    gravity 9.81 m/s^2 along -z;
    coordinates { z }
    supports { seat }
    bodies { body: point(m) at (0 m, z); }
    springs { k: body.z - seat.z; }
    dampers { c: body.z - seat.z; }
    outputs { body_z: body.z; }
}
"""


def cli(*args):
    """The command-line program's standard output for `args`; it must succeed."""
    exe = os.environ.get("HUMANVIB_CLI")
    if not exe:
        pytest.skip("HUMANVIB_CLI names no command-line program")
    out = subprocess.run([exe, *args], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    return out.stdout


def cli_error(*args):
    """The command-line program's error message for `args`, which must fail: its standard
    error without the `error: ` in front."""
    exe = os.environ.get("HUMANVIB_CLI")
    if not exe:
        pytest.skip("HUMANVIB_CLI names no command-line program")
    out = subprocess.run([exe, *args], capture_output=True, text=True, check=False)
    assert out.returncode != 0, out.stdout
    assert out.stderr.startswith("error: "), out.stderr
    return out.stderr[len("error: "):].rstrip("\n")


def cli_json(*args):
    """The command-line program's JSON output for `args`."""
    return json.loads(cli(*args))

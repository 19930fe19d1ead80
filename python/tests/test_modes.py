"""Natural modes against SciPy's eigh on the same matrices, and against the CLI's JSON."""

import numpy as np
import pytest
import scipy.linalg

import humanvib
from conftest import BOUNCER, cli_json


@pytest.mark.parametrize("name", ["thesis-9dof", "thesis-11dof", "standing-15seg"])
def test_frequencies_and_shapes_are_those_of_eigh(name):
    m = humanvib.model(name)
    mass, stiffness = m.mass, m.stiffness
    eigenvalues, vectors = scipy.linalg.eigh(stiffness, mass)
    modes = m.modes()
    expected_hz = np.sqrt(eigenvalues) / (2 * np.pi)
    np.testing.assert_allclose(modes.frequencies_hz, expected_hz, rtol=1e-11)
    phi = modes.shapes
    assert phi.shape == (len(m.coordinates), len(m.coordinates))
    # Mass-normalized, and each column an eigenvector: K phi = M phi diag(w^2).
    np.testing.assert_allclose(phi.T @ mass @ phi, np.eye(len(phi)), atol=1e-10)
    w2 = (2 * np.pi * modes.frequencies_hz) ** 2
    residual = stiffness @ phi - mass @ phi * w2
    assert np.max(np.abs(residual)) < 1e-8 * np.max(np.abs(stiffness))
    # The same vectors as eigh's up to sign (the frequencies are distinct).
    for j in range(len(phi)):
        sign = np.sign(phi[:, j] @ mass @ vectors[:, j])
        np.testing.assert_allclose(phi[:, j], sign * vectors[:, j], atol=1e-8)


def test_one_damped_mass_has_its_closed_form_ratio():
    modes = humanvib.parse(BOUNCER).modes()
    omega = np.sqrt(35e3 / 70)
    zeta = 700 / (2 * np.sqrt(35e3 * 70))
    assert modes.damping_ratios[0] == pytest.approx(zeta, rel=1e-12)
    assert modes.damped_frequencies_hz[0] == pytest.approx(
        omega * np.sqrt(1 - zeta**2) / (2 * np.pi), rel=1e-12
    )
    assert modes.decay_rates_per_s[0] == [pytest.approx(zeta * omega, rel=1e-12)]
    assert modes.unit_shapes.tolist() == [[1.0]]


@pytest.mark.parametrize(
    "name", ["thesis-11dof", "seated-pendulum-backrest-damped", "fairley-griffin-1989"]
)
def test_modes_are_the_cli_json_to_the_last_bit(name):
    j = cli_json("modes", name, "--json")
    modes = humanvib.model(name).modes()
    assert modes.frequencies_hz.tolist() == j["frequencies_hz"]
    assert modes.damping_ratios.tolist() == j["damping_ratios"]
    assert modes.damped_frequencies_hz.tolist() == j["damped_frequencies_hz"]
    assert modes.decay_rates_per_s == j["decay_rates_per_s"]
    assert modes.shapes.T.tolist() == j["mass_normalized_shapes"]
    assert modes.unit_shapes.T.tolist() == j["mode_shapes"]
    assert modes.residuals.tolist() == j["residuals"]

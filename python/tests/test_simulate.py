"""Model.simulate: a small-amplitude pendulum and a damped one-mass model against their
closed forms, the energy balance, the CLI's JSON to the last bit, and errors."""

import numpy as np
import pytest

import humanvib
from conftest import BOUNCER, cli_error, cli_json

# A bob of 1 kg on a massless rod of 1 m.
PENDULUM = (
    "pub model Pendulum { parameters { m = 1 kg; l = 1 m; } gravity 9.81 m/s^2 along -z; "
    "coordinates { th: angle } supports { pivot } bodies { bob: point(m); } "
    "joints { j: pin(th) from pivot to bob, centre (0 m, -l); } }"
)


def test_a_small_swing_of_a_pendulum_is_its_closed_form():
    th0 = 0.01
    run = humanvib.parse(PENDULUM).simulate(duration=4.0, initial={"th": th0})
    t, th = run.time_s, run.coordinates["th"]
    assert run.coordinate_units == {"th": "rad"}
    # theta = th0 cos(w t) with the period lengthened by th0^2 / 16 (the first term of
    # the elliptic integral); what is left is of order th0^3.
    w = np.sqrt(9.81 / 1.0) * (1 - th0**2 / 16)
    np.testing.assert_allclose(th, th0 * np.cos(w * t), rtol=0, atol=2e-8)
    np.testing.assert_allclose(run.rates["th"], -th0 * w * np.sin(w * t), rtol=0, atol=1e-7)


def test_a_released_damped_mass_is_its_closed_form():
    m = humanvib.parse(BOUNCER)
    z_eq, x0 = m.equilibrium["z"], 0.002
    run = m.simulate(duration=2.0, initial={"z": z_eq + x0}, output_step=0.01)
    k, c, mass = 35e3, 700.0, 70.0
    wn = np.sqrt(k / mass)
    zeta = c / (2 * np.sqrt(k * mass))
    wd = wn * np.sqrt(1 - zeta**2)
    t = run.time_s
    x = x0 * np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / np.sqrt(1 - zeta**2) * np.sin(wd * t))
    np.testing.assert_allclose(run.coordinates["z"] - z_eq, x, rtol=0, atol=1e-10)
    # Nothing moves the seat; what the energy loses the damper took.
    assert np.all(run.work_in_j == 0)
    balance = run.energy_j + run.dissipated_j
    np.testing.assert_allclose(balance, balance[0], rtol=0, atol=1e-9 * k * x0**2)


def test_simulate_is_the_cli_json_to_the_last_bit(tmp_path):
    path = tmp_path / "bouncer.hvm"
    path.write_text(BOUNCER)
    j = cli_json("simulate", str(path), "--input", "seat", "--sine", "2,3.5,15",
                 "--duration", "1", "--output-step", "0.01", "--initial", "z'=0.1", "--json")
    run = humanvib.load(path).simulate(duration=1.0, input="seat", sine=(2.0, 3.5, 15.0),
                                       output_step=0.01, initial={"z'": 0.1})
    assert run.time_s.tolist() == j["time_s"]
    for key in ["coordinates", "rates", "outputs"]:
        assert {k: v.tolist() for k, v in getattr(run, key).items()} == j[key], key
    for key in ["energy_j", "work_in_j", "dissipated_j", "support_displacement_m",
                "support_acceleration_m_s2"]:
        assert getattr(run, key).tolist() == j[key], key
    for key in ["model", "coordinate_units", "input", "axis", "signal", "duration_s",
                "method", "rtol", "atol", "stats"]:
        assert getattr(run, key) == j[key], key


def test_a_pulse_and_the_trapezoidal_rule_are_the_cli_s():
    name = "seated-lumped-backrest-damped"
    j = cli_json("simulate", name, "--input", "seat", "--pulse", "9.81,0.05", "--duration",
                 "0.5", "--method", "trapezoid", "--rtol", "1e-6", "--json")
    run = humanvib.model(name).simulate(duration=0.5, input="seat", pulse=(9.81, 0.05),
                                        method="trapezoid", rtol=1e-6)
    assert run.signal == j["signal"] and run.method == j["method"]
    assert {k: v.tolist() for k, v in run.outputs.items()} == j["outputs"]


def test_returned_series_are_the_caller_s_own():
    run = humanvib.parse(PENDULUM).simulate(duration=0.1, initial={"th": 0.1})
    run.coordinates["th"][:] = 0.0
    run.energy_j[:] = np.nan
    assert run.coordinates["th"][0] == 0.1
    assert np.all(np.isfinite(run.energy_j))


def test_simulate_refuses_bad_arguments_in_the_cli_words():
    m = humanvib.model("thesis-9dof")
    with pytest.raises(ValueError) as e:
        m.simulate(duration=1.0, initial={"hed": 0.1})
    assert str(e.value) == cli_error("simulate", "thesis-9dof", "--duration", "1",
                                     "--initial", "hed=0.1")
    with pytest.raises(ValueError) as e:
        m.simulate(duration=1.0, rtol=2.0)
    assert str(e.value) == cli_error("simulate", "thesis-9dof", "--duration", "1",
                                     "--rtol", "2")
    with pytest.raises(ValueError) as e:
        m.simulate(duration=1.0, input="seet", sine=(1.0, 4.0))
    assert str(e.value) == cli_error("simulate", "thesis-9dof", "--duration", "1",
                                     "--input", "seet", "--sine", "1,4")
    with pytest.raises(ValueError, match="input"):
        m.simulate(duration=1.0, sine=(1.0, 4.0))
    with pytest.raises(ValueError, match="method"):
        m.simulate(duration=1.0, method="euler")
    with pytest.raises(ValueError, match="pulse"):
        m.simulate(duration=1.0, input="seat", pulse=(1.0, 0.0))
    with pytest.raises(ValueError, match="not finite"):
        m.simulate(duration=1.0, initial={"head_z": float("inf")})

"""Model.sensitivity: exact derivatives against central finite differences of modes() and
frf() through with_parameters, against the CLI's JSON to the last bit, and errors."""

import numpy as np
import pytest

import humanvib
from conftest import BOUNCER, cli_error, cli_json


def central(f, m, name, rel=1e-5):
    """(f(p + h) - f(p - h)) / 2h of `f(model)` in the parameter `name`."""
    p = m.parameters[name]
    h = rel * p
    up, down = m.with_parameters(**{name: p + h}), m.with_parameters(**{name: p - h})
    return (np.asarray(f(up)) - np.asarray(f(down))) / (2 * h)


def test_frequency_derivatives_are_finite_differences_of_the_modes():
    m = humanvib.model("seated-lumped-backrest")
    s = m.sensitivity(of="frequencies")
    assert s.columns == list(m.parameters) and s.of == "frequencies"
    assert [r["mode"] for r in s.rows] == list(range(1, len(m.coordinates) + 1))
    np.testing.assert_array_equal([r["value"] for r in s.rows], m.modes().frequencies_hz)
    for j, name in enumerate(s.columns):
        fd = central(lambda x: x.modes().frequencies_hz, m, name)
        np.testing.assert_allclose(s.values[:, j], fd, rtol=1e-6, atol=1e-9 * np.abs(fd).max(),
                                   err_msg=name)


def test_response_derivatives_are_finite_differences_of_the_frf():
    m = humanvib.parse(BOUNCER)
    at = [1.0, 3.5, 9.0]
    s = m.sensitivity(of="transmissibility", input="seat", output="body_z", at=at)
    assert [r["quantity"] for r in s.rows] == ["modulus", "phase_deg"] * 3
    assert s.frequency_hz.tolist() == at
    frf = lambda x: x.frf(at, input="seat", output="body_z")  # noqa: E731
    for j, name in enumerate(s.columns):
        d = central(frf, m, name)
        h = frf(m)
        d_modulus = (np.conj(h) * d).real / np.abs(h)
        d_phase = np.degrees((d / h).imag)
        np.testing.assert_allclose(s.values[0::2, j], d_modulus, rtol=1e-6, err_msg=name)
        np.testing.assert_allclose(s.values[1::2, j], d_phase, rtol=1e-6, err_msg=name)


def test_normalized_is_p_over_y_times_the_derivative():
    m = humanvib.model("fairley-griffin-1989")
    kw = dict(of="apparent-mass", input="seat", at=[2.0, 6.0])
    plain, norm = m.sensitivity(**kw), m.sensitivity(normalized=True, **kw)
    p = np.array(plain.param_values)
    y = np.array([r["value"] for r in plain.rows])
    is_phase = np.array([r["quantity"] == "phase_deg" for r in plain.rows])
    expected = plain.values * p[None, :] / np.where(is_phase, 1.0, y)[:, None]
    np.testing.assert_allclose(norm.values, expected, rtol=1e-14)
    assert norm.normalized and not plain.normalized


@pytest.mark.parametrize("args,kw", [
    (["--of", "frequencies", "--params", "k1v,m1"], dict(of="frequencies", params=["k1v", "m1"])),
    (["--of", "transmissibility", "--input", "seat", "--output", "head_z", "--at", "2.5,7.1",
      "--normalized"],
     dict(of="transmissibility", input="seat", output="head_z", at=[2.5, 7.1],
          normalized=True)),
])
def test_sensitivity_is_the_cli_json_to_the_last_bit(args, kw):
    j = cli_json("sensitivity", "thesis-9dof", *args, "--json")
    s = humanvib.model("thesis-9dof").sensitivity(**kw)
    assert s.values.tolist() == j["values"]
    assert s.rows == j["rows"]
    for key in ["model", "of", "params", "param_values", "param_units", "normalized"]:
        assert getattr(s, key) == j[key], key


def test_the_table_is_the_caller_s_own():
    s = humanvib.parse(BOUNCER).sensitivity(of="frequencies")
    s.values[:] = np.nan
    s.rows[0]["value"] = -1.0
    assert np.all(np.isfinite(s.values)) and s.rows[0]["value"] > 0


def test_sensitivity_refuses_bad_arguments_in_the_cli_words():
    m = humanvib.model("thesis-9dof")
    with pytest.raises(ValueError) as e:
        m.sensitivity(of="frequencies", params=["k1vv"])
    assert str(e.value) == cli_error("sensitivity", "thesis-9dof", "--of", "frequencies",
                                     "--params", "k1vv")
    with pytest.raises(ValueError) as e:
        m.sensitivity(of="frequencies", params=["m1", "m1"])
    assert str(e.value) == cli_error("sensitivity", "thesis-9dof", "--of", "frequencies",
                                     "--params", "m1,m1")
    with pytest.raises(ValueError) as e:
        m.sensitivity(of="apparent-mass", input="seet", at=[1.0])
    assert str(e.value) == cli_error("sensitivity", "thesis-9dof", "--of", "apparent-mass",
                                     "--input", "seet", "--at", "1")
    with pytest.raises(ValueError, match="input is required"):
        m.sensitivity(of="apparent-mass", at=[1.0])
    with pytest.raises(ValueError, match="at="):
        m.sensitivity(of="apparent-mass", input="seat")
    with pytest.raises(ValueError, match="positive"):
        m.sensitivity(of="apparent-mass", input="seat", at=[0.0])
    with pytest.raises(ValueError, match="output is required"):
        m.sensitivity(of="transmissibility", input="seat", at=[1.0])
    with pytest.raises(ValueError, match="of:"):
        m.sensitivity(of="modes")

"""Frequency responses against numpy.linalg.solve of K - w^2 M + i w C with the support
motion's right-hand side, and against the CLI's JSON; the state-space form against the
CLI's."""

import ctypes
import ctypes.util

import numpy as np
import pytest

import humanvib
from conftest import BOUNCER, cli_error, cli_json


def by_solve(m, f_hz, support, output=None, c=None, cu=None, cuu=None):
    """The response to a unit acceleration of `support` along z by hand: the linearized
    equations M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u) (docs/language.md) at
    u = e U, U = -1/w^2, and the supports' force on the body
    e^T (Mu^T q'' + Muu u'' + Cu^T q' + Cuu u' + Ku^T q + Kuu u); the transmissibility of
    `output` when given, else the apparent mass."""
    mass, k = m.mass, m.stiffness
    c = m.damping if c is None else c
    cu = m.support_damping if cu is None else cu
    cuu = m.support_damping_uu if cuu is None else cuu
    e = np.zeros(len(m.support_variables))
    e[m.support_variables.index(f"{support}.z")] = 1.0
    values = []
    for f in f_hz:
        w = 2 * np.pi * f
        u = -e / w**2
        z = k - w**2 * mass + 1j * w * c
        rhs = -(-(w**2) * m.support_mass + 1j * w * cu + m.support_stiffness) @ u
        q = np.linalg.solve(z, rhs)
        if output is not None:
            i = m.outputs.index(output)
            y = m.output_coordinates[i] @ q + m.output_supports[i] @ u
            values.append(-(w**2) * y)
        else:
            force = (-(w**2) * m.support_mass + 1j * w * cu + m.support_stiffness).T @ q + (
                -(w**2) * m.support_mass_uu + 1j * w * cuu + m.support_stiffness_uu
            ) @ u
            values.append(e @ force)
    return np.array(values)


F_HZ = np.array([0.5, 1.3, 2.7, 4.9, 8.1, 13.0, 22.0, 37.0])


@pytest.mark.parametrize("name", ["fairley-griffin-1989", "seated-pendulum-backrest-damped"])
def test_apparent_mass_is_the_solve_of_the_equations(name):
    m = humanvib.model(name)
    h = m.frf(F_HZ, input="seat", quantity="apparent-mass")
    assert h.dtype == np.complex128 and h.shape == F_HZ.shape
    np.testing.assert_allclose(h, by_solve(m, F_HZ, "seat"), rtol=1e-10)


def test_transmissibility_is_the_solve_of_the_equations():
    m = humanvib.model("seated-lumped-backrest-damped")
    h = m.frf(F_HZ, input="seat", output="head_z")
    np.testing.assert_allclose(h, by_solve(m, F_HZ, "seat", output="head_z"), rtol=1e-10)


def test_rayleigh_damping_is_a_damper_beside_every_spring_and_alpha_m_on_relative_motion():
    m = humanvib.model("thesis-9dof")
    alpha, beta = 0.8, 2e-3
    h = m.frf(F_HZ, input="seat", output="head_z", damping=f"rayleigh:{alpha},{beta}")
    # docs/language.md: C = alpha M + beta K; alpha M acts on the motion relative to
    # q_s = S u, S = -K^-1 Ku (Cu = -alpha M S, Cuu = alpha S^T M S); beta K is a damper
    # beside every spring (Cu = beta Ku, Cuu = beta Kuu).
    mass, k, ku = m.mass, m.stiffness, m.support_stiffness
    s = -np.linalg.solve(k, ku)
    c = alpha * mass + beta * k
    cu = -alpha * mass @ s + beta * ku
    cuu = alpha * s.T @ mass @ s + beta * m.support_stiffness_uu
    expected = by_solve(m, F_HZ, "seat", output="head_z", c=c, cu=cu, cuu=cuu)
    np.testing.assert_allclose(h, expected, rtol=1e-9)


def test_one_mass_apparent_mass_has_its_closed_form():
    m = humanvib.parse(BOUNCER)
    w = 2 * np.pi * F_HZ
    k, c, mass = 35e3, 700.0, 70.0
    expected = mass * (k + 1j * w * c) / (k - w**2 * mass + 1j * w * c)
    h = m.frf(F_HZ, input="seat", quantity="apparent-mass")
    np.testing.assert_allclose(h, expected, rtol=1e-12)
    z = m.frf(F_HZ, input="seat", quantity="impedance")
    np.testing.assert_allclose(z, expected * 1j * w, rtol=1e-12)


# The C library's hypot, which the CLI's modulus |H| is (Rust's f64::hypot calls it);
# NumPy's abs may round the last bit otherwise.
_LIBM = ctypes.CDLL(ctypes.util.find_library("m"))
_LIBM.hypot.restype = ctypes.c_double
_LIBM.hypot.argtypes = [ctypes.c_double, ctypes.c_double]
_LIBM.atan2.restype = ctypes.c_double
_LIBM.atan2.argtypes = [ctypes.c_double, ctypes.c_double]


def magnitude(h):
    """|H| as the CLI computes it."""
    return [_LIBM.hypot(z.real, z.imag) for z in h]


def phase_deg(h):
    """The phase in degrees as the CLI computes it: arg in (-180, 180]."""
    d = np.array([_LIBM.atan2(z.imag, z.real) for z in h]) * (180.0 / np.pi)
    return np.where(d <= -180.0, d + 360.0, np.where(d > 180.0, d - 360.0, d))


@pytest.mark.parametrize(
    "name,args,kw",
    [
        ("fairley-griffin-1989", ["--quantity", "apparent-mass"], {"quantity": "apparent-mass"}),
        ("thesis-9dof", ["--output", "head_z", "--damping", "modal:0.2"],
         {"output": "head_z", "damping": "modal:0.2"}),
        ("seated-pendulum-backrest-damped", ["--quantity", "impedance"],
         {"quantity": "impedance"}),
    ],
)
def test_frf_is_the_cli_json_to_the_last_bit(name, args, kw):
    at = [0.7, 1.9, 4.3, 9.6, 17.1, 33.3]
    j = cli_json("frf", name, "--input", "seat", "--at", ",".join(map(repr, at)), "--json", *args)
    h = humanvib.model(name).frf(at, input="seat", **kw)
    assert j["frequency_hz"] == at
    assert magnitude(h) == j["magnitude"]
    assert phase_deg(h).tolist() == j["phase_deg"]


def test_frf_refuses_bad_arguments_in_the_cli_words():
    m = humanvib.model("thesis-9dof")
    with pytest.raises(ValueError) as e:
        m.frf([1.0], input="seet", quantity="apparent-mass")
    assert str(e.value) == cli_error(
        "frf", "thesis-9dof", "--input", "seet", "--quantity", "apparent-mass"
    )
    with pytest.raises(ValueError) as e:
        m.frf([1.0], input="seat", output="hed_z")
    assert str(e.value) == cli_error("frf", "thesis-9dof", "--input", "seat", "--output", "hed_z")
    with pytest.raises(ValueError, match="output is required"):
        m.frf([1.0], input="seat")
    with pytest.raises(ValueError, match="invalid frequency grid"):
        m.frf([1.0, float("nan")], input="seat", quantity="apparent-mass")
    with pytest.raises(ValueError, match="damping"):
        m.frf([1.0], input="seat", quantity="apparent-mass", damping="modal:x")
    with pytest.raises(ValueError, match="quantity"):
        m.frf([1.0], input="seat", quantity="mass")


def test_state_space_is_the_cli_json_to_the_last_bit():
    name = "seated-lumped-backrest-damped"
    j = cli_json("matrices", name, "--state-space", "--input", "seat", "--format", "json")
    ss = humanvib.model(name).state_space(input="seat")
    for key in ["a", "b", "c", "d"]:
        assert getattr(ss, key).tolist() == j[key], key
    assert ss.states == j["states"]
    assert ss.inputs == j["inputs"]
    assert ss.outputs == j["outputs"]


def test_state_space_transfer_is_the_frf():
    m = humanvib.parse(BOUNCER)
    ss = m.state_space(input="seat", output=["body_z"])
    f = 3.0
    s = 2j * np.pi * f
    a, b, c, d = ss.a, ss.b, ss.c, ss.d
    g = c @ np.linalg.solve(s * np.eye(len(a)) - a, b) + d
    h = m.frf([f], input="seat", output="body_z")
    assert g[0, 0] == pytest.approx(h[0], rel=1e-12)

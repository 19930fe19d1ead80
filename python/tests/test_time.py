"""Model.time: the steady state against the frequency response, the integration against
the CLI's JSON to the last bit, the evaluation against humanvib.evaluate, and errors."""

import numpy as np
import pytest

import humanvib
from conftest import BOUNCER, cli_error, cli_json


def test_steady_state_is_the_frf_amplitude_and_phase():
    m = humanvib.parse(BOUNCER)
    f, amp, dt = 2.0, 1.5, 1e-3
    r = m.time(input="seat", output="body_z", sine=(f, amp), duration=6.0, settle=3.0, dt=dt)
    t = r.time_s
    np.testing.assert_allclose(r.input_m_s2, amp * np.sin(2 * np.pi * f * t), atol=1e-12)
    # The transient decays as exp(-zeta w t) = exp(-5 t): 3e-7 of it is left at 3 s.
    h = m.frf([f], input="seat", output="body_z")[0]
    settled = t >= 3.0
    expected = amp * abs(h) * np.sin(2 * np.pi * f * t[settled] + np.angle(h))
    # Newmark's period error is (w dt)^2 / 12 = 1.3e-5 of a radian per radian here.
    w = 2 * np.pi * f
    tol = amp * abs(h) * (w * dt) ** 2 / 12 * w * 6.0 + 1e-6
    np.testing.assert_allclose(r.acceleration_m_s2[settled], expected, rtol=0, atol=tol)
    assert r.rms["acceleration_m_s2"] == pytest.approx(amp * abs(h) / np.sqrt(2), rel=1e-4)
    assert r.rms["input_m_s2"] == pytest.approx(amp / np.sqrt(2), rel=1e-12)


def test_time_is_the_cli_json_to_the_last_bit():
    name = "fairley-griffin-1989"
    j = cli_json("time", name, "--input", "seat", "--output", "upper_body_z", "--sine", "4.5,0.7,30",
                 "--duration", "3", "--settle", "1", "--damping", "modal:0.1",
                 "--weighting", "Wk", "--json")
    r = humanvib.model(name).time(input="seat", output="upper_body_z", sine=(4.5, 0.7, 30.0),
                                  duration=3.0, settle=1.0, damping="modal:0.1",
                                  weighting="Wk")
    for key in ["time_s", "input_m_s2", "displacement_m", "acceleration_m_s2"]:
        assert getattr(r, key).tolist() == j[key], key
    for key in ["model", "input", "axis", "output", "damping", "signal", "duration_s",
                "time_step_s", "settle_s", "rms"]:
        assert getattr(r, key) == j[key], key
    e = r.evaluation
    for key, value in j["evaluation"].items():
        assert getattr(e, key) == value, key
    # The same numbers from the history: evaluate() of the output from settle_s on.
    again = humanvib.evaluate(r.acceleration_m_s2[r.time_s >= r.settle_s], r.time_step_s, "Wk")
    assert again.a_w_m_s2 == e.a_w_m_s2 and again.vdv_m_s175 == e.vdv_m_s175


def test_a_record_file_and_its_arrays_give_the_cli_s_response(tmp_path):
    t = np.linspace(0.0, 2.0, 401)
    a = 0.5 * np.sin(2 * np.pi * 3.0 * t) * np.exp(-t)
    path = tmp_path / "seat.csv"
    path.write_text("time_s,accel_m_s2\n" + "".join(f"{x!r},{y!r}\n" for x, y in zip(t.tolist(), a.tolist())))
    j = cli_json("time", "thesis-9dof", "--input", "seat", "--output", "head_z",
                 "--record", str(path), "--duration", "2", "--json")
    m = humanvib.model("thesis-9dof")
    from_file = m.time(input="seat", output="head_z", record=path, duration=2.0)
    assert from_file.signal == j["signal"]
    assert from_file.acceleration_m_s2.tolist() == j["acceleration_m_s2"]
    from_arrays = m.time(input="seat", output="head_z", record=(t, a), duration=2.0)
    assert from_arrays.signal == {"kind": "record", "path": None, "samples": 401}
    assert from_arrays.acceleration_m_s2.tolist() == j["acceleration_m_s2"]


def test_a_sine_as_a_dict_of_the_json_s_keys_is_the_tuple():
    m = humanvib.parse(BOUNCER)
    kw = dict(input="seat", output="body_z", duration=0.5)
    by_tuple = m.time(sine=(3.0, 0.5, 45.0), **kw)
    by_dict = m.time(sine={"frequency_hz": 3.0, "amplitude_m_s2": 0.5, "phase_deg": 45.0}, **kw)
    assert by_dict.signal == by_tuple.signal == {"kind": "sine", "frequency_hz": 3.0,
                                                 "amplitude_m_s2": 0.5, "phase_deg": 45.0}
    assert by_dict.acceleration_m_s2.tolist() == by_tuple.acceleration_m_s2.tolist()
    with pytest.raises(ValueError, match="unknown key `frequency`"):
        m.time(sine={"frequency": 3.0, "amplitude_m_s2": 0.5}, **kw)
    with pytest.raises(ValueError, match="`amplitude_m_s2` is missing"):
        m.time(sine={"frequency_hz": 3.0}, **kw)


def test_returned_arrays_are_the_caller_s_own():
    r = humanvib.parse(BOUNCER).time(input="seat", output="body_z", sine=(3.0, 1.0),
                                     duration=1.0)
    first = r.acceleration_m_s2
    first[:] = np.nan
    r.rms["input_m_s2"] = -1.0
    assert np.all(np.isfinite(r.acceleration_m_s2))
    assert r.rms["input_m_s2"] > 0


def test_time_refuses_bad_arguments_in_the_cli_words(tmp_path):
    m = humanvib.model("thesis-9dof")
    with pytest.raises(ValueError) as e:
        m.time(input="seet", output="head_z", sine=(4.0, 1.0), duration=1.0)
    assert str(e.value) == cli_error("time", "thesis-9dof", "--input", "seet", "--output",
                                     "head_z", "--sine", "4,1", "--duration", "1")
    with pytest.raises(ValueError) as e:
        m.time(input="seat", output="head_z", sine=(4.0, 1.0), duration=1.0, dt=0.5)
    assert str(e.value) == cli_error("time", "thesis-9dof", "--input", "seat", "--output",
                                     "head_z", "--sine", "4,1", "--duration", "1", "--dt", "0.5")
    with pytest.raises(ValueError, match="give the support acceleration"):
        m.time(input="seat", output="head_z", duration=1.0)
    with pytest.raises(ValueError, match="not finite"):
        m.time(input="seat", output="head_z", sine=(4.0, 1.0), duration=float("nan"))
    with pytest.raises(ValueError, match="sine"):
        m.time(input="seat", output="head_z", sine=(4.0,), duration=1.0)
    with pytest.raises(ValueError, match="weighting"):
        m.time(input="seat", output="head_z", sine=(4.0, 1.0), duration=1.0, weighting="Wq")
    with pytest.raises(ValueError, match="record"):
        m.time(input="seat", output="head_z", record=([0.0, 1.0], [0.0]), duration=1.0)
    missing = tmp_path / "none.csv"
    with pytest.raises(humanvib.DataError) as e:
        m.time(input="seat", output="head_z", record=missing, duration=1.0)
    assert str(e.value) == cli_error("time", "thesis-9dof", "--input", "seat", "--output",
                                     "head_z", "--record", str(missing), "--duration", "1")

"""ISO 2631-1 from Python: the weightings against the standard's Table 3 and against their
definition (the stages of ISO 8041-1 Table 3, evaluated here with NumPy), the evaluation
against closed forms for sines, and both against the CLI's JSON."""

import numpy as np
import pytest

import humanvib
from conftest import cli_error, cli_json
from test_responses import magnitude, phase_deg

# ISO 2631-1:1997 Table 3, factors x 1000 at nominal third-octave frequencies (a sample).
TABLE = {
    "Wk": {0.5: 418, 1.0: 482, 2.0: 531, 4.0: 967, 5.0: 1039, 6.3: 1054, 8.0: 1036,
           16.0: 768, 31.5: 405, 63.0: 186},
    "Wd": {0.5: 853, 1.0: 1011, 2.0: 890, 4.0: 512, 8.0: 253, 16.0: 125, 31.5: 63.2},
    "Wf": {0.125: 895, 0.2: 992, 0.4: 384, 1.0: 23.5},
}

# The definition's corners (Hz), Q values and gain; None is an infinite corner.
CORNERS = {
    #      f1    f2    f3    f4    Q4    f5      Q5    f6    Q6    K
    "Wk": (0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1),
    "Wd": (0.4, 100, 2.0, 2.0, 0.63, None, None, None, None, 1),
    "Wc": (0.4, 100, 8.0, 8.0, 0.63, None, None, None, None, 1),
    "We": (0.4, 100, 1.0, 1.0, 0.63, None, None, None, None, 1),
    "Wj": (0.4, 100, None, None, None, 3.75, 0.91, 5.32, 0.91, 1),
    "Wf": (0.08, 0.63, None, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80, 1),
}


def by_definition(name, f_hz):
    """H = Hh Hl Ht Hs of the standard, with s = j 2 pi f; a term of an infinite corner is 0."""
    f1, f2, f3, f4, q4, f5, q5, f6, q6, k = CORNERS[name]
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    w = {n: 2 * np.pi * v for n, v in dict(f1=f1, f2=f2, f3=f3, f4=f4, f5=f5, f6=f6).items()
         if v is not None}
    q1 = q2 = 1 / np.sqrt(2)
    hh = 1 / (1 + w["f1"] / (q1 * s) + (w["f1"] / s) ** 2)
    hl = 1 / (1 + s / (q2 * w["f2"]) + (s / w["f2"]) ** 2)
    ht = 1.0
    if "f4" in w:
        num = 1 + s / w["f3"] if "f3" in w else 1.0
        ht = k * num / (1 + s / (q4 * w["f4"]) + (s / w["f4"]) ** 2)
    hs = 1.0
    if "f5" in w:
        hs = (w["f5"] / w["f6"]) ** 2 * (1 + s / (q5 * w["f5"]) + (s / w["f5"]) ** 2) / (
            1 + s / (q6 * w["f6"]) + (s / w["f6"]) ** 2)
    return hh * hl * ht * hs


@pytest.mark.parametrize("name", sorted(TABLE))
def test_weighting_factors_are_the_standard_s_table(name):
    f = sorted(TABLE[name])
    printed = np.array([TABLE[name][x] for x in f]) / 1000
    # Three significant digits: half a unit of the last one, and 0.05 % for the
    # computation the table was printed from.
    unit = 10.0 ** (np.floor(np.log10(printed)) - 2)
    got = np.abs(humanvib.weighting(name, f))
    assert np.all(np.abs(got - printed) <= 0.55 * unit + 5e-4 * printed), got


@pytest.mark.parametrize("name", sorted(CORNERS))
def test_weightings_are_their_definition(name):
    f = np.geomspace(0.05, 200, 41)
    np.testing.assert_allclose(humanvib.weighting(name, f), by_definition(name, f), rtol=1e-12)


def test_weighting_is_the_cli_json_to_the_last_bit():
    at = [0.0, 0.3, 1.0, 4.7, 12.5, 80.0]
    j = cli_json("weighting", "Wc", "--at", ",".join(map(repr, at)), "--json")
    h = humanvib.weighting("wc", at)
    assert j["weighting"] == "Wc" and j["frequency_hz"] == at
    assert magnitude(h) == j["magnitude"]
    assert phase_deg(h).tolist() == j["phase_deg"]


def test_weighting_refuses_bad_arguments_in_the_cli_words():
    with pytest.raises(ValueError, match="expected one of Wk, Wd, Wc, We, Wj, Wf"):
        humanvib.weighting("Wz", [1.0])
    with pytest.raises(ValueError) as e:
        humanvib.weighting("Wk", [1.0, -2.0])
    assert str(e.value) in cli_error("weighting", "Wk", "--at", "1,-2")
    with pytest.raises(ValueError):
        humanvib.weighting("Wk", [float("nan")])


def sine(amplitude, f_hz, seconds, dt):
    t = np.arange(round(seconds / dt) + 1) * dt
    return amplitude * np.sin(2 * np.pi * f_hz * t)


def test_evaluation_of_a_sine_has_its_closed_forms():
    dt, seconds, f, b = 1e-3, 100.0, 6.3, 0.8
    e = humanvib.evaluate(sine(b, f, seconds, dt), dt, "Wk")
    # Once the filter has started up, the weighted signal is a sine of amplitude
    # a = |W(f)| b: a_w = a / sqrt(2) over whole periods and VDV = a (3 T / 8)^(1/4); the
    # digital filter is within 1 %, its start-up (some 0.6 s) 0.3 % of 100 s. MTVV and the
    # peak see the start-up's overshoot (the sine switched on at t = 0): above the steady
    # values, by 1.6 % and 3.6 % here.
    a = abs(humanvib.weighting("Wk", [f])[0]) * b
    assert e.weighting == "Wk" and e.duration_s == pytest.approx(seconds, rel=1e-12)
    assert e.a_w_m_s2 == pytest.approx(a / np.sqrt(2), rel=0.01)
    assert e.vdv_m_s175 == pytest.approx(a * (3 * seconds / 8) ** 0.25, rel=0.01)
    assert a / np.sqrt(2) * 0.99 < e.mtvv_m_s2 < a / np.sqrt(2) * 1.03
    assert a * 0.99 < e.peak_m_s2 < a * 1.05
    assert e.crest_factor == e.peak_m_s2 / e.a_w_m_s2
    # a_w = 0.6 m/s^2: a little uncomfortable and fairly uncomfortable (Annex C overlaps).
    assert e.comfort_reactions == ["a little uncomfortable", "fairly uncomfortable"]


def test_comfort_reactions_are_annex_c():
    assert humanvib.comfort_reactions(0.1) == ["not uncomfortable"]
    assert humanvib.comfort_reactions(0.9) == ["fairly uncomfortable", "uncomfortable"]
    assert humanvib.comfort_reactions(3.0) == ["extremely uncomfortable"]
    with pytest.raises(ValueError):
        humanvib.comfort_reactions(float("nan"))


def test_evaluate_refuses_what_it_cannot_evaluate():
    with pytest.raises(ValueError, match="must be finite"):
        humanvib.evaluate([0.0, float("nan"), 0.0], 1e-3)
    with pytest.raises(ValueError):
        humanvib.evaluate([0.0, 1.0], -1e-3)
    with pytest.raises(ValueError):
        humanvib.evaluate([1.0], 1e-3)
    with pytest.raises(ValueError, match="expected one of"):
        humanvib.evaluate([0.0, 1.0], 1e-3, "W")

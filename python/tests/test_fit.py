"""humanvib.fit: the two-mass seated model of docs/calibration.md recovered from 30 % off
against its closed form, the same numbers as `humanvib fit --json`, and its data's
errors."""

import math

import numpy as np
import pytest

import humanvib
from conftest import cli_error, cli_json

MODEL = "docs/calibration/seated-2dof.hvm"
DATA = "docs/calibration/seated-am.csv"

# The "subject" of docs/calibration.md.
TRUE = {"m0": 9.0, "m1": 36.0, "k1": 40e3, "c1": 1.1e3, "m2": 12.0, "k2": 150e3, "c2": 900.0}


def apparent_mass(f, p):
    """m0 + sum m_i (k_i + i w c_i) / (k_i - w^2 m_i + i w c_i), the two-mass closed form."""
    w = 2 * np.pi * np.asarray(f)
    h = np.full(w.shape, p["m0"], dtype=complex)
    for i in ("1", "2"):
        m, k, c = p["m" + i], p["k" + i], p["c" + i]
        h += m * (k + 1j * w * c) / (k - w**2 * m + 1j * w * c)
    return h


def closed_form_set(**extra):
    f = np.arange(0.5, 20.0001, 0.25)
    h = apparent_mass(f, TRUE)
    return dict(frequencies_hz=f, modulus=np.abs(h), phase_deg=np.degrees(np.angle(h)),
                quantity="apparent-mass", **extra)


def thirty_percent_off():
    """The model at the subject's values, each 30 % off, alternately up and down."""
    m = humanvib.load(MODEL)
    off = {k: v * (1.3 if i % 2 == 0 else 0.7) for i, (k, v) in enumerate(TRUE.items())}
    return m.with_parameters(**off)


def test_fit_recovers_the_two_mass_model_from_30_percent_off():
    r = humanvib.fit(thirty_percent_off(), data=[closed_form_set()], input="seat",
                     free=list(TRUE))
    assert r.converged, r.warnings
    for name, value in TRUE.items():
        assert r.values[name] == pytest.approx(value, rel=1e-8), name
        lo, hi = r.intervals_95[name]
        assert lo <= r.values[name] <= hi
    # The fitted model is the model at the fitted values, and its response the data's.
    f = np.array([2.0, 5.0, 11.0])
    h = r.model.frf(f, input="seat", quantity="apparent-mass")
    np.testing.assert_allclose(h, apparent_mass(f, TRUE), rtol=1e-8)
    assert r.model.parameters["k2"] == r.values["k2"]


def test_arrays_fit_as_the_same_data_in_a_csv_file(tmp_path):
    s = closed_form_set(name="subject")
    path = tmp_path / "subject.csv"
    rows = zip(s["frequencies_hz"], s["modulus"], s["phase_deg"])
    # repr() writes each float so that it reads back exactly.
    path.write_text("frequency_hz,modulus_kg,phase_deg\n"
                    + "".join(f"{float(f)!r},{float(m)!r},{float(p)!r}\n" for f, m, p in rows))
    model = thirty_percent_off()
    a = humanvib.fit(model, data=[s], input="seat", free=["k1", "c1", "k2", "c2"])
    b = humanvib.fit(model, data=[str(path)], input="seat", free=["k1", "c1", "k2", "c2"])
    assert a.params == b.params
    assert a.data[0]["path"] == "subject" and b.data[0]["path"] == str(path)
    assert a.data[0]["modulus_rms"] == b.data[0]["modulus_rms"]


def assert_same_as_cli(r, j):
    """Every number of the result as the CLI's JSON has it, to the last bit."""
    assert r.model.name == j["model"]
    assert r.params == [{k: (tuple(v) if k == "interval_95" else v) for k, v in p.items()}
                        for p in j["params"]]
    assert r.correlation.tolist() == j["correlation"]
    assert len(r.data) == len(j["data"])
    for mine, theirs in zip(r.data, j["data"]):
        for key in ["path", "quantity", "unit", "points", "modulus_rms", "relative_rms",
                    "phase_rms_deg"]:
            assert mine[key] == theirs[key], key
        points = theirs["per_point"]
        assert mine["frequencies_hz"].tolist() == [p["frequency_hz"] for p in points]
        assert mine["fitted_modulus"].tolist() == [p["fitted_modulus"] for p in points]
        assert mine["fitted_phase_deg"].tolist() == [p["fitted_phase_deg"] for p in points]
        assert mine["measured_modulus"].tolist() == [p["measured_modulus"] for p in points]
    for key in ["residuals", "degrees_of_freedom", "residual_variance", "iterations",
                "evaluations", "stop", "direct", "continuation", "bands", "direct_rms",
                "converged", "warnings"]:
        assert getattr(r, key) == j[key], key


def test_fit_equals_the_cli_json_to_the_last_bit(tmp_path):
    args = ["--free", "m0,m1,k1,c1,m2,k2,c2", "--bounds", "k2=50e3:400e3,c1=:5e3",
            "--start", "k1=32e3", "--phase-weight", "0.5"]
    out = tmp_path / "cli.hvm"
    j = cli_json("fit", MODEL, "--data", DATA, "--quantity", "apparent-mass", "--input",
                 "seat", *args, "--json", "--out", str(out))
    r = humanvib.fit(humanvib.load(MODEL), data=[DATA], quantity="apparent-mass",
                     input="seat", free=["m0", "m1", "k1", "c1", "m2", "k2", "c2"],
                     bounds={"k2": (50e3, 400e3), "c1": (None, 5e3)}, start={"k1": 32e3},
                     phase_weight=0.5)
    assert_same_as_cli(r, j)
    mine = tmp_path / "python.hvm"
    r.write(mine)
    assert mine.read_text() == out.read_text()


def test_fit_without_continuation_equals_the_cli_json():
    j = cli_json("fit", MODEL, "--data", DATA, "--input", "seat", "--free", "k1,c1,k2,c2",
                 "--no-continuation", "--json")
    r = humanvib.fit(humanvib.load(MODEL), data=[DATA], input="seat",
                     free=["k1", "c1", "k2", "c2"], continuation=False)
    assert r.continuation is None
    assert_same_as_cli(r, j)


def test_an_unconverged_fit_is_returned_and_writes_nothing(tmp_path):
    # k1 held at a bound just above its start: the fit ends at the bound.
    r = humanvib.fit(humanvib.load(MODEL), data=[DATA], input="seat", free=["k1", "c1"],
                     bounds={"k1": (29e3, 30.5e3)}, continuation=False)
    assert not r.converged
    assert "at-bound" in [w["kind"] for w in r.warnings]
    with pytest.raises(RuntimeError, match="did not converge"):
        r.write(tmp_path / "f.hvm")
    assert not (tmp_path / "f.hvm").exists()
    r.write(tmp_path / "f.hvm", keep_unconverged=True)
    assert humanvib.load(tmp_path / "f.hvm").parameters["k1"] == r.values["k1"]


def bad_csv(tmp_path, text):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    return str(path)


def test_a_csv_file_with_a_mistake_raises_data_error_with_its_place(tmp_path):
    path = bad_csv(tmp_path, "frequency_hz,modulus_kg\n1,50\n2,-60\n")
    with pytest.raises(humanvib.DataError) as e:
        humanvib.fit(humanvib.load(MODEL), data=[path], input="seat", free=["k1"])
    assert (e.value.file, e.value.line, e.value.column) == (path, 3, 3)
    assert str(e.value) == cli_error("fit", MODEL, "--data", path, "--input", "seat",
                                     "--free", "k1")


def test_a_missing_csv_file_raises_data_error_with_the_cli_message(tmp_path):
    path = str(tmp_path / "none.csv")
    with pytest.raises(humanvib.DataError) as e:
        humanvib.fit(humanvib.load(MODEL), data=[path], input="seat", free=["k1"])
    assert e.value.file == path and e.value.line is None
    assert str(e.value) == cli_error("fit", MODEL, "--data", path, "--input", "seat",
                                     "--free", "k1")


def test_a_quantity_that_does_not_match_the_file_is_a_data_error():
    with pytest.raises(humanvib.DataError) as e:
        humanvib.fit(humanvib.load(MODEL), data=[DATA], quantity="impedance", input="seat",
                     free=["k1"])
    assert str(e.value) == cli_error("fit", MODEL, "--data", DATA, "--quantity", "impedance",
                                     "--input", "seat", "--free", "k1")


@pytest.mark.parametrize("change, message", [
    ({"modulus": [50.0, -1.0, 60.0]}, "data[0]: modulus[1] -1 is negative"),
    ({"frequencies_hz": [1.0, 3.0, 2.0]}, "data[0]: frequency 2 Hz does not exceed the "
                                          "previous 3 Hz"),
    ({"frequencies_hz": [0.0, 2.0, 3.0]}, "data[0]: frequencies_hz[0] 0 must be positive"),
    ({"modulus": [50.0, math.nan, 60.0]}, "data[0]: modulus[1] NaN is not finite"),
    ({"phase_deg": [1.0, 2.0]}, "data[0]: `phase_deg` has 2 values but `frequencies_hz` 3"),
    ({"sd": [1.0, 0.0, 1.0]}, "data[0]: sd[1] 0 must be positive"),
    ({"sd": [1.0, 1.0, 1.0], "weight": [1.0, 1.0, 1.0]}, "data[0]: give `sd` or `weight`"),
    ({"weight": [0.0, 0.0, 0.0]}, "data[0]: every weight is zero"),
    ({"sd_phase_deg": [1.0, 1.0, 1.0]}, "there is no `phase_deg`"),
])
def test_bad_arrays_raise_data_error_naming_the_array_and_index(change, message):
    s = {"frequencies_hz": [1.0, 2.0, 3.0], "modulus": [50.0, 55.0, 60.0],
         "quantity": "apparent-mass", **change}
    with pytest.raises(humanvib.DataError) as e:
        humanvib.fit(humanvib.load(MODEL), data=[s], input="seat", free=["k1"])
    assert message in str(e.value)
    assert e.value.file == "data[0]" and e.value.line is None


@pytest.mark.parametrize("kwargs, message", [
    ({"free": ["k9"]}, "has no parameter `k9`"),
    ({"free": []}, "no parameter to fit"),
    ({"bounds": {"k1": (5e4, 1e4)}}, "LO must be below HI"),
    ({"bounds": {"k1": (1e4, 2e4)}}, "not strictly inside its bounds"),
    ({"bounds": {"k1": "1:2"}}, "expected (LO, HI)"),
    ({"start": {"k1": math.inf}}, "is not finite"),
    ({"input": ["seat", "seat"]}, "names `seat` twice"),
    ({"input": "floor"}, "floor"),
    ({"quantity": "transmissibility"}, "output is required for the transmissibility"),
    ({"quantity": "mass"}, "`mass` is not a choice"),
    ({"quantity": ["apparent-mass", "apparent-mass"]}, "1 data sets but 2 quantities"),
    ({"axis": "y"}, "`y` is not a choice"),
    ({"phase_weight": math.nan}, "phase_weight"),
    ({"data": []}, "at least one data set"),
    ({"data": [{"frequencies_hz": [1.0], "modulus": [1.0]}]}, "arrays carry no unit"),
    ({"data": [{"frequency_hz": [1.0], "modulus": [1.0], "quantity": "apparent-mass"}]},
     "unknown key `frequency_hz` (did you mean `frequencies_hz`?)"),
    ({"data": [3]}, "expected a CSV file's path or a dict of arrays"),
])
def test_bad_arguments_raise_value_error(kwargs, message):
    args = {"data": [DATA], "input": "seat", "free": ["k1"], **kwargs}
    with pytest.raises(ValueError) as e:
        humanvib.fit(humanvib.load(MODEL), **args)
    assert message in str(e.value)


def test_the_cli_names_the_same_unknown_parameter():
    with pytest.raises(ValueError) as e:
        humanvib.fit(humanvib.load(MODEL), data=[DATA], input="seat", free=["k9"])
    assert str(e.value) == cli_error("fit", MODEL, "--data", DATA, "--input", "seat",
                                     "--free", "k9")

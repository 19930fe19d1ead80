"""humanvib.anthropometry and humanvib.population: the CLI's JSON to the last bit, a
population without spread against the one subject's models (built again from the model
file at the chain's parameters), and errors in the CLI's words."""

import numpy as np
import pytest

import humanvib
from conftest import cli_error, cli_json


def test_anthropometry_is_the_cli_json():
    assert humanvib.anthropometry() == cli_json("anthropometry", "--json")
    exact = humanvib.anthropometry(truncation="exact", girth_radii="exact")
    assert exact == cli_json("anthropometry", "--truncation", "exact", "--girth-radii",
                             "exact", "--json")
    assert exact != humanvib.anthropometry()


def test_the_chain_s_parameters_give_the_chain_s_frequencies():
    chain = humanvib.anthropometry()["models"]["thesis-9dof"]
    m = humanvib.model("thesis-9dof").with_parameters(**chain["parameters"])
    np.testing.assert_allclose(m.modes().frequencies_hz, chain["frequencies_hz"], rtol=1e-9)


def test_population_is_the_cli_json():
    p = humanvib.population(subjects=40, seed=7, model="seated-lumped-backrest", cv=0.08)
    assert p == cli_json("population", "--subjects", "40", "--seed", "7", "--model",
                         "seated-lumped-backrest", "--cv", "0.08", "--json")
    assert p["succeeded"] + p["failed"] == 40


def test_a_population_without_spread_is_its_base_subject():
    p = humanvib.population(subjects=5, model="thesis-9dof", cv=0.0)
    f = humanvib.anthropometry()["models"]["thesis-9dof"]["frequencies_hz"]
    assert [m["mode"] for m in p["modes"]] == list(range(1, 10))
    np.testing.assert_allclose([m["mean_hz"] for m in p["modes"]], f, rtol=1e-12)
    assert all(m["min_hz"] == m["max_hz"] for m in p["modes"])


def test_the_seed_decides_the_subjects():
    a = humanvib.population(subjects=10, seed=1, model="thesis-9dof")
    b = humanvib.population(subjects=10, seed=2, model="thesis-9dof")
    assert a == humanvib.population(subjects=10, seed=1, model="thesis-9dof")
    assert a["modes"][0]["mean_hz"] != b["modes"][0]["mean_hz"]


def test_bad_subjects_and_options_are_refused_in_the_cli_words(tmp_path):
    with pytest.raises(ValueError) as e:
        humanvib.anthropometry(preset="giant")
    assert str(e.value) == cli_error("anthropometry", "--preset", "giant")
    missing = tmp_path / "none.toml"
    with pytest.raises(humanvib.DataError) as e:
        humanvib.anthropometry(file=missing)
    assert str(e.value) == cli_error("anthropometry", "--file", str(missing))
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 3\n")
    with pytest.raises(humanvib.DataError) as e:
        humanvib.population(file=bad)
    assert str(e.value) == cli_error("population", "--file", str(bad))
    with pytest.raises(ValueError, match="coefficient of variation"):
        humanvib.population(cv=1.0)
    with pytest.raises(ValueError, match="subjects"):
        humanvib.population(subjects=0)
    with pytest.raises(ValueError, match="fairley-griffin-1989"):
        humanvib.population(model="fairley-griffin-1989")
    with pytest.raises(ValueError, match="truncation"):
        humanvib.anthropometry(truncation="rounded")
    with pytest.raises(ValueError, match="girth_radii"):
        humanvib.anthropometry(girth_radii="rounded")

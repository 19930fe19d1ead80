"""Models by name, from files and from text: names, parameters, matrices, and the model at
other parameter values."""

import math

import numpy as np
import pytest

import humanvib
from conftest import BOUNCER, cli_error, cli_json


def test_models_lists_the_built_in_models_as_the_cli_does():
    listed = [entry["name"] for entry in cli_json("list", "--json")]
    assert humanvib.models() == listed


def test_a_model_has_the_names_and_values_of_the_cli_json():
    m = humanvib.model("thesis-11dof")
    j = cli_json("modes", "thesis-11dof", "--json")
    assert m.name == j["model"]
    assert m.coordinates == j["coordinates"]
    assert m.coordinate_units == j["coordinate_units"]
    assert m.coordinate_kinds == j["coordinate_kinds"]
    assert m.supports == j["supports"]
    assert m.outputs == j["outputs"]
    assert m.equilibrium == j["equilibrium"]
    assert list(m.equilibrium) == m.coordinates


def test_parameters_are_those_written_in_si():
    m = humanvib.parse(BOUNCER)
    assert m.parameters == {"m": 70.0, "k": 35000.0, "c": 700.0}
    assert m.parameter_units == {"m": "kg", "k": "N/m", "c": "N*s/m"}
    # m g / k below the seat.
    assert m.equilibrium["z"] == pytest.approx(-70 * 9.81 / 35000, rel=1e-15)


def test_matrices_of_one_mass_are_its_constants():
    m = humanvib.parse(BOUNCER)
    assert m.mass.tolist() == [[70.0]]
    assert m.stiffness.tolist() == [[35000.0]]
    assert m.damping.tolist() == [[700.0]]
    # The spring and the damper pull on the seat's z (column seat.z), not on its x.
    assert m.support_variables == ["seat.x", "seat.z"]
    assert m.support_stiffness.tolist() == [[0.0, -35000.0]]
    assert m.support_damping.tolist() == [[0.0, -700.0]]
    assert m.support_mass.tolist() == [[0.0, 0.0]]
    assert m.support_stiffness_uu.tolist() == [[0.0, 0.0], [0.0, 35000.0]]
    assert m.output_coordinates.tolist() == [[1.0]]


def test_matrices_are_the_cli_json_to_the_last_bit():
    for name in ["thesis-9dof", "seated-pendulum-backrest-damped", "fairley-griffin-1989"]:
        m = humanvib.model(name)
        j = cli_json("matrices", name, "--format", "json")
        for key in [
            "mass",
            "stiffness",
            "damping",
            "support_mass",
            "support_stiffness",
            "support_damping",
            "support_mass_uu",
            "support_stiffness_uu",
            "support_damping_uu",
        ]:
            assert getattr(m, key).tolist() == j[key], (name, key)
        assert m.support_variables == j["support_variables"]


def test_arrays_do_not_share_memory_with_the_model():
    m = humanvib.model("thesis-9dof")
    k = m.stiffness
    before = k.copy()
    k[:] = 1e9
    assert np.array_equal(m.stiffness, before)
    assert not np.shares_memory(m.mass, m.mass)
    modes = m.modes()
    shapes = modes.shapes
    shapes[:] = 0.0
    assert np.any(modes.shapes != 0.0)
    f = modes.frequencies_hz
    f[:] = -1.0
    assert np.all(modes.frequencies_hz > 0.0)
    p = m.parameters
    p["m1"] = -1.0
    assert m.parameters["m1"] > 0.0


def test_with_parameters_gives_a_new_model_and_keeps_the_original():
    m = humanvib.parse(BOUNCER)
    stiffer = m.with_parameters(k=140e3)
    assert stiffer.stiffness.tolist() == [[140e3]]
    assert stiffer.parameters["k"] == 140e3
    assert m.stiffness.tolist() == [[35e3]]
    f = stiffer.modes().frequencies_hz[0]
    assert f == pytest.approx(math.sqrt(140e3 / 70) / (2 * math.pi), rel=1e-12)
    # The equilibrium moves with the parameters: m g / k.
    assert stiffer.equilibrium["z"] == pytest.approx(-70 * 9.81 / 140e3, rel=1e-12)


def test_with_parameters_refuses_an_unknown_name_and_an_unsound_value():
    m = humanvib.parse(BOUNCER)
    with pytest.raises(ValueError, match=r"no parameter `kk` \(did you mean `k`\?\); its parameters are: m, k, c"):
        m.with_parameters(kk=1.0)
    with pytest.raises(humanvib.ModelError) as e:
        m.with_parameters(m=-70.0)
    assert "`m`" in str(e.value)
    assert e.value.line is None
    with pytest.raises(humanvib.ModelError):
        m.with_parameters(k=float("nan"))


def test_an_unknown_model_is_refused_as_the_cli_refuses_it():
    with pytest.raises(ValueError) as e:
        humanvib.model("thesis-9dfo")
    assert str(e.value) == cli_error("modes", "thesis-9dfo")
    assert "did you mean `thesis-9dof`" in str(e.value)


def test_load_takes_a_file_and_a_variant(tmp_path):
    path = tmp_path / "family.hvm"
    path.write_text(
        """
pub model Pair {
    options { mass: light | heavy; }
    parameters {
        k = 35 kN/m;
        if mass == light { m = 70 kg; } else { m = 140 kg; }
    }
    coordinates { z }
    supports { seat }
    bodies { body: point(m) at (0 m, z); }
    springs { k: body.z - seat.z; }
}
"""
    )
    with pytest.raises(ValueError) as e:
        humanvib.load(path)
    assert str(e.value) == cli_error("modes", str(path))
    one = humanvib.load(f"{path}:pair-heavy")
    assert one.mass.tolist() == [[140.0]]
    with pytest.raises(ValueError) as e:
        humanvib.load(f"{path}:pair-hevay")
    assert str(e.value) == cli_error("modes", f"{path}:pair-hevay")

"""Arguments at the edges of floating point reach Python as exceptions (never a panic,
which would not be an Exception) or as finite results, never as a NaN."""

import numpy as np
import pytest

import humanvib

M = humanvib.model("fairley-griffin-1989")


@pytest.mark.parametrize("call,error", [
    (lambda: humanvib.weighting("Wk", [float("inf")]), ValueError),
    (lambda: humanvib.evaluate([0.0, 1.0, 0.0], float("inf")), ValueError),
    (lambda: humanvib.evaluate([1e300, -1e300, 1e300], 1e-3), ValueError),
    (lambda: M.time(input="seat", output="upper_body_z", sine=(4.0, 1e300), duration=1.0),
     ValueError),
    (lambda: M.time(input="seat", output="upper_body_z", sine=(1e300, 1.0), duration=1.0),
     ValueError),
    (lambda: M.time(input="seat", output="upper_body_z", record=([0.0, 1.0], [1e308, -1e308]),
                    duration=1.0), ValueError),
    (lambda: M.simulate(input="seat", sine=(1e300, 4.0), duration=0.1), RuntimeError),
    (lambda: M.simulate(initial={"z": 1e300}, duration=0.1), RuntimeError),
    (lambda: M.simulate(duration=1.0, output_step=1e-12), ValueError),
    (lambda: M.sensitivity(of="apparent-mass", input="seat", at=[1e300]), ValueError),
    (lambda: M.sensitivity(of="frequencies", params=[]), ValueError),
])
def test_edges_are_refused_as_exceptions(call, error):
    with pytest.raises(error):
        call()


def test_what_is_computed_at_the_edges_is_finite():
    assert np.all(np.isfinite(humanvib.weighting("Wk", [1e308, 1e-308, 5e-324])))
    heavy = M.with_parameters(m_rigid=1e300)
    r = heavy.time(input="seat", output="upper_body_z", sine=(4.0, 1.0), duration=0.5)
    assert np.all(np.isfinite(r.acceleration_m_s2)) and np.all(np.isfinite(r.displacement_m))
    p = humanvib.population(subjects=30, cv=0.9, model="thesis-9dof")
    assert p["succeeded"] + p["failed"] == 30
    assert all(np.isfinite(m["mean_hz"]) for m in p["modes"])

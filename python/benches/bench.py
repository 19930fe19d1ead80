"""Timings of the Python package beside the SciPy way of doing the same, in one process
(docs/performance.md, "Python"). Pure timing, not a test: run it on a release build of the
extension,

    python3 -m venv /tmp/hv && . /tmp/hv/bin/activate
    pip install numpy scipy maturin
    pip install --no-build-isolation ./python       # maturin builds it in release
    python python/benches/bench.py

from the repository's root. Each figure is the best of several runs, in processor time
(`time.process_time`: the machine is shared, and contention adds wall time but not the
process's own).

1. `Model.frf` of `seated-pendulum-backrest-damped` (thesis-11dof with its dampers), seat
   to head, 10,000 frequencies from 0.5 to 80 Hz, against NumPy's batched
   `numpy.linalg.solve` of K - w^2 M + i w C with the seat's right-hand side (the Rust API's
   time for the same sweep: `cargo bench -p humanvib-models --bench runtime --
   damped_frf_10k`).
2. `humanvib.fit` of runtime/benches/fit.rs's two-mass problem (k1, k2, c1, c2 from 30 %
   off, 200 points of modulus and phase), against runtime/benches/fit_scipy.py's
   `scipy.optimize.least_squares` on a NumPy closed form; best of 5 runs of 200 fits, the
   statistic of both.
3. 10,000 `with_parameters(k1v=...).modes()` of `thesis-11dof` in a Python loop (a Monte
   Carlo study), against 10,000 `scipy.linalg.eigh(K, M)` of its matrices as they stand
   (the eigenvalue problem alone, without building the matrices at new values).
"""

import pathlib
import runpy
import time
import timeit

import numpy as np
import scipy
import scipy.linalg

import humanvib

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLOCK = time.process_time


def best(f, number, repeat=5):
    """Seconds per call of `f`: the best of `repeat` runs of `number` calls."""
    return min(timeit.repeat(f, number=number, repeat=repeat, timer=CLOCK)) / number


def frf():
    m = humanvib.model("seated-pendulum-backrest-damped")
    f = np.linspace(0.5, 80.0, 10_000)

    def ours():
        return m.frf(f, input="seat", output="head_z")

    mass, k, c = m.mass, m.stiffness, m.damping
    mu, ku, cu = m.support_mass, m.support_stiffness, m.support_damping
    seat = m.support_variables.index("seat.z")
    head = m.outputs.index("head_z")
    yq, yu = m.output_coordinates[head], m.output_supports[head, seat]

    def numpy_way():
        # The seat displacement U = -1/w^2 of a unit acceleration; H = -w^2 y.
        w = 2 * np.pi * f
        z = k - (w**2)[:, None, None] * mass + (1j * w)[:, None, None] * c
        u = -1 / w**2
        rhs = -((-(w**2))[:, None] * mu[:, seat] + (1j * w)[:, None] * cu[:, seat]
                + ku[:, seat]) * u[:, None]
        q = np.linalg.solve(z, rhs[..., None])[..., 0]
        return -(w**2) * (q @ yq + yu * u)

    gap = np.max(np.abs(ours() - numpy_way()) / np.abs(numpy_way()))
    t_ours, t_numpy = best(ours, 20), best(numpy_way, 3)
    print(f"frf, 11-DOF damped, 10,000 frequencies: humanvib {t_ours * 1e3:.3f} ms, "
          f"NumPy batched solve {t_numpy * 1e3:.1f} ms ({t_numpy / t_ours:.0f}x); "
          f"largest relative difference {gap:.1e}")


def fit():
    f = 0.5 * 40.0 ** (np.arange(200) / 199.0)
    w = 2 * np.pi * f

    def branch(m, k, c):
        return m * (k + 1j * w * c) / (k - w**2 * m + 1j * w * c)

    h = 6.0 + branch(30.0, 35e3, 900.0) + branch(15.0, 120e3, 700.0)
    data = {"frequencies_hz": f, "modulus": np.abs(h), "phase_deg": np.degrees(np.angle(h)),
            "quantity": "apparent-mass"}
    start = humanvib.load(ROOT / "runtime/tests/data/two-mass.hvm").with_parameters(
        k1=35e3 * 1.3, k2=120e3 * 0.7, c1=900.0 * 1.3, c2=700.0 * 0.7)
    free = ["k1", "k2", "c1", "c2"]

    def ours():
        return humanvib.fit(start, data=[data], input="seat", free=free)

    r = ours()
    err = max(abs(r.values[n] / v - 1) for n, v in
              zip(free, [35e3, 120e3, 900.0, 700.0]))
    t_ours = best(ours, 200)
    print(f"fit, two-mass, 4 parameters: humanvib {t_ours * 1e3:.3f} ms a fit "
          f"({r.iterations} iterations, {r.evaluations} evaluations, largest relative "
          f"error {err:.1e}); SciPy (runtime/benches/fit_scipy.py, below):")
    scipy_fit = runpy.run_path(str(ROOT / "runtime/benches/fit_scipy.py"))["fit"]
    t_scipy = best(scipy_fit, 200)
    print(f"  SciPy again, in turn: {t_scipy * 1e3:.2f} ms a fit ({t_scipy / t_ours:.0f}x)")


def monte_carlo():
    base = humanvib.model("thesis-11dof")
    k1v = base.parameters["k1v"]
    scales = np.random.default_rng(1).lognormal(0.0, 0.1, size=10_000)

    def ours():
        return [base.with_parameters(k1v=k1v * s).modes().frequencies_hz[0] for s in scales]

    mass, k = base.mass, base.stiffness

    def scipy_way():
        return [scipy.linalg.eigh(k, mass, eigvals_only=True)[0] for _ in scales]

    t_ours = best(ours, 1, repeat=3)
    t_scipy = best(scipy_way, 1, repeat=3)
    print(f"10,000 with_parameters(...).modes(), thesis-11dof: humanvib {t_ours:.3f} s "
          f"({t_ours / 1e4 * 1e6:.0f} us each); 10,000 scipy.linalg.eigh(K, M) alone "
          f"{t_scipy:.3f} s")


if __name__ == "__main__":
    print(f"humanvib from Python; NumPy {np.__version__}, SciPy {scipy.__version__}, "
          f"{time.strftime('%Y-%m-%d %H:%M')}")
    frf()
    fit()
    monte_carlo()

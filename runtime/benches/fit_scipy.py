"""The two-mass fit of `fit.rs` in SciPy, for `docs/performance.md` ("Calibration").

The same problem: the apparent mass m0 + sum_i m_i (k_i + i w c_i) / (k_i - w^2 m_i + i w c_i)
of (m0, m1, k1, c1, m2, k2, c2) = (6 kg, 30 kg, 35 kN/m, 900 N*s/m, 15 kg, 120 kN/m,
700 N*s/m) at 200 frequencies from 0.5 to 20 Hz (log-spaced), modulus and phase; k1, k2, c1,
c2 fitted from 30 % off (k1 and c1 up, k2 and c2 down), in ln p, with humanvib's residuals
(relative modulus, phase in radians). scipy.optimize.least_squares, Levenberg-Marquardt
(MINPACK), its default 2-point finite-difference Jacobian, a vectorized NumPy model.

    python3 runtime/benches/fit_scipy.py
"""

import timeit

import numpy as np
from scipy.optimize import least_squares

f = 0.5 * 40.0 ** (np.arange(200) / 199.0)
w = 2 * np.pi * f
M0, M1, M2 = 6.0, 30.0, 15.0
TRUE = np.array([35e3, 120e3, 900.0, 700.0])  # k1, k2, c1, c2


def apparent_mass(p):
    k1, k2, c1, c2 = p
    b1 = M1 * (k1 + 1j * w * c1) / (k1 - w * w * M1 + 1j * w * c1)
    b2 = M2 * (k2 + 1j * w * c2) / (k2 - w * w * M2 + 1j * w * c2)
    return M0 + b1 + b2


data = apparent_mass(TRUE)
y, phi = np.abs(data), np.angle(data)
scale = np.maximum(y, 1e-3 * y.max())


def residuals(x):
    h = apparent_mass(np.exp(x))
    d = np.angle(h) - phi
    d = (d + np.pi) % (2 * np.pi) - np.pi
    return np.concatenate([(np.abs(h) - y) / scale, d])


x0 = np.log(TRUE * np.array([1.3, 0.7, 1.3, 0.7]))


def fit():
    return least_squares(residuals, x0, method="lm", xtol=1e-13, ftol=1e-15, gtol=1e-13)


r = fit()
err = np.max(np.abs(np.exp(r.x) / TRUE - 1))
n = 200
t = min(timeit.repeat(fit, number=n, repeat=5)) / n
print(f"scipy {__import__('scipy').__version__}: {t * 1e3:.2f} ms per fit, "
      f"{r.nfev} evaluations, largest relative error {err:.1e}, status {r.status}")

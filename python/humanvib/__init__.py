"""humanvib: vibration of the human body, from a model written once.

Models (the built-in ones by name, model files, model text), their matrices, natural modes,
frequency responses, state-space form, time responses, simulations and sensitivities; fits
to measured responses; the ISO 2631-1 weightings and evaluation; the anthropometric chain
and population studies: computed by humanvib's Rust runtime and returned as NumPy arrays.
Names, keyword arguments and attributes are those of the command-line
program ``humanvib`` and the keys of its ``--json`` output.

>>> import humanvib
>>> m = humanvib.model("thesis-9dof")
>>> round(float(m.modes().frequencies_hz[0]), 3) > 0
True
"""

from ._humanvib import (
    DataError,
    Evaluation,
    FitResult,
    Model,
    ModelError,
    Modes,
    Sensitivity,
    Simulation,
    StateSpace,
    TimeResponse,
    anthropometry,
    comfort_reactions,
    evaluate,
    fit,
    load,
    model,
    models,
    parse,
    population,
    weighting,
)

__all__ = [
    "DataError",
    "Evaluation",
    "FitResult",
    "Model",
    "ModelError",
    "Modes",
    "Sensitivity",
    "Simulation",
    "StateSpace",
    "TimeResponse",
    "anthropometry",
    "comfort_reactions",
    "evaluate",
    "fit",
    "load",
    "model",
    "models",
    "parse",
    "population",
    "weighting",
]

"""humanvib: vibration of the human body, from a model written once.

Models (the built-in ones by name, model files, model text), their matrices, natural modes,
frequency responses and state-space form, computed by humanvib's Rust runtime and returned
as NumPy arrays. Names, keyword arguments and attributes are those of the command-line
program ``humanvib`` and the keys of its ``--json`` output.

>>> import humanvib
>>> m = humanvib.model("thesis-9dof")
>>> round(float(m.modes().frequencies_hz[0]), 3) > 0
True
"""

from ._humanvib import (
    DataError,
    Model,
    ModelError,
    Modes,
    StateSpace,
    load,
    model,
    models,
    parse,
)

__all__ = [
    "DataError",
    "Model",
    "ModelError",
    "Modes",
    "StateSpace",
    "load",
    "model",
    "models",
    "parse",
]

"""Type stubs of humanvib (the extension module humanvib._humanvib)."""

from os import PathLike
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
ComplexArray = npt.NDArray[np.complex128]
Supports = Union[str, Sequence[str]]
# A sine: a tuple in the CLI's order of the method, or a dict with the JSON's keys.
SineArg = Union[Tuple[float, float], Tuple[float, float, float], Mapping[str, float]]
# A record: a CSV file's path, or (times_s, values_m_s2).
RecordArg = Union[str, "PathLike[str]", Tuple[npt.ArrayLike, npt.ArrayLike]]

class ModelError(Exception):
    """A model text that does not compile, or a model not sound at the values asked for."""

    file: Optional[str]
    line: Optional[int]
    column: Optional[int]

class DataError(Exception):
    """Measured data or a record that cannot be used."""

    file: Optional[str]
    line: Optional[int]
    column: Optional[int]

class Modes:
    """A model's natural modes, in ascending order of undamped frequency."""

    @property
    def frequencies_hz(self) -> FloatArray: ...
    @property
    def shapes(self) -> FloatArray: ...
    @property
    def unit_shapes(self) -> FloatArray: ...
    @property
    def damping_ratios(self) -> FloatArray: ...
    @property
    def damped_frequencies_hz(self) -> FloatArray: ...
    @property
    def decay_rates_per_s(self) -> List[List[float]]: ...
    @property
    def residuals(self) -> FloatArray: ...
    def __len__(self) -> int: ...

class StateSpace:
    """x' = A x + B w, y = C x + D w under support accelerations."""

    @property
    def a(self) -> FloatArray: ...
    @property
    def b(self) -> FloatArray: ...
    @property
    def c(self) -> FloatArray: ...
    @property
    def d(self) -> FloatArray: ...
    @property
    def states(self) -> List[str]: ...
    @property
    def inputs(self) -> List[str]: ...
    @property
    def outputs(self) -> List[str]: ...

class Evaluation:
    """The ISO 2631-1 evaluation of a weighted acceleration history."""

    weighting: str
    duration_s: float
    a_w_m_s2: float
    mtvv_m_s2: float
    vdv_m_s175: float
    peak_m_s2: float
    crest_factor: float
    comfort_reactions: List[str]

class TimeResponse:
    """A linear time response to a support acceleration (`Model.time`)."""

    model: str
    input: List[str]
    axis: str
    output: str
    damping: str
    duration_s: float
    time_step_s: float
    settle_s: float
    signal: Dict[str, Any]
    time_s: FloatArray
    input_m_s2: FloatArray
    displacement_m: FloatArray
    acceleration_m_s2: FloatArray
    rms: Dict[str, float]
    evaluation: Optional[Evaluation]

class Simulation:
    """The nonlinear equations of motion integrated in time (`Model.simulate`)."""

    model: str
    time_s: FloatArray
    outputs: Dict[str, FloatArray]
    coordinates: Dict[str, FloatArray]
    energy_j: FloatArray
    work_in_j: FloatArray
    dissipated_j: FloatArray
    coordinate_units: Dict[str, str]
    rates: Dict[str, FloatArray]
    input: List[str]
    axis: str
    signal: Dict[str, Any]
    support_displacement_m: FloatArray
    support_acceleration_m_s2: FloatArray
    duration_s: float
    method: str
    rtol: float
    atol: float
    stats: Dict[str, int]

class Sensitivity:
    """Derivatives of frequencies or a response by parameters: rows x columns."""

    model: str
    of: str
    columns: List[str]
    param_values: List[float]
    param_units: List[str]
    normalized: bool
    values: FloatArray
    rows: List[Dict[str, Any]]
    params: List[str]
    frequency_hz: Optional[FloatArray]

class Model:
    """A model, its matrices at its static equilibrium, and what is computed from them."""

    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def coordinates(self) -> List[str]: ...
    @property
    def coordinate_kinds(self) -> List[str]: ...
    @property
    def coordinate_units(self) -> List[str]: ...
    @property
    def parameters(self) -> Dict[str, float]: ...
    @property
    def parameter_units(self) -> Dict[str, str]: ...
    @property
    def supports(self) -> List[str]: ...
    @property
    def support_variables(self) -> List[str]: ...
    @property
    def outputs(self) -> List[str]: ...
    @property
    def springs(self) -> List[str]: ...
    @property
    def equilibrium(self) -> Dict[str, float]: ...
    @property
    def mass(self) -> FloatArray: ...
    @property
    def stiffness(self) -> FloatArray: ...
    @property
    def damping(self) -> FloatArray: ...
    @property
    def support_mass(self) -> FloatArray: ...
    @property
    def support_stiffness(self) -> FloatArray: ...
    @property
    def support_damping(self) -> FloatArray: ...
    @property
    def support_mass_uu(self) -> FloatArray: ...
    @property
    def support_stiffness_uu(self) -> FloatArray: ...
    @property
    def support_damping_uu(self) -> FloatArray: ...
    @property
    def output_coordinates(self) -> FloatArray: ...
    @property
    def output_supports(self) -> FloatArray: ...
    def with_parameters(self, **values: float) -> "Model": ...
    def modes(self) -> Modes: ...
    def frf(
        self,
        frequencies_hz: npt.ArrayLike,
        *,
        input: Supports,
        output: Optional[str] = None,
        quantity: str = "transmissibility",
        damping: Optional[str] = None,
        axis: str = "z",
    ) -> ComplexArray: ...
    def state_space(
        self,
        *,
        input: Supports,
        output: Optional[Sequence[str]] = None,
        damping: Optional[str] = None,
        axis: str = "z",
    ) -> StateSpace: ...
    def time(
        self,
        *,
        input: Supports,
        output: str,
        duration: float,
        sine: Optional[SineArg] = None,
        record: Optional[RecordArg] = None,
        axis: str = "z",
        damping: Optional[str] = None,
        settle: float = 0.0,
        dt: Optional[float] = None,
        weighting: Optional[str] = None,
    ) -> TimeResponse: ...
    def simulate(
        self,
        *,
        duration: float,
        input: Optional[Supports] = None,
        sine: Optional[SineArg] = None,
        record: Optional[RecordArg] = None,
        pulse: Optional[Tuple[float, float]] = None,
        axis: str = "z",
        initial: Optional[Mapping[str, float]] = None,
        rtol: float = 1e-10,
        atol: float = 1e-12,
        output_step: Optional[float] = None,
        method: str = "dormand-prince",
    ) -> Simulation: ...
    def sensitivity(
        self, *, of: str, params: Optional[Union[str, Sequence[str]]] = None,
        at: Optional[Sequence[float]] = None, input: Optional[Supports] = None,
        output: Optional[str] = None, axis: str = "z", normalized: bool = False,
    ) -> Sensitivity: ...

class FitResult:
    """A fit's result, by the keys of ``humanvib fit --json``."""

    @property
    def model(self) -> Model: ...
    @property
    def params(self) -> List[Dict[str, Any]]: ...
    @property
    def values(self) -> Dict[str, float]: ...
    @property
    def standard_errors(self) -> Dict[str, Optional[float]]: ...
    @property
    def intervals_95(self) -> Dict[str, Optional[Tuple[float, float]]]: ...
    @property
    def correlation(self) -> FloatArray: ...
    @property
    def data(self) -> List[Dict[str, Any]]: ...
    @property
    def residuals(self) -> int: ...
    @property
    def degrees_of_freedom(self) -> int: ...
    @property
    def residual_variance(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def stop(self) -> str: ...
    @property
    def direct(self) -> Dict[str, Any]: ...
    @property
    def continuation(self) -> Optional[Dict[str, Any]]: ...
    @property
    def bands(self) -> int: ...
    @property
    def direct_rms(self) -> Optional[float]: ...
    @property
    def converged(self) -> bool: ...
    @property
    def warnings(self) -> List[Dict[str, Any]]: ...
    def write(
        self, path: Union[str, "PathLike[str]"], *, keep_unconverged: bool = False
    ) -> None: ...

DataSet = Union[str, "PathLike[str]", Mapping[str, Any]]
Names = Union[str, Sequence[str]]

def fit(
    model: Model,
    *,
    data: Sequence[DataSet],
    input: Supports,
    free: Sequence[str],
    quantity: Optional[Names] = None,
    output: Optional[Names] = None,
    axis: str = "z",
    bounds: Optional[Mapping[str, Tuple[Optional[float], Optional[float]]]] = None,
    start: Optional[Mapping[str, float]] = None,
    phase_weight: float = 1.0,
    continuation: bool = True,
) -> FitResult: ...
def model(name: str) -> Model: ...
def load(path: Union[str, "PathLike[str]"]) -> Model: ...
def parse(text: str, *, variant: Optional[str] = None, name: str = "<text>") -> Model: ...
def models() -> List[str]: ...
def weighting(name: str, frequencies_hz: npt.ArrayLike) -> ComplexArray: ...
def evaluate(
    acceleration_m_s2: npt.ArrayLike, time_step_s: float, weighting: str = "Wk"
) -> Evaluation: ...
def comfort_reactions(a_w_m_s2: float) -> List[str]: ...
def anthropometry(
    *,
    preset: str = "indian-male-50",
    file: Optional[Union[str, "PathLike[str]"]] = None,
    truncation: str = "printed",
    girth_radii: str = "printed",
) -> Dict[str, Any]: ...
def population(
    *,
    subjects: int = 1000,
    seed: int = 0,
    model: str = "thesis-11dof",
    cv: float = 0.05,
    preset: str = "indian-male-50",
    file: Optional[Union[str, "PathLike[str]"]] = None,
    truncation: str = "printed",
    girth_radii: str = "printed",
) -> Dict[str, Any]: ...

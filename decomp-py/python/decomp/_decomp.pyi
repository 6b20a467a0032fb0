"""Types of the compiled module `decomp._decomp` (PyO3); its docstrings are the runtime's."""

import os
from typing import Any, Literal, Protocol, Sequence, final, overload

import numpy as np
import numpy.typing as npt

__all__ = [
    "__version__",
    "DecompError",
    "_STYLE",
    "Result",
    "Classifier",
    "Prediction",
    "Segment",
    "Demonstration",
    "Drawing",
    "Set",
    "Repertoire",
    "Stream",
    "decompose",
    "decompose_many",
    "load_set",
    "read",
    "learn",
    "dmp_learn",
    "tabulate",
    "solver_options",
]

__version__: str
_STYLE: dict[str, Any]

_FloatArray = npt.NDArray[np.float64]
# What a solver option takes: the flag's text, or its Python form (`min_rest=50`,
# `min_rest="0.25s"`, `min_rest=False` for off, `timeout=2.5`, None for the default).
_OptionValue = str | int | float | bool | None

class _PrimitiveSetLike(Protocol):
    name: str
    precision: float
    names: list[str]
    def eval(self, index: int, s: _FloatArray) -> npt.ArrayLike: ...

_SetLike = Set | _PrimitiveSetLike | str | os.PathLike[str]

class DecompError(ValueError): ...

@final
class Segment:
    @property
    def start(self) -> int: ...
    @property
    def end(self) -> int: ...
    @property
    def primitive(self) -> str: ...
    @property
    def primitive_index(self) -> int: ...
    @property
    def max_error(self) -> float: ...
    @property
    def mse(self) -> float: ...
    @property
    def accepted(self) -> bool: ...
    @property
    def kind(self) -> Literal["movement", "rest", "dot"]: ...
    @property
    def rest(self) -> bool: ...
    @property
    def times(self) -> tuple[float, float] | None: ...
    @property
    def transform(self) -> dict[str, Any]: ...

@final
class Result:
    @staticmethod
    def from_json(text: str) -> Result: ...
    @property
    def decomposition_points(self) -> list[int]: ...
    @property
    def segments(self) -> list[Segment]: ...
    @property
    def reproduction(self) -> _FloatArray: ...
    @property
    def demonstration(self) -> _FloatArray: ...
    @property
    def max_error(self) -> float: ...
    @property
    def rmse(self) -> float: ...
    @property
    def brush(self) -> float: ...
    @property
    def noise(self) -> float: ...
    @property
    def precision(self) -> float: ...
    @property
    def set(self) -> str: ...
    @property
    def strategy(self) -> str: ...
    @property
    def termination(self) -> str: ...
    @property
    def samples(self) -> int: ...
    @property
    def dim(self) -> int: ...
    @property
    def history(self) -> list[list[int]]: ...
    @property
    def iterations(self) -> int: ...
    @property
    def alignment(self) -> str: ...
    @property
    def stop_rule(self) -> str: ...
    @property
    def stop_level(self) -> float | None: ...
    @property
    def anchors(self) -> str: ...
    @property
    def times(self) -> _FloatArray | None: ...
    @property
    def orientations(self) -> _FloatArray | None: ...
    @property
    def movements(self) -> int: ...
    @property
    def label(self) -> str | None: ...
    def to_csv(self) -> str: ...
    def to_dataframe(self) -> Any: ...
    def plot(self, ax: Any = None, *, names: bool = True) -> Any: ...
    def to_json(self) -> str: ...
    def svg(
        self,
        *,
        label: str | None = None,
        names: bool = True,
        brush: bool = False,
        size: tuple[int, int] = ...,
        view: str = "all",
        flip_y: bool = False,
    ) -> str: ...
    def _repr_svg_(self) -> str: ...
    def __len__(self) -> int: ...

@final
class Demonstration:
    def __new__(
        cls,
        strokes: Sequence[npt.ArrayLike],
        *,
        times: Sequence[Sequence[float] | _FloatArray | None] | None = None,
        orientations: Sequence[npt.ArrayLike | None] | None = None,
        label: str = ...,
    ) -> Demonstration: ...
    @staticmethod
    def _restore(
        label: str,
        strokes: Sequence[npt.ArrayLike],
        times: Sequence[Sequence[float] | _FloatArray | None],
        orientations: Sequence[npt.ArrayLike | None],
        dots: Sequence[tuple[int, list[float], int, str]],
        notes: Sequence[str],
    ) -> Demonstration: ...
    @property
    def label(self) -> str: ...
    @property
    def strokes(self) -> list[_FloatArray]: ...
    @property
    def times(self) -> list[_FloatArray | None]: ...
    @property
    def orientations(self) -> list[_FloatArray | None]: ...
    @property
    def dots(self) -> list[tuple[int, list[float]]]: ...
    @property
    def notes(self) -> list[str]: ...
    @property
    def dim(self) -> int: ...
    @property
    def samples(self) -> int: ...
    def __len__(self) -> int: ...

@final
class Drawing:
    @staticmethod
    def from_json(text: str) -> Drawing: ...
    @staticmethod
    def _from_json_labelled(text: str, label: str) -> Drawing: ...
    @property
    def label(self) -> str: ...
    @property
    def strokes(self) -> list[Result]: ...
    @property
    def movements(self) -> int: ...
    @property
    def compact(self) -> bool: ...
    def to_csv(self) -> str: ...
    def to_dataframe(self) -> Any: ...
    def plot(self, ax: Any = None, *, names: bool = True) -> Any: ...
    def to_json(self) -> str: ...
    def svg(
        self,
        *,
        label: str | None = None,
        names: bool = True,
        brush: bool = False,
        size: tuple[int, int] = ...,
        view: str = "all",
        flip_y: bool = False,
    ) -> str: ...
    def _repr_svg_(self) -> str: ...
    def __len__(self) -> int: ...
    def __getitem__(self, key: int, /) -> Result: ...

@final
class Set:
    @staticmethod
    def from_ron(text: str, allow_plugins: bool = False) -> Set: ...
    @property
    def name(self) -> str: ...
    @property
    def precision(self) -> float: ...
    @property
    def names(self) -> list[str]: ...
    @property
    def dim(self) -> int: ...
    @property
    def mirror(self) -> bool: ...
    @property
    def ron(self) -> str | None: ...
    def sample(self, index: int, n: int = 101) -> _FloatArray: ...
    def rollout(
        self,
        index: int,
        start: Sequence[float],
        goal: Sequence[float],
        duration: float,
        dt: float = 0.01,
        *,
        run_for: float | None = None,
    ) -> tuple[_FloatArray, _FloatArray, _FloatArray]: ...
    def __len__(self) -> int: ...

@final
class Repertoire:
    @property
    def set(self) -> Set: ...
    @property
    def ron(self) -> str: ...
    @property
    def pairing(self) -> str: ...
    @property
    def first_reading(self) -> float: ...
    @property
    def segments(self) -> int: ...
    @property
    def rounds(self) -> list[dict[str, Any]]: ...
    @staticmethod
    def _restore(
        ron: str, pairing: str, first_reading: float, rounds: list[tuple[float, str, int, int]]
    ) -> Repertoire: ...

@final
class Prediction:
    @property
    def label(self) -> str: ...
    @property
    def distance(self) -> float: ...
    @property
    def runner_up(self) -> str | None: ...
    @property
    def runner_up_distance(self) -> float | None: ...

@final
class Classifier:
    @staticmethod
    def train(
        demonstrations: Sequence[npt.ArrayLike],
        labels: Sequence[str],
        set: _SetLike | None = None,
        strategy: str | None = None,
        *,
        jobs: int | None = None,
        allow_plugins: bool = False,
        **options: _OptionValue,
    ) -> Classifier: ...
    @staticmethod
    def from_json(
        text: str, set: _SetLike | None = None, allow_plugins: bool = False
    ) -> Classifier: ...
    def predict(self, points: npt.ArrayLike) -> Prediction: ...
    def predict_many(
        self, demonstrations: Sequence[npt.ArrayLike], *, jobs: int | None = None
    ) -> list[Prediction]: ...
    @property
    def labels(self) -> list[str]: ...
    @property
    def set_name(self) -> str: ...
    def to_json(self) -> str: ...
    def __len__(self) -> int: ...

@final
class Stream:
    def __new__(
        cls,
        set: _SetLike | None = None,
        strategy: str | None = None,
        *,
        model: Classifier | str | os.PathLike[str] | None = None,
        allow_plugins: bool = False,
        **options: _OptionValue,
    ) -> Stream: ...
    def push(
        self,
        points: npt.ArrayLike,
        *,
        times: npt.ArrayLike | None = None,
        orientations: npt.ArrayLike | None = None,
    ) -> list[dict[str, Any]]: ...
    def end_stroke(self) -> list[dict[str, Any]]: ...
    def finish(self) -> tuple[list[dict[str, Any]], dict[str, Any]]: ...
    @property
    def samples(self) -> int: ...

@overload
def decompose(
    points: Demonstration,
    set: _SetLike | None = None,
    strategy: str | None = None,
    *,
    allow_plugins: bool = False,
    label: str | None = None,
    times: None = None,
    orientations: None = None,
    **options: _OptionValue,
) -> Drawing: ...
@overload
def decompose(
    points: list[_FloatArray] | tuple[_FloatArray, ...],
    set: _SetLike | None = None,
    strategy: str | None = None,
    *,
    allow_plugins: bool = False,
    label: str | None = None,
    times: None = None,
    orientations: None = None,
    **options: _OptionValue,
) -> Drawing | Result: ...
@overload
def decompose(
    points: npt.ArrayLike,
    set: _SetLike | None = None,
    strategy: str | None = None,
    *,
    allow_plugins: bool = False,
    label: str | None = None,
    times: Sequence[float] | _FloatArray | None = None,
    orientations: npt.ArrayLike | None = None,
    **options: _OptionValue,
) -> Result: ...
@overload
def decompose_many(
    demonstrations: Sequence[npt.ArrayLike | Demonstration],
    set: _SetLike | None = None,
    strategy: str | None = None,
    *,
    jobs: int | None = None,
    allow_plugins: bool = False,
    errors: Literal["raise"] = "raise",
    **options: _OptionValue,
) -> list[Result | Drawing]: ...
@overload
def decompose_many(
    demonstrations: Sequence[npt.ArrayLike | Demonstration],
    set: _SetLike | None = None,
    strategy: str | None = None,
    *,
    jobs: int | None = None,
    allow_plugins: bool = False,
    errors: Literal["return"],
    **options: _OptionValue,
) -> list[Result | Drawing | DecompError]: ...
def load_set(name: str | os.PathLike[str], allow_plugins: bool = False) -> Set: ...
def read(
    path: str | os.PathLike[str],
    *,
    columns: str | None = None,
    format: Literal["csv", "json"] | None = None,
    delimiter: str | None = None,
    decimal_comma: bool | None = None,
    pen: str | int | None = None,
    pen_threshold: float = 0.0,
    time_unit: Literal["s", "ms", "us", "ns", "auto"] | None = None,
) -> Demonstration: ...
def learn(
    demonstrations: Sequence[npt.ArrayLike],
    size: int,
    *,
    precision: float = 0.05,
    seed: int = 1,
    mirror: bool | None = None,
    straight: bool = True,
    dmp: bool = False,
    rounds: int = 16,
    pairings: Sequence[str] | None = None,
    first_readings: Sequence[float] | None = None,
    name: str = "learned",
    jobs: int | None = None,
) -> Repertoire: ...
def dmp_learn(
    demonstrations: Sequence[npt.ArrayLike],
    *,
    names: Sequence[str] | None = None,
    orientations: Sequence[npt.ArrayLike | None] | None = None,
    times: Sequence[Sequence[float]] | None = None,
    basis: int = ...,
    method: Literal["positions", "ridge", "lwr"] = "positions",
    regularization: float | None = None,
    from_rest: bool = False,
    precision: float = ...,
    name: str = "dmp",
) -> Set: ...
def solver_options() -> list[dict[str, Any]]: ...
def tabulate(set: _PrimitiveSetLike) -> Set: ...

"""The native part of aeroflutter (Rust, pyo3). Use the package's functions."""

from collections.abc import Callable
from os import PathLike
from typing import Any, Optional, final

import numpy as np

__version__: str

_Progress = Optional[Callable[[int, int, str], object]]

class InputError(ValueError):
    """Bad input: every problem found, each naming its key (``problems``)."""

    problems: list[str]

class SimulationError(RuntimeError):
    """A run that failed (``step``, ``time``, ``quantity``, ``value``,
    ``history``, ``partial`` where they apply)."""

@final
class Case:
    """A validated case: every key of the case file, defaults filled in."""

    def __new__(cls, overrides: Optional[dict[str, Any]] = None) -> "Case": ...
    @staticmethod
    def table1() -> "Case": ...
    @staticmethod
    def load(path: str | PathLike[str]) -> "Case": ...
    @staticmethod
    def from_file(path: str | PathLike[str]) -> "Case": ...
    @staticmethod
    def from_toml(text: str) -> "Case": ...
    def replace(self, overrides: dict[str, Any]) -> "Case": ...
    def to_dict(self) -> dict[str, dict[str, Any]]: ...
    def to_toml(self) -> str: ...
    def __getitem__(self, key: str, /) -> Any: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...

@final
class Simulation:
    """A time-domain run stepped from Python."""

    def __new__(cls, case: Case) -> "Simulation": ...
    def step(self) -> dict[str, Any]: ...
    def run(self, steps: Optional[int] = None, progress: _Progress = None) -> dict[str, Any]: ...
    @property
    def state(self) -> dict[str, Any]: ...
    @property
    def history(self) -> dict[str, np.ndarray]: ...
    @property
    def wake(self) -> dict[str, np.ndarray]: ...
    @property
    def case(self) -> Case: ...
    @property
    def warnings(self) -> list[str]: ...
    def checkpoint(self) -> str: ...
    def __reduce__(self) -> tuple[Any, tuple[str, str]]: ...

def restore_simulation(case_toml: str, checkpoint: str) -> Simulation: ...
def simulate(case: Case, progress: _Progress = None) -> dict[str, Any]: ...
def theodorsen(case: Case) -> dict[str, Any]: ...
def flutter(
    case: Case,
    preset_angles: Optional[list[float]] = None,
    method: str = "time",
    convergence_levels: Optional[int] = None,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def damping(
    case: Case,
    speeds: list[float],
    preset_angles: Optional[list[float]] = None,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def stability(
    case: Case,
    speeds: Optional[list[float]] = None,
    preset_angles: Optional[list[float]] = None,
    levels: int = 3,
    terms: bool = False,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def lco(
    case: Case,
    wake_length: Optional[float] = None,
    hold_semichords: float = 40.0,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def bifurcation(
    case: Case,
    speeds: list[float],
    preset_angles: Optional[list[float]] = None,
    direction: str = "both",
    wake_length: Optional[float] = None,
    hold_semichords: float = 40.0,
    flutter_search: bool = True,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def harvest(
    case: Case,
    speeds: Optional[list[float]] = None,
    loads: Optional[list[float]] = None,
    hold_semichords: float = 40.0,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def continuation(
    case: Case,
    speeds: Optional[tuple[float, float]] = None,
    preset_angles: Optional[list[float]] = None,
    step: float = 0.05,
    max_points: int = 300,
    steps_per_period: int = 256,
    wake_length: float = 30.0,
    free_wake: float = 1.5,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def response(
    case: Case,
    input: str = "gust",
    frequencies: Optional[list[float]] = None,
) -> dict[str, Any]: ...
def study_plan(study: str | PathLike[str], out: str | PathLike[str]) -> dict[str, Any]: ...
def study_gather(dir: str | PathLike[str]) -> dict[str, Any]: ...

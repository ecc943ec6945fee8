# SPDX-License-Identifier: BSD-3-Clause
# The signatures of rrrsim for editors and type checkers (the docstrings are in __init__.py).
import os
from typing import Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, os.PathLike]
Sets = Union[Mapping[str, Any], Iterable[str], None]
ArrayLike = npt.ArrayLike
Columns = Dict[str, np.ndarray]

class UsageError(Exception): ...

class ConfigError(UsageError):
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    key: Optional[str]
    errors: List[str]

class Interrupted(Exception): ...

class Config:
    @property
    def yaml(self) -> str: ...
    @property
    def controllers(self) -> List[str]: ...
    @property
    def source(self) -> str: ...
    @property
    def warnings(self) -> List[str]: ...
    def with_set(self, set: Sets) -> Config: ...

ConfigLike = Union[Config, PathLike, Dict[str, Any], None]

def load_config(source: ConfigLike = ..., set: Sets = ...,
                base_dir: Optional[PathLike] = ...) -> Config: ...
def config() -> Config: ...

class ControllerRun:
    name: str
    status: str
    complete: bool
    trajectory: Columns
    torques: Columns

class RunResult:
    runs: List[ControllerRun]
    summary: List[Dict[str, Any]]
    table: str
    config_yaml: str
    out: Optional[str]
    def __getitem__(self, name: str) -> ControllerRun: ...
    def __iter__(self) -> Iterator[ControllerRun]: ...
    @property
    def status(self) -> Dict[str, str]: ...
    @property
    def ok(self) -> bool: ...
    def summary_frame(self) -> Any: ...

def run(config: ConfigLike = ..., out: Optional[PathLike] = ...,
        scenarios: bool = ...) -> RunResult: ...

class Progress:
    line: str
    fields: Dict[str, Any]
    generation: int
    evaluations: int
    best_fitness: float
    mean_fitness: float
    feasible_fraction: float
    def __getattr__(self, name: str) -> Any: ...

class TuneResult:
    tuned_config: Optional[Config]
    tuned_yaml: Optional[str]
    best: List[float]
    history: Columns
    summary: List[Dict[str, Any]]
    status: str
    table: str
    generations: int
    evaluations: int
    simulations: int
    torque_bound: float
    wall_s: float
    interrupted: bool
    infeasible: bool
    no_feasible_point: bool
    out: Optional[str]

def tune(config: ConfigLike = ..., threads: Optional[int] = ..., seed: Optional[int] = ...,
         progress: Optional[Callable[[Progress], Any]] = ...,
         out: Optional[PathLike] = ...) -> TuneResult: ...

def ik(config: ConfigLike, x: float, y: float, phi: float) -> Optional[np.ndarray]: ...
def fk(config: ConfigLike, q: Iterable[float]) -> np.ndarray: ...
def workspace(config: ConfigLike, grid: int = ..., phi: float = ...) -> Columns: ...

class Controller:
    name: str
    type: str
    actuator: int
    inputs: List[str]
    outputs: List[str]
    def tau(self, e: ArrayLike, de: ArrayLike, z: Optional[ArrayLike] = ...) -> np.ndarray: ...
    def eval(self, *inputs: ArrayLike
             ) -> Union[float, np.ndarray, Dict[str, Union[float, np.ndarray]]]: ...

def controller(config: ConfigLike, name: str, actuator: int = ...) -> Controller: ...

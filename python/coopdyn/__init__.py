"""coopdyn: several robots handling one object together — model, load sharing, simulation, control.

The C++ library's API with Python names, on NumPy arrays (float64, shapes as documented):

* robot models: ``puma560()``, ``robot_from_urdf_file(path)``, ``robot_from_dh(...)``; their data
  objects ``RobotData(model)``; the algorithms ``rnea``, ``crba``, ``aba``, ``frame_jacobian``,
  ``forward_kinematics``, energies and ``inverse_kinematics``, each ``f(model, data, q, ...)``;
* the cooperative system: ``CooperativeModel``, ``CooperativeData``, ``CooperativeState``,
  ``closed_chain_forward_dynamics``, internal forces, load distribution by each criterion
  (``distribute_load``, ``distribute_load_lexicographic``, ``LimitedLoadDistribution``), the linked
  mobile robots (``LinkedRobotChain``, ``contact_force_family``, ``share_sweep``, ...);
* scenario files: ``load_scenario(path)`` and ``run(scenario)``, the same run and summary as
  ``coopdyn run FILE --json``, with the time series as arrays; ``simulate(scenario, torques)`` and
  ``run_control(scenario, controller)`` close the loop through a Python callable;
  ``result.write_report(path)`` writes a run's HTML report, ``report(folder)`` that of a finished
  ``--out`` folder (``coopdyn run --report`` and ``coopdyn report``).

Errors: ``InputError`` (a ``ValueError``, with ``file``, ``line``, ``column``, ``field``) for bad
input, ``ValueError`` for misuse (``TypeError`` for a wrong dtype), ``NumericalError`` (an
``ArithmeticError``) when a problem cannot be solved as posed, ``InfeasibleError`` (a
``NumericalError``) when the physics forbids it, ``RunFailed`` (a ``NumericalError``) when a run
fails part-way, its partial result in ``.result``.
"""

from __future__ import annotations

import json as _json
import os as _os
from typing import Callable, Dict, List, Optional

import numpy as _np

from . import _coopdyn
from ._coopdyn import *  # noqa: F401,F403 — the C++ API, documented in _coopdyn.pyi
from ._coopdyn import InfeasibleError, InputError, NumericalError

__version__: str = _coopdyn.__version__


class RunFailed(NumericalError):
    """A run that failed numerically part-way (a singular configuration, a run past its limits).

    ``result`` holds what was computed up to the failure: a ``RunResult`` whose ``status`` is
    ``"failed"`` and whose ``summary["failed_at_s"]`` says when.
    """

    def __init__(self, message: str, result: "RunResult") -> None:
        super().__init__(message)
        self.result = result


class Table:
    """One table of a run (one CSV file of ``coopdyn run --out``): named columns, one row per sample.

    ``values`` is a (rows, columns) float64 array; ``table["time_s"]`` is one column (a view of
    ``values``); ``to_pandas()`` a DataFrame when pandas is installed.
    """

    def __init__(self, file: str, columns: List[str], values: _np.ndarray) -> None:
        self.file = file
        self.columns = list(columns)
        self.values = values
        self._index = {name: k for k, name in enumerate(self.columns)}

    def __getitem__(self, column: str) -> _np.ndarray:
        try:
            return self.values[:, self._index[column]]
        except KeyError:
            raise KeyError(f"{self.file} has no column '{column}'; its columns: {', '.join(self.columns)}") from None

    def __contains__(self, column: str) -> bool:
        return column in self._index

    def __len__(self) -> int:
        return self.values.shape[0]

    def to_pandas(self):
        """The table as a pandas DataFrame (needs pandas; coopdyn does not)."""
        import pandas  # noqa: PLC0415 — optional

        return pandas.DataFrame(self.values, columns=self.columns)

    def __repr__(self) -> str:
        return f"<coopdyn.Table {self.file}: {len(self)} rows × {len(self.columns)} columns>"


class RunResult:
    """What a run gives: ``summary``, the dict ``coopdyn run FILE --json`` prints, ``tables``, its
    time series or sweeps by CSV file name (``result.tables["joints.csv"]["time_s"]``), and
    ``scene``, what its report's 3D view draws (scene.json's text).
    """

    def __init__(self, kind: str, summary: dict, tables: Dict[str, Table], scene: str = "null") -> None:
        self.kind = kind
        self.summary = summary
        self.tables = tables
        self.scene = scene

    def write_report(self, path) -> str:
        """Writes the run's HTML report to path (a str or os.PathLike), as ``coopdyn run --report``
        does, and returns the path. InputError for a failed run (a failed run gets no report)."""
        tables = [(t.file, t.columns, t.values) for t in self.tables.values()]
        html = _coopdyn.report_html(_json.dumps(self.summary), self.scene, tables)
        _coopdyn.write_report_file(_os.fspath(path), html)
        return _os.fspath(path)

    @property
    def status(self) -> str:
        """``"completed"`` or ``"failed"`` (a run that failed part-way: its results up to then)."""
        return self.summary.get("status", "completed")

    def __getitem__(self, file: str) -> Table:
        return self.tables[file]

    def __repr__(self) -> str:
        return f"<coopdyn.RunResult {self.kind} ({self.status}): {', '.join(self.tables)}>"


def _result(kind: str, raw: dict) -> RunResult:
    summary = _json.loads(raw["summary"])
    tables = {file: Table(file, columns, values) for file, columns, values in raw["tables"]}
    result = RunResult(kind, summary, tables, raw["scene"])
    if result.status == "failed":
        raise RunFailed(summary.get("error") or "the run failed", result)
    return result


def robot_from_urdf_file(path, tool_link: str = "", gravity=None) -> RobotModel:  # noqa: F405
    """A model from a URDF file (a str or os.PathLike); tool_link names the tool frame (default:
    the deepest link), gravity (3,) m/s² in the base frame. InputError on a bad file."""
    return _coopdyn.robot_from_urdf_file(_os.fspath(path), tool_link, gravity)


def robot_from_dh_file(path, name: str = "dh_robot", convention: str = "standard") -> RobotModel:  # noqa: F405
    """A model from a DH table file (a header line of column names, then one row per joint)."""
    return _coopdyn.robot_from_dh_file(_os.fspath(path), name, convention)


def load_scenario(path) -> Scenario:  # noqa: F405
    """Reads and checks a scenario file of any kind (the files ``coopdyn run`` takes).

    Raises InputError naming the file, line, column and field of what is wrong.
    """
    return _coopdyn.load_scenario(_os.fspath(path))


def demo_scenario() -> Scenario:  # noqa: F405
    """The built-in demo: two PUMA 560 holding a box (``coopdyn demo``)."""
    return _coopdyn.load_scenario_from_string(_coopdyn.demo_scenario_text(), "<built-in demo>", ".")


def report(folder, output=None) -> str:
    """Writes the HTML report of a finished run's ``--out`` folder (``coopdyn report FOLDER``), by
    default to FOLDER/report.html, and returns its path. InputError when the folder is not that of
    a finished run."""
    return _coopdyn.write_report_of_folder(_os.fspath(folder), "" if output is None else _os.fspath(output))


def check(scenario: Scenario) -> dict:  # noqa: F405
    """What ``coopdyn check FILE --json`` prints, as a dict, for a scenario of any kind."""
    return _json.loads(_coopdyn.check_json(scenario))


def run(scenario: Scenario, progress: Optional[Callable[[float], None]] = None) -> RunResult:  # noqa: F405
    """Runs the task a scenario describes, as ``coopdyn run FILE --json`` does.

    The GIL is released while it runs; Ctrl-C stops it (KeyboardInterrupt). ``progress(fraction)``,
    when given, is called a few times a second. A run that fails part-way raises RunFailed with
    its partial result.
    """
    return _result(scenario.kind, _coopdyn.run_raw(scenario, progress))


def simulate(
    scenario: Scenario,  # noqa: F405
    torques: Callable[[float, CooperativeState], _np.ndarray],  # noqa: F405
    progress: Optional[Callable[[float], None]] = None,
) -> RunResult:
    """Simulates a cooperative scenario under a torque law written in Python.

    ``torques(t, state)`` returns the (N,) joint torques at time t and state (a CooperativeState);
    it is called at every integration stage (four times a step), or once per ``torque_period``
    when the scenario sets one. Slower than the built-in laws: each call crosses into Python.
    """
    return _result("simulation", _coopdyn.simulate_raw(scenario, torques, progress))


def run_control(
    scenario: Scenario,  # noqa: F405
    controller: Callable[[Measurement], _np.ndarray],  # noqa: F405
    progress: Optional[Callable[[float], None]] = None,
) -> RunResult:
    """Closes the loop of a cooperative scenario with a controller written in Python.

    ``controller(measurement)`` returns the (N,) joint torques for the reading (time, q, v, wrist
    wrenches, with the scenario's sensor noise); they are held until the next sampling instant
    (the scenario's ``controller.control_period``, 1 ms without a controller section). The metrics
    and tables are those of a built-in controller's run. Slower than a built-in controller.
    """
    result = _result("control", _coopdyn.run_control_raw(scenario, controller, progress))
    result.summary["controller"] = "python"
    return result

"""Resources: no leak over 10⁵ calls (resident memory flat), and the type stubs name exactly
what the extension module defines."""

import ast
import pathlib

import numpy as np
import pytest

import coopdyn
from coopdyn import _coopdyn

from conftest import EXAMPLES


def resident_kib():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4  # pages of 4 KiB


def growth_over(calls, function):
    for _ in range(calls // 10):  # warm up: NumPy's and pybind11's caches, the allocator's pools
        function()
    before = resident_kib()
    for _ in range(calls):
        function()
    return resident_kib() - before


def test_no_leak_over_a_hundred_thousand_calls():
    model = coopdyn.puma560()
    data = coopdyn.RobotData(model)
    q, v, a = np.random.default_rng(4).normal(size=(3, 6))

    def single_robot():
        coopdyn.rnea(model, data, q, v, a)
        coopdyn.crba(model, data, list(q))
        coopdyn.frame_jacobian(model, data, q, "tool")
        coopdyn.aba(model, data, q[::1], v, a)

    def refused():
        try:
            coopdyn.rnea(model, data, q[:5], v, a)
        except ValueError:
            pass

    assert growth_over(100_000, single_robot) < 1024  # KiB
    assert growth_over(100_000, refused) < 1024


def test_no_leak_over_repeated_scenario_runs_and_errors(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nrobots: [{name: a, builtin: puma560}]\nobject: {}\n")
    scenario = coopdyn.load_scenario(EXAMPLES / "deshpande-luntz-two-robot-lift.yaml")

    def runs():
        coopdyn.run(scenario)
        with pytest.raises(coopdyn.InputError):
            coopdyn.load_scenario(bad)

    assert growth_over(2_000, runs) < 2048


def public_names_of_the_stub():
    stub = pathlib.Path(coopdyn.__file__).with_name("_coopdyn.pyi")
    tree = ast.parse(stub.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return {n for n in names if not n.startswith("_")}


def test_the_stubs_name_what_the_module_defines():
    defined = {n for n in dir(_coopdyn) if not n.startswith("_")}
    assert public_names_of_the_stub() == defined


def test_every_function_and_class_has_a_docstring():
    undocumented = [n for n in dir(_coopdyn) if not n.startswith("_") and callable(getattr(_coopdyn, n))
                    and not (getattr(_coopdyn, n).__doc__ or "").strip()]
    assert undocumented == []

"""Scenario files from Python against the command-line tool: the same summary as `run --json`
and the same numbers as the CSV files of `run --out`, for every example; errors, partial
results, closed loops written in Python, and Ctrl-C."""

import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import coopdyn

from conftest import EXAMPLES, SOURCE

EXAMPLE_FILES = sorted(p.name for p in EXAMPLES.glob("*.yaml"))
KINDS = {"simulation", "control", "load_distribution", "mobile_lift", "general_contacts"}


def test_every_kind_of_run_has_an_example():
    assert {coopdyn.load_scenario(EXAMPLES / name).kind for name in EXAMPLE_FILES} == KINDS


@pytest.mark.parametrize("name", EXAMPLE_FILES)
def test_a_run_from_python_gives_the_command_lines_summary_and_files(name, cli, tmp_path):
    scenario = coopdyn.load_scenario(EXAMPLES / name)
    result = coopdyn.run(scenario)
    out = tmp_path / "out"
    completed = cli("run", EXAMPLES / name, "--json", "--out", out)
    assert completed.returncode == 0, completed.stderr
    expected = json.loads(completed.stdout)
    files = expected.pop("files")
    assert result.summary.pop("files") == []
    assert result.summary == expected
    assert sorted(result.tables) == sorted(os.path.basename(f) for f in files)
    for file, table in result.tables.items():
        header = (out / file).read_text().splitlines()[0].split(",")
        assert table.columns == header
        written = np.loadtxt(out / file, delimiter=",", skiprows=1, ndmin=2)
        assert table.values.shape == written.shape
        np.testing.assert_allclose(table.values, written, rtol=1e-11, atol=1e-300, err_msg=file)


@pytest.mark.parametrize("example", ["two-puma560-box.yaml", "unseren-two-puma560-transport.yaml",
                                     "deshpande-luntz-two-robot-lift.yaml", "mattone-deluca-finishing-cell.yaml"])
def test_check_gives_the_command_lines_summary_for_every_kind(cli, example):
    # A simulation, a closed loop, a lift and a general-contact cell: one io::checkScenario behind both.
    path = EXAMPLES / example
    completed = cli("check", path, "--json")
    assert completed.returncode == 0, completed.stderr
    assert coopdyn.check(coopdyn.load_scenario(path)) == json.loads(completed.stdout)


def test_check_runs_the_first_steps_as_the_command_line_does(cli, tmp_path):
    # A push the cell's integration cannot carry fails within its first steps: both checks say so.
    text = (EXAMPLES / "mattone-deluca-finishing-cell.yaml").read_text().replace("normal_force_N: 10", "normal_force_N: 1e4")
    path = tmp_path / "hard_push.yaml"
    path.write_text(text)
    completed = cli("check", path, "--json")
    assert completed.returncode == 1
    summary = coopdyn.check(coopdyn.load_scenario(path))
    assert summary == json.loads(completed.stdout)
    assert summary["ok"] is False and "energy balance drifted" in summary["start_failure"]


def test_a_scenario_error_names_the_file_line_and_field(tmp_path):
    text = (EXAMPLES / "two-puma560-box.yaml").read_text().replace("duration: 2.0", "duration: -2.0")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    line = 1 + text.splitlines().index(next(l for l in text.splitlines() if "duration: -2.0" in l))
    with pytest.raises(coopdyn.InputError) as raised:
        coopdyn.load_scenario(bad)
    error = raised.value
    assert isinstance(error, ValueError)
    assert error.file == str(bad) and error.line == line and error.field.endswith("duration")
    assert str(error).startswith(f"{bad}:{line}:")
    with pytest.raises(coopdyn.InputError, match="file not found|cannot open|does not exist"):
        coopdyn.load_scenario(tmp_path / "missing.yaml")


def test_a_run_that_fails_part_way_keeps_its_results(tmp_path):
    # The box left to fall, with a closure limit it cannot keep: it fails after a few samples.
    text = (EXAMPLES / "two-puma560-box.yaml").read_text().replace(
        "torques: hold", "torques: zero\n  limits: {closure_error_m: 1.0e-12}").replace("  squeeze_N: 5\n", "")
    scenario = coopdyn.load_scenario_from_string(text, "falling.yaml", str(EXAMPLES))
    with pytest.raises(coopdyn.RunFailed) as raised:
        coopdyn.run(scenario)
    failure = raised.value
    assert isinstance(failure, coopdyn.NumericalError) and isinstance(failure, ArithmeticError)
    partial = failure.result
    assert partial.status == "failed" and partial.summary["failed_at_s"] > 0
    time_s = partial.tables["joints.csv"]["time_s"]
    assert 0 < len(time_s) and time_s[-1] <= partial.summary["failed_at_s"] + 1e-12
    assert np.isfinite(partial.tables["joints.csv"].values).all()


def test_a_python_torque_law_reproduces_the_built_in_one():
    # The built-in `hold` law, written again in Python from the bound static_holding_torques.
    text = (EXAMPLES / "two-puma560-box.yaml").read_text().replace("duration: 2.0", "duration: 0.2")
    scenario = coopdyn.load_scenario_from_string(text, "box.yaml", str(EXAMPLES))
    model = scenario.model
    data = coopdyn.CooperativeData(model)
    squeeze = 5.0
    calls = []

    def hold(t, state):
        calls.append(t)
        return coopdyn.static_holding_torques(model, data, state, squeeze)

    python_run = coopdyn.simulate(scenario, hold)
    built_in = coopdyn.run(scenario)
    assert len(calls) >= 4 * 200  # every RK4 stage
    for file, table in built_in.tables.items():
        np.testing.assert_allclose(python_run.tables[file].values, table.values, rtol=1e-9, atol=1e-9, err_msg=file)


def test_a_python_controller_closes_the_loop_under_noise():
    # The holding torques of the measured state plus a joint PD about the start through the mass
    # matrix (10 rad/s): the box stays where it starts while the reference moves away, under the
    # scenario's sensor noise and 1 kHz sampling; without the controller's torques it collapses.
    scenario = coopdyn.load_scenario(EXAMPLES / "unseren-two-puma560-transport.yaml")
    model = scenario.model
    start = scenario.task.initial_state
    data = coopdyn.CooperativeData(model)
    readings = []

    def controller(measurement):
        readings.append(measurement.time)
        state = start.copy()
        state.q = measurement.q
        state.v = measurement.v
        hold = coopdyn.static_holding_torques(model, data, state)
        return hold + data.M @ (100.0 * (start.q - measurement.q) - 20.0 * measurement.v)

    result = coopdyn.run_control(scenario, controller)
    summary = result.summary
    assert summary["controller"] == "python" and summary["status"] == "completed"
    assert summary["control_updates"] == len(readings) == 3500
    assert np.all(np.diff(readings) > 0)
    travel = np.linalg.norm(scenario.task.object_pose_at(scenario.duration)[:3, 3] - start.X_WO[:3, 3])
    assert travel > 0.1
    assert summary["final_object_position_error_m"] == pytest.approx(travel, abs=1e-3)
    assert summary["max_closure_error_m"] < 1e-6
    # Collapsing, an arm reaches its joint's end stop first.
    with pytest.raises(coopdyn.RunFailed, match=r"robot 'right' joint 1 .* past its end stop"):
        coopdyn.run_control(scenario, lambda measurement: np.zeros(model.nv))

    with pytest.raises(ValueError, match=r"the controller: expected shape \(12,\), got \(3,\)"):
        coopdyn.run_control(scenario, lambda measurement: np.zeros(3))
    with pytest.raises(ZeroDivisionError):
        coopdyn.run_control(scenario, lambda measurement: 1 / 0)


def test_the_wrong_kind_of_scenario_is_refused():
    lift = coopdyn.load_scenario(EXAMPLES / "deshpande-luntz-two-robot-lift.yaml")
    assert lift.model is None and lift.chain is not None
    with pytest.raises(ValueError, match="needs a cooperative scenario"):
        coopdyn.simulate(lift, lambda t, state: np.zeros(1))


def test_ctrl_c_stops_a_long_run():
    script = f"""
import coopdyn, sys, time
text = open({str(EXAMPLES / 'two-puma560-box.yaml')!r}).read().replace('duration: 2.0', 'duration: 1000.0').replace('[0.02, 0, 0.01, 0, 0, 0.05]', '[0, 0, 0, 0, 0, 0]')
scenario = coopdyn.load_scenario_from_string(text, 'long.yaml', {str(EXAMPLES)!r})
print('started', flush=True)
try:
    coopdyn.run(scenario)
except KeyboardInterrupt:
    print('interrupted', flush=True)
    sys.exit(0)
sys.exit(1)
"""
    process = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=os.environ)
    assert process.stdout.readline().strip() == "started"
    time.sleep(1.0)
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    out, _ = process.communicate(timeout=20)
    assert process.returncode == 0 and "interrupted" in out
    assert time.monotonic() - sent < 5


def test_python_m_coopdyn_demo_runs():
    completed = subprocess.run([sys.executable, "-m", "coopdyn", "demo", "--json"], capture_output=True, text=True, timeout=120)
    assert completed.returncode == 0, completed.stderr
    assert json.loads(completed.stdout)["scenario"] == "two-puma560-box"


@pytest.mark.parametrize("script, scenario, key, pattern", [
    ("zhao_comparison.py", "zhao2000-two-puma262-disk.yaml", None, None),
    ("three_robot_lift.py", "deshpande-luntz-three-robot-lift.yaml", "best_friction", "the optimiser over the whole family: {:.3f}"),
])
def test_the_python_examples_run_and_print_the_runs_numbers(script, scenario, key, pattern):
    completed = subprocess.run([sys.executable, str(EXAMPLES / "python" / script)], capture_output=True, text=True, timeout=120)
    assert completed.returncode == 0, completed.stderr
    # The run's summary (equal to the command line's: test_a_run_from_python_gives_...).
    summary = coopdyn.run(coopdyn.load_scenario(EXAMPLES / scenario)).summary
    if key:
        assert pattern.format(summary[key]) in completed.stdout
    else:
        energy = summary["absolute_joint_energy_J"]["min_torque"]
        assert str(energy) in completed.stdout


def _page_data(path):
    """The data block of a report page, parsed."""
    html = pathlib.Path(path).read_text()
    start = html.index('<script id="coopdyn-data" type="application/json">')
    start = html.index(">", start) + 1
    return json.loads(html[start:html.index("</script>", start)])


@pytest.mark.parametrize("name", ["two-puma560-box.yaml", "zhao2000-two-puma262-disk.yaml",
                                  "deshpande-luntz-three-robot-lift.yaml"])
def test_a_report_from_python_is_the_command_lines(name, cli, tmp_path):
    result = coopdyn.run(coopdyn.load_scenario(EXAMPLES / name))
    assert result.write_report(tmp_path / "python.html") == str(tmp_path / "python.html")
    out = tmp_path / "out"
    completed = cli("run", EXAMPLES / name, "--quiet", "--out", out, "--report", tmp_path / "cli.html")
    assert completed.returncode == 0, completed.stderr
    assert coopdyn.report(out) == str(out / "report.html")
    mine, theirs, folder = (_page_data(p) for p in (tmp_path / "python.html", tmp_path / "cli.html", out / "report.html"))
    assert mine["analysis"] == theirs["analysis"] == result.kind
    for data in (mine, theirs, folder):
        data["summary"].pop("files")
    assert mine["summary"] == theirs["summary"] == folder["summary"]
    assert mine["scene"] == theirs["scene"] == folder["scene"]
    assert mine["tables"] == theirs["tables"]


def test_a_failed_run_and_a_folder_that_is_not_a_run_get_no_report(tmp_path):
    text = (EXAMPLES / "two-puma560-box.yaml").read_text().replace(
        "torques: hold", "torques: zero\n  limits: {closure_error_m: 1.0e-12}").replace("  squeeze_N: 5\n", "")
    with pytest.raises(coopdyn.RunFailed) as raised:
        coopdyn.run(coopdyn.load_scenario_from_string(text, "falling.yaml", str(EXAMPLES)))
    with pytest.raises(coopdyn.InputError, match="a failed run gets no report"):
        raised.value.result.write_report(tmp_path / "failed.html")
    assert not (tmp_path / "failed.html").exists()
    with pytest.raises(coopdyn.InputError, match="not the folder of a finished coopdyn run"):
        coopdyn.report(tmp_path)
    assert list(tmp_path.iterdir()) == []

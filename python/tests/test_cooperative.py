"""The cooperative, load-distribution and mobility bindings against the numbers the C++ runs
write (the command-line tool's CSV files and JSON), and against identities of the mechanics."""

import json

import numpy as np
import pytest

import coopdyn

from conftest import EXAMPLES


def csv_rows(path):
    header = path.read_text().splitlines()[0].split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


@pytest.fixture(scope="module")
def box_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("box")
    completed = cli("run", EXAMPLES / "two-puma560-box.yaml", "--out", out, "--quiet")
    assert completed.returncode == 0, completed.stderr
    return out


def test_the_first_sample_of_a_simulation_from_the_bound_dynamics(box_run):
    scenario = coopdyn.load_scenario(EXAMPLES / "two-puma560-box.yaml")
    model, state = scenario.model, scenario.task.initial_state
    data = coopdyn.CooperativeData(model)
    tau = coopdyn.static_holding_torques(model, data, state, 5.0)  # task.torques: hold, squeeze_N: 5
    coopdyn.closed_chain_forward_dynamics(model, data, state, tau, 20.0, 20.0)  # the simulation's Baumgarte gains
    header, rows = csv_rows(box_run / "joints.csv")
    np.testing.assert_allclose(rows[0, 3::3], tau, rtol=1e-10, atol=1e-9)
    header, rows = csv_rows(box_run / "contact_wrenches.csv")
    for i in range(model.num_robots):
        np.testing.assert_allclose(rows[0, 1 + 6 * i:7 + 6 * i], coopdyn.contact_wrench(model, data, data.F, i), rtol=1e-10, atol=1e-9)
    header, rows = csv_rows(box_run / "energy.csv")
    kinetic, potential = coopdyn.system_energy(model, data, state)
    np.testing.assert_allclose(rows[0, 1:3], [kinetic, potential], rtol=1e-10)
    header, rows = csv_rows(box_run / "internal_forces.csv")
    report = coopdyn.internal_force_report(model, data, data.F.copy())
    np.testing.assert_allclose(rows[0, 1:7], np.concatenate(report.internal_force), rtol=1e-9, atol=1e-9)
    assert rows[0, 7] == pytest.approx(report.tensions[0], rel=1e-10)


def test_star_and_kkt_forward_dynamics_agree_and_keep_the_closure():
    scenario = coopdyn.load_scenario(EXAMPLES / "two-puma560-box.yaml")
    model, state = scenario.model, scenario.task.initial_state
    data = coopdyn.CooperativeData(model)
    tau = np.random.default_rng(2).normal(0, 5, model.nv)
    coopdyn.closed_chain_forward_dynamics(model, data, state, tau)
    star = data.ddq.copy(), data.dV_WC.copy(), data.F.copy()
    coopdyn.kkt_forward_dynamics(model, data, state, tau)
    for s, k in zip(star, (data.ddq, data.dV_WC, data.F)):
        np.testing.assert_allclose(s, k, rtol=1e-8, atol=1e-8)
    # Static holding torques at rest leave the chain at rest.
    at_rest = state.copy()
    at_rest.v = np.zeros(model.nv)
    at_rest.V_WC = np.zeros(6)
    coopdyn.closed_chain_forward_dynamics(model, data, at_rest, coopdyn.static_holding_torques(model, data, at_rest))
    np.testing.assert_allclose(data.ddq, 0, atol=1e-9)
    np.testing.assert_allclose(data.dV_WC, 0, atol=1e-9)
    # The grasp matrix carries the object's weight: W F = [-m g; moment about C].
    W, F = data.W.copy(), data.F.copy()
    np.testing.assert_allclose((W @ F)[:3], -model.object.mass * model.gravity, atol=1e-9)


def test_a_cooperative_model_built_in_python_matches_the_scenarios():
    scenario = coopdyn.load_scenario(EXAMPLES / "two-puma560-box.yaml")
    built = scenario.model
    robots = [built.robot(i) for i in range(built.num_robots)]
    again = coopdyn.CooperativeModel(
        [coopdyn.CooperatingRobot(r.name, r.model, r.X_WB, r.end_effector) for r in robots],
        coopdyn.solid_box([0.4, 0.2, 0.1], 250.0),
        [coopdyn.Grasp(built.grasp(i).X_OG, built.grasp(i).contact) for i in range(built.num_robots)])
    state = scenario.task.initial_state
    tau = np.linspace(-3, 3, built.nv)
    first, second = coopdyn.CooperativeData(built), coopdyn.CooperativeData(again)
    coopdyn.closed_chain_forward_dynamics(built, first, state, tau)
    coopdyn.closed_chain_forward_dynamics(again, second, state, tau)
    np.testing.assert_allclose(first.ddq, second.ddq, rtol=1e-12, atol=1e-12)
    with pytest.raises(ValueError, match=r"X_WB: expected shape \(4, 4\)"):
        coopdyn.CooperatingRobot("r", coopdyn.puma560(), np.eye(3), "tool")
    with pytest.raises(coopdyn.InputError, match="contact"):
        coopdyn.Grasp(np.eye(4), "glued")


def test_the_parametrization_splits_load_and_squeeze():
    scenario = coopdyn.load_scenario(EXAMPLES / "two-puma560-box.yaml")
    model = scenario.model
    data = coopdyn.CooperativeData(model)
    coopdyn.update_closed_chain_terms(model, data, scenario.task.initial_state)
    W = data.W.copy()
    split = coopdyn.internal_force_parametrization(W)
    d, K = W.shape
    np.testing.assert_allclose(W @ split.Phi, np.eye(d), atol=1e-12)
    np.testing.assert_allclose(W @ split.Psi, 0, atol=1e-12)
    np.testing.assert_allclose(split.M_e @ split.Psi, np.eye(K - d), atol=1e-12)


def test_each_load_distribution_criterion_gives_the_runs_torques(cli, tmp_path):
    path = EXAMPLES / "zhao2000-two-puma262-disk.yaml"
    completed = cli("run", path, "--out", tmp_path, "--quiet")
    assert completed.returncode == 0, completed.stderr
    header, rows = csv_rows(tmp_path / "distribution.csv")
    scenario = coopdyn.load_scenario(path)
    task, model = scenario.task, scenario.model
    cdata, ddata = coopdyn.CooperativeData(model), coopdyn.LoadDistributionData(model)
    motion = coopdyn.ClosedChainMotion(model)
    columns = {c: [header.index(name) for name in header if name.endswith(f".tau_{c}_Nm")] for c in ("single", "min_torque", "min_power")}
    for row in rows[:: max(1, len(rows) // 7)]:
        coopdyn.closed_chain_motion_at(task, row[0], cdata, motion)
        coopdyn.update_dynamic_loads(model, cdata, ddata, motion)
        coopdyn.distribute_load_lexicographic(model, cdata, ddata, np.ones(model.nv))
        np.testing.assert_allclose(ddata.tau, row[columns["min_torque"]], rtol=1e-8, atol=1e-8)
        # The star-structured solve of the same criterion (rigid grasps, all joints actuated).
        coopdyn.distribute_load(model, cdata, ddata, np.ones(model.nv))
        np.testing.assert_allclose(ddata.tau, row[columns["min_torque"]], rtol=1e-8, atol=1e-8)
        # The paper's closed form with equal weights is the same minimum.
        coopdyn.distribute_load_closed_form(model, cdata, ddata, np.ones(model.nv))
        np.testing.assert_allclose(ddata.tau, row[columns["min_torque"]], rtol=1e-7, atol=1e-7)
        coopdyn.carry_alone(model, cdata, ddata, 0)  # single_robot: arm1
        np.testing.assert_allclose(ddata.tau, row[columns["single"]], rtol=1e-8, atol=1e-8)
        weights = coopdyn.minimum_power_weights(motion.state.v)
        coopdyn.distribute_load_lexicographic(model, cdata, ddata, weights)
        np.testing.assert_allclose(ddata.tau, row[columns["min_power"]], rtol=1e-8, atol=1e-8)
    # Within limits (the PUMA 262 of the paper have none given: the QP's optimum is the minimum torque).
    limited = coopdyn.LimitedLoadDistribution(model)
    outcome = limited.distribute(model, cdata, ddata, np.ones(model.nv))
    assert outcome.feasible and limited.num_inequalities == 0
    np.testing.assert_allclose(ddata.tau, row[columns["min_torque"]], rtol=1e-7, atol=1e-7)
    tight = coopdyn.CooperativeModel(
        [coopdyn.CooperatingRobot(r.name, r.model.with_effort_limits(np.full(r.model.nv, 1e-3)), r.X_WB, r.end_effector)
         for r in (model.robot(i) for i in range(model.num_robots))],
        model.object, [model.grasp(i) for i in range(model.num_robots)], model.gravity)
    outcome = coopdyn.LimitedLoadDistribution(tight).distribute(tight, cdata, ddata, np.ones(model.nv))
    assert not outcome.feasible and "limit" in outcome.infeasibility


def test_the_three_robot_lift_from_the_bound_mobility_functions(cli, tmp_path):
    path = EXAMPLES / "deshpande-luntz-three-robot-lift.yaml"
    completed = cli("run", path, "--json", "--out", tmp_path)
    assert completed.returncode == 0, completed.stderr
    summary = json.loads(completed.stdout)
    chain = coopdyn.load_scenario(path).chain
    family = coopdyn.contact_force_family(chain)
    forces = coopdyn.lift_forces(chain, family)
    demands = coopdyn.contact_demands(chain, forces)
    np.testing.assert_allclose([abs(d.traction) for d in demands], summary["traction_force_N"], rtol=1e-7, atol=1e-7)
    np.testing.assert_allclose([d.normal for d in demands], summary["normal_force_N"], rtol=1e-7)
    assert family.null_space.shape[1] == summary["redundancy"] == 1
    # The force family holds the chain: every member has the same resultant.
    np.testing.assert_allclose(family.Jc.T @ (family.particular + family.null_space[:, 0]), family.Jc.T @ family.particular, atol=1e-9)
    np.testing.assert_allclose(coopdyn.traction_shares(chain, forces)[:2], summary["traction_share"][:2], rtol=1e-9)
    assert coopdyn.equal_friction_share(chain, family) == pytest.approx(summary["equal_friction_share"], abs=1e-9)
    limits = coopdyn.tipping_limit_shares(chain, family)
    assert [(chain.robot(i).name, pytest.approx(share, abs=1e-9)) for i, share in limits] == \
        [(limit["robot"], limit["share"]) for limit in summary["tipping_limits"]]
    # The traction-share sweep of Figs. 7–8, against the run's table.
    header, rows = csv_rows(tmp_path / "share_sweep.csv")
    sweep = coopdyn.share_sweep(chain, family, 0.0, 1.0, 101)
    assert len(sweep) == rows.shape[0] == 101
    for sample, row in zip(sweep, rows):
        assert sample.share == pytest.approx(row[0], abs=1e-12)
        np.testing.assert_allclose([sample.demands[0].traction, sample.demands[0].normal], row[1:3], rtol=1e-9, atol=1e-9)


def test_the_two_robot_lift_from_the_bound_mobility_functions(cli, tmp_path):
    path = EXAMPLES / "deshpande-luntz-two-robot-lift.yaml"
    summary = json.loads(cli("run", path, "--json", "--out", tmp_path).stdout)
    chain = coopdyn.load_scenario(path).chain
    lift = summary["dynamic_lift"]
    ratio = lift["traction_force_N"][1] / lift["traction_force_N"][0]
    acceleration = coopdyn.acceleration_for_traction_ratio(chain, ratio)
    assert acceleration == pytest.approx(lift["acceleration_m_per_s2"], rel=1e-9)
    demands = coopdyn.contact_demands(chain, coopdyn.lift_forces(chain, coopdyn.contact_force_family(chain, acceleration)))
    np.testing.assert_allclose([d.friction_required for d in demands], lift["friction_required"], rtol=1e-7)
    assert chain.num_robots == 2
    family = coopdyn.contact_force_family(chain)
    optimum = coopdyn.minimise_friction_requirement(chain, family)
    assert optimum.feasible
    demands = coopdyn.contact_demands(chain, optimum.forces)
    assert max(d.friction_required for d in demands) == pytest.approx(optimum.max_friction, rel=1e-6)
    with pytest.raises(ValueError, match=r"f: expected shape"):
        coopdyn.contact_demands(chain, np.zeros(1))

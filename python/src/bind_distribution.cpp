// Load distribution (Zhao, Ren & Huang): the motion of the closed chain, its dynamic loads, and
// the joint torques that realise it by each criterion, with or without limits.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "coopdyn/cooperative/closed_chain_motion.hpp"
#include "coopdyn/distribution/load_distribution.hpp"
#include "coopdyn/distribution/load_limits.hpp"

namespace coopdyn::python {

namespace {

void bindMotion(py::module_& m) {
  py::class_<ClosedChainMotion>(m, "ClosedChainMotion", R"(The closed chain's motion at one instant: its state (q, v, X_WO, V_WC),
the joint accelerations ddq (N,) and the object's acceleration dV_WC (6,). Fields are copies.)")
      .def(py::init<const CooperativeModel&>(), py::arg("model"))
      .def_property(
          "state", [](const ClosedChainMotion& motion) { return motion.state; },
          [](ClosedChainMotion& motion, const CooperativeState& state) { motion.state = state; })
      .def_property(
          "ddq", [](const ClosedChainMotion& motion) { return motion.ddq; },
          [](ClosedChainMotion& motion, py::handle ddq) { motion.ddq = vectorCopy(ddq, motion.ddq.size(), "ddq"); })
      .def_property(
          "dV_WC", [](const ClosedChainMotion& motion) { return Eigen::Matrix<double, 6, 1>(motion.dV_WC); },
          [](ClosedChainMotion& motion, py::handle dV) { motion.dV_WC = vectorCopy(dV, 6, "dV_WC"); });
  m.def("complete_motion_from_object", &completeMotionFromObject, py::arg("model"), py::arg("data"), py::arg("motion"),
        py::arg("skip_robot") = -1,
        "Every robot's v and ddq from the object's twist and acceleration and joints q that close the grasps.");
  m.def("complete_motion_from_robot", &completeMotionFromRobot, py::arg("model"), py::arg("data"), py::arg("lead"),
        py::arg("motion"), "The object's and the other robots' motion from the lead robot's joints (its grasp rigid).");
}

void bindCriteria(py::module_& m) {
  py::class_<LoadDistributionData>(m, "LoadDistributionData", R"(The load distribution's work space and results, for one model.

Fields are views into this object's memory, overwritten by the next distribution.)")
      .def(py::init<const CooperativeModel&>(), py::arg("model"))
      .def_property_readonly("D", [](py::object self) { return view(self.cast<LoadDistributionData&>().D, self); },
                             "(N,) the arms' dynamic loads M ddq + C v + g (N m, N).")
      .def_property_readonly("P", [](py::object self) { return view(self.cast<LoadDistributionData&>().P, self); },
                             "(d,) the object's dynamic load, the wrench at C in world axes [f; n].")
      .def_property_readonly("tau", [](py::object self) { return view(self.cast<LoadDistributionData&>().tau, self); },
                             "(N,) the distributed joint torques.")
      .def_property_readonly("F", [](py::object self) { return view(self.cast<LoadDistributionData&>().F, self); },
                             "(K,) the contact wrench components, robot on object.");
  m.def("update_dynamic_loads", &updateDynamicLoads, py::arg("model"), py::arg("cdata"), py::arg("ddata"),
        py::arg("motion"), "D and P at a motion (Zhao eqs. 1–3), into ddata.");
  m.def(
      "minimum_power_weights", [](py::handle v, double rest) { return minimumPowerWeights(vectorCopy(v, -1, "v"), rest); },
      py::arg("v"), py::arg("rest") = 1e-9, "Weights of the minimum-input-power criterion: |v_j| scaled to a largest of 1.");
  m.def(
      "distribute_load",
      [](const CooperativeModel& model, const CooperativeData& cdata, LoadDistributionData& ddata, py::handle weights) {
        distributeLoad(model, cdata, ddata, vectorCopy(weights, model.nv(), "weights"));
      },
      py::arg("model"), py::arg("cdata"), py::arg("ddata"), py::arg("weights"),
      "Minimum Σ (w_j τ_j)² (Zhao eqs. 8–10) by the star-structured solve, into ddata.tau and ddata.F.");
  py::class_<LexicographicInfo>(m, "LexicographicInfo", "What the lexicographic solver found: the torque family's size and the equality residual.")
      .def_readonly("family_dimension", &LexicographicInfo::family_dimension)
      .def_readonly("left_to_level_two", &LexicographicInfo::left_to_level_two)
      .def_readonly("equality_residual", &LexicographicInfo::equality_residual);
  m.def(
      "distribute_load_lexicographic",
      [](const CooperativeModel& model, const CooperativeData& cdata, LoadDistributionData& ddata, py::handle weights,
         double criterion_tolerance) {
        return distributeLoadLexicographic(model, cdata, ddata, vectorCopy(weights, model.nv(), "weights"), criterion_tolerance);
      },
      py::arg("model"), py::arg("cdata"), py::arg("ddata"), py::arg("weights"), py::arg("criterion_tolerance") = 1e-2,
      "min ‖diag(w) τ‖², then min ‖τ‖² among its minimisers: any weights ≥ 0, passive joints, any contacts.");
  m.def(
      "distribute_load_closed_form",
      [](const CooperativeModel& model, const CooperativeData& cdata, LoadDistributionData& ddata, py::handle weights,
         int lead) { distributeLoadClosedForm(model, cdata, ddata, vectorCopy(weights, model.nv(), "weights"), lead); },
      py::arg("model"), py::arg("cdata"), py::arg("ddata"), py::arg("weights"), py::arg("lead") = 0,
      "The paper's closed form (Zhao eqs. 5–13), the lead robot's joints as generalized coordinates.");
  m.def("carry_alone", &carryAlone, py::arg("model"), py::arg("cdata"), py::arg("ddata"), py::arg("robot"),
        "One robot carries the object alone (rigid grasp); the others exert nothing.");
}

void bindLimits(py::module_& m) {
  py::class_<LimitedDistributionResult>(m, "LimitedDistributionResult", "Whether the limits can be met, and if not which and by how much.")
      .def_readonly("feasible", &LimitedDistributionResult::feasible)
      .def_readonly("iterations", &LimitedDistributionResult::iterations)
      .def_readonly("infeasibility", &LimitedDistributionResult::infeasibility, "Which limit or cone cannot be met, and by how much.")
      .def_readonly("violation", &LimitedDistributionResult::violation);
  py::class_<LimitedLoadDistribution>(m, "LimitedLoadDistribution",
                                      "Minimum Σ (w_j τ_j)² within torque limits and friction pyramids (a QP).")
      .def(py::init([](const CooperativeModel& model, bool torque_limits, int friction_facets, double minimum_normal_force) {
             return LimitedLoadDistribution(model, LoadLimitOptions{torque_limits, friction_facets, minimum_normal_force});
           }),
           py::arg("model"), py::kw_only(), py::arg("torque_limits") = true, py::arg("friction_facets") = 16,
           py::arg("minimum_normal_force") = 0.0)
      .def(
          "distribute",
          [](LimitedLoadDistribution& self, const CooperativeModel& model, const CooperativeData& cdata,
             LoadDistributionData& ddata, py::handle weights, bool warm_start) {
            return self.distribute(model, cdata, ddata, vectorCopy(weights, model.nv(), "weights"), warm_start);
          },
          py::arg("model"), py::arg("cdata"), py::arg("ddata"), py::arg("weights"), py::arg("warm_start") = true)
      .def_property_readonly("num_inequalities", &LimitedLoadDistribution::numInequalities)
      .def("describe_inequality", &LimitedLoadDistribution::describeInequality, py::arg("model"), py::arg("row"));
}

}  // namespace

void bindDistribution(py::module_& m) {
  bindMotion(m);
  bindCriteria(m);
  bindLimits(m);
}

}  // namespace coopdyn::python

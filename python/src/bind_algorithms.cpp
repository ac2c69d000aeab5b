// The single-robot algorithms as `f(model, *data.data, q, …)`: each writes into data and returns a
// view of its result there (valid until the next call with the same data object).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "robot_data.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/algorithms/inverse_kinematics.hpp"
#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"

namespace coopdyn::python {

namespace {

// A frame given by index or by name.
int frameArgument(const RobotModel& model, py::handle frame) {
  if (py::isinstance<py::str>(frame)) return model.frameIndex(frame.cast<std::string>());
  if (!py::isinstance<py::int_>(frame)) throw py::type_error("frame: expected an index or a name");
  const int index = frame.cast<int>();
  const int count = static_cast<int>(model.frames().size());
  if (index < 0 || index >= count) {
    throw py::index_error("frame " + std::to_string(index) + " out of range: robot '" + model.name() + "' has " +
                          std::to_string(count) + " frames");
  }
  return index;
}

constexpr const char* kViewNote = "\n\nReturns a view of the data object's result, overwritten by its next use.";

void bindDynamics(py::module_& m) {
  m.def(
      "rnea",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v, py::handle a) {
        const Eigen::Index n = model.nv();
        rnea(model, *data.data, VectorArgument(q, n, "q").map(), VectorArgument(v, n, "v").map(),
             VectorArgument(a, n, "a").map());
        return data.tau;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"),
      (std::string("Inverse dynamics: tau = M(q) a + C(q, v) v + g(q), (nv,), into data.tau.") + kViewNote).c_str());
  m.def(
      "nonlinear_effects",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v) {
        const Eigen::Index n = model.nv();
        nonLinearEffects(model, *data.data, VectorArgument(q, n, "q").map(), VectorArgument(v, n, "v").map());
        return data.tau;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
      (std::string("C(q, v) v + g(q), (nv,), into data.tau.") + kViewNote).c_str());
  m.def(
      "gravity_torques",
      [](const RobotModel& model, PythonRobotData& data, py::handle q) {
        gravityTorques(model, *data.data, VectorArgument(q, model.nv(), "q").map());
        return data.tau;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), (std::string("g(q), (nv,), into data.tau.") + kViewNote).c_str());
  m.def(
      "crba",
      [](const RobotModel& model, PythonRobotData& data, py::handle q) {
        crba(model, *data.data, VectorArgument(q, model.nv(), "q").map());
        return data.M;
      },
      py::arg("model"), py::arg("data"), py::arg("q"),
      (std::string("The joint-space mass matrix M(q), (nv, nv), both triangles, into data.M.") + kViewNote).c_str());
  m.def(
      "aba",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v, py::handle tau) {
        const Eigen::Index n = model.nv();
        aba(model, *data.data, VectorArgument(q, n, "q").map(), VectorArgument(v, n, "v").map(),
            VectorArgument(tau, n, "tau").map());
        return data.ddq;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"),
      (std::string("Forward dynamics (articulated-body algorithm): a = M⁻¹ (tau − C v − g), (nv,), into data.ddq.") +
       kViewNote).c_str());
  m.def(
      "coriolis_matrix",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v) {
        const Eigen::Index n = model.nv();
        coriolisMatrix(model, *data.data, VectorArgument(q, n, "q").map(), VectorArgument(v, n, "v").map());
        return data.C;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
      (std::string("The Coriolis matrix C(q, v), (nv, nv), with Ṁ − 2C skew-symmetric, into data.C.") + kViewNote).c_str());
  m.def(
      "compute_all_terms",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v) {
        const Eigen::Index n = model.nv();
        computeAllTerms(model, *data.data, VectorArgument(q, n, "q").map(), VectorArgument(v, n, "v").map());
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
      "data.M and data.tau = C v + g in one pass, with the link placements.");
  m.def(
      "kinetic_energy",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v) {
        const Eigen::Index n = model.nv();
        return kineticEnergy(model, *data.data, VectorArgument(q, n, "q").map(), VectorArgument(v, n, "v").map());
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "½ vᵀ M(q) v (J).");
  m.def(
      "potential_energy",
      [](const RobotModel& model, PythonRobotData& data, py::handle q) {
        return potentialEnergy(model, *data.data, VectorArgument(q, model.nv(), "q").map());
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "−Σ m_i gᵀ c_i (J), zero at the base frame's origin.");
}

void bindKinematics(py::module_& m) {
  py::enum_<ReferenceFrame>(m, "ReferenceFrame", "The axes a frame's velocity or Jacobian is expressed in.")
      .value("BASE", ReferenceFrame::kBase, "the robot's base frame 0, about the frame's origin (geometric Jacobian)")
      .value("LOCAL", ReferenceFrame::kLocal, "the frame's own axes, about its origin");
  m.def(
      "forward_kinematics",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v, py::handle a) {
        const Eigen::Index n = model.nv();
        const VectorArgument q_in(q, n, "q");
        if (v.is_none()) {
          forwardKinematics(model, *data.data, q_in.map());
        } else if (a.is_none()) {
          forwardKinematics(model, *data.data, q_in.map(), VectorArgument(v, n, "v").map());
        } else {
          forwardKinematics(model, *data.data, q_in.map(), VectorArgument(v, n, "v").map(), VectorArgument(a, n, "a").map());
        }
        updateFramePlacements(model, *data.data);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v") = py::none(), py::arg("a") = py::none(),
      "Link and frame placements at q (with v: link velocities; with a: accelerations), into data.");
  m.def(
      "frame_placement",
      [](const RobotModel& model, const PythonRobotData& data, py::handle frame) {
        demandDataFor(model, *data.data);
        return homogeneousMatrix(data.data->X_0F[static_cast<std::size_t>(frameArgument(model, frame))]);
      },
      py::arg("model"), py::arg("data"), py::arg("frame"),
      "(4, 4) pose of a frame in the base frame, from the last forward_kinematics (a copy).");
  m.def(
      "frame_velocity",
      [](const RobotModel& model, const PythonRobotData& data, py::handle frame, ReferenceFrame reference) {
        demandDataFor(model, *data.data);
        return sixVector(frameVelocity(model, *data.data, frameArgument(model, frame), reference));
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference") = ReferenceFrame::kBase,
      "(6,) twist [v; ω] of a frame, from the last forward_kinematics with v (a copy).");
  m.def(
      "frame_jacobian",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle frame, ReferenceFrame reference) {
        computeFrameJacobian(model, *data.data, VectorArgument(q, model.nv(), "q").map(), frameArgument(model, frame),
                             reference);
        return data.J;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"), py::arg("reference") = ReferenceFrame::kBase,
      (std::string("(6, nv) Jacobian of a frame at q, rows [linear; angular], into data.J.") + kViewNote).c_str());
  m.def(
      "frame_acceleration_bias",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v, py::handle frame, ReferenceFrame reference) {
        const Eigen::Index n = model.nv();
        return sixVector(frameAccelerationBias(model, *data.data, VectorArgument(q, n, "q").map(), VectorArgument(v, n, "v").map(),
                                               frameArgument(model, frame), reference));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("frame"),
      py::arg("reference") = ReferenceFrame::kBase, "(6,) J̇ v of a frame: its classical acceleration at zero a (a copy).");
}

void bindInverseKinematics(py::module_& m) {
  py::class_<InverseKinematicsResult<double>>(m, "InverseKinematicsResult", "What inverse_kinematics found.")
      .def_readonly("converged", &InverseKinematicsResult<double>::converged)
      .def_readonly("q", &InverseKinematicsResult<double>::q, "(nv,) the best configuration found.")
      .def_readonly("position_error", &InverseKinematicsResult<double>::position_error, "m, at q.")
      .def_readonly("orientation_error", &InverseKinematicsResult<double>::orientation_error, "rad, at q.")
      .def_readonly("iterations", &InverseKinematicsResult<double>::iterations)
      .def_readonly("message", &InverseKinematicsResult<double>::message, "Why it failed, in words; empty on success.")
      .def("__repr__", [](const InverseKinematicsResult<double>& r) {
        return std::string("<coopdyn.InverseKinematicsResult converged=") + (r.converged ? "True" : "False") +
               " iterations=" + std::to_string(r.iterations) + ">";
      });
  m.def(
      "inverse_kinematics",
      [](const RobotModel& model, PythonRobotData& data, py::handle frame, py::handle target, py::handle q_initial,
         int max_iterations, double position_tolerance, double orientation_tolerance, double damping, double max_step,
         bool respect_limits, bool orientation) {
        InverseKinematicsOptions options;
        options.max_iterations = max_iterations;
        options.position_tolerance = position_tolerance;
        options.orientation_tolerance = orientation_tolerance;
        options.damping = damping;
        options.max_step = max_step;
        options.respect_limits = respect_limits;
        options.orientation = orientation;
        const int f = frameArgument(model, frame);
        const Transform X_0F = transformArgument(target, "target");
        const VectorArgument q0(q_initial, model.nv(), "q_initial");
        py::gil_scoped_release release;
        return inverseKinematics(model, *data.data, f, X_0F, q0.map(), options);
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("target"), py::arg("q_initial"), py::kw_only(),
      py::arg("max_iterations") = 200, py::arg("position_tolerance") = 1e-10, py::arg("orientation_tolerance") = 1e-10,
      py::arg("damping") = 1e-6, py::arg("max_step") = 0.5, py::arg("respect_limits") = true,
      py::arg("orientation") = true,
      "Damped least squares from q_initial to the pose target (4, 4) of a frame in the base frame.");
}

}  // namespace

void bindAlgorithms(py::module_& m) {
  bindDynamics(m);
  bindKinematics(m);
  bindInverseKinematics(m);
}

}  // namespace coopdyn::python

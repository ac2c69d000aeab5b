// The cooperative system: robots holding one object through grasps, its state, its data object,
// and the closed chain's dynamics, energy and internal forces.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "coopdyn/cooperative/closed_chain_dynamics.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "coopdyn/cooperative/cooperative_data.hpp"
#include "coopdyn/cooperative/internal_forces.hpp"
#include "coopdyn/simulation/simulate.hpp"

namespace coopdyn::python {

namespace {

void bindParts(py::module_& m) {
  py::class_<RigidObject>(m, "RigidObject", "The object the robots hold: mass (kg), centre of mass in O (m), inertia about C in O's axes (kg m²).")
      .def(py::init([](const std::string& name, double mass, py::handle com_O, py::handle inertia_C) {
             RigidObject object;
             object.name = name;
             object.mass = mass;
             object.com_O = vectorCopy(com_O, 3, "com_O");
             object.inertia_C = matrixArgument(inertia_C, 3, 3, "inertia_C");
             validateObject(object, "RigidObject '" + name + "'");
             return object;
           }),
           py::arg("name"), py::arg("mass"), py::arg("com_O"), py::arg("inertia_C"))
      .def_readonly("name", &RigidObject::name)
      .def_readonly("mass", &RigidObject::mass)
      .def_readonly("com_O", &RigidObject::com_O)
      .def_readonly("inertia_C", &RigidObject::inertia_C);
  m.def("solid_box", [](py::handle size, double density) { return solidBox(vectorCopy(size, 3, "size"), density); },
        py::arg("size"), py::arg("density"), "A uniform box of edges size (3,) m and density kg/m³, O at its centre.");
  m.def("solid_cylinder", &solidCylinder, py::arg("radius"), py::arg("length"), py::arg("density"),
        "A uniform cylinder along O's z axis, O at its centre.");
  m.def("solid_sphere", &solidSphere, py::arg("radius"), py::arg("density"));

  py::class_<CooperatingRobot>(m, "CooperatingRobot", "A robot of the system: its model, base pose X_WB (4, 4) in the world, end-effector frame.")
      .def(py::init([](const std::string& name, const RobotModel& model, py::handle X_WB, py::handle end_effector) {
             const int frame = py::isinstance<py::str>(end_effector) ? model.frameIndex(end_effector.cast<std::string>())
                                                                     : end_effector.cast<int>();
             return CooperatingRobot{name, model, transformArgument(X_WB, "X_WB"), frame};
           }),
           py::arg("name"), py::arg("model"), py::arg("X_WB"), py::arg("end_effector"))
      .def_readonly("name", &CooperatingRobot::name)
      .def_readonly("model", &CooperatingRobot::model)
      .def_property_readonly("X_WB", [](const CooperatingRobot& r) { return homogeneousMatrix(r.X_WB); })
      .def_readonly("end_effector", &CooperatingRobot::end_effector);

  py::class_<Grasp>(m, "Grasp", "How a robot holds the object: the grasp frame G in O (4, 4), the contact type, Coulomb μ.")
      .def(py::init([](py::handle X_OG, const std::string& contact, double friction) {
             return Grasp{transformArgument(X_OG, "X_OG"), contactTypeFromName(contact), friction};
           }),
           py::arg("X_OG"), py::arg("contact") = "rigid", py::arg("friction") = 0.0,
           "contact: 'rigid', 'point_with_friction' or 'soft_finger'.")
      .def_property_readonly("X_OG", [](const Grasp& g) { return homogeneousMatrix(g.X_OG); })
      .def_property_readonly("contact", [](const Grasp& g) { return std::string(contactTypeName(g.contact)); })
      .def_readonly("friction", &Grasp::friction);
}

void bindModelAndState(py::module_& m) {
  py::class_<CooperativeModel>(m, "CooperativeModel", R"(Robots, the object and the grasps: immutable.

Joints are stacked robot by robot (N in all; robot i's start at joint_offset(i)); contact
components likewise (K in all). The object has d = 6 degrees of freedom (3 when planar).)")
      .def(py::init([](std::vector<CooperatingRobot> robots, RigidObject object, std::vector<Grasp> grasps,
                       py::handle gravity, bool planar) {
             return CooperativeModel(std::move(robots), std::move(object), std::move(grasps),
                                     vectorCopy(gravity, 3, "gravity"), planar);
           }),
           py::arg("robots"), py::arg("object"), py::arg("grasps"), py::arg("gravity") = Eigen::Vector3d(0, 0, -9.81),
           py::arg("planar") = false)
      .def_property_readonly("num_robots", &CooperativeModel::numRobots)
      .def("robot", &CooperativeModel::robot, py::arg("i"), py::return_value_policy::reference_internal)
      .def("grasp", &CooperativeModel::grasp, py::arg("i"), py::return_value_policy::reference_internal)
      .def_property_readonly("object", &CooperativeModel::object, py::return_value_policy::reference_internal)
      .def_property_readonly("robot_names",
                             [](const CooperativeModel& model) {
                               std::vector<std::string> names;
                               for (int i = 0; i < model.numRobots(); ++i) names.push_back(model.robot(i).name);
                               return names;
                             })
      .def_property_readonly("nv", &CooperativeModel::nv, "N: joints of every robot, stacked.")
      .def_property_readonly("num_actuated", &CooperativeModel::numActuated)
      .def_property_readonly("passive_joints", &CooperativeModel::passiveJoints, "Stacked indices of the passive joints.")
      .def_property_readonly("num_contact_components", &CooperativeModel::numContactComponents, "K.")
      .def_property_readonly("object_dof", &CooperativeModel::objectDof, "d: 6, or 3 when planar.")
      .def_property_readonly("planar", &CooperativeModel::planar)
      .def_property_readonly("gravity", [](const CooperativeModel& model) -> Eigen::Vector3d { return model.gravity(); })
      .def("joint_offset", &CooperativeModel::jointOffset, py::arg("robot"))
      .def("contact_offset", &CooperativeModel::contactOffset, py::arg("grasp"))
      .def("contact_dimension", &CooperativeModel::contactDimension, py::arg("grasp"))
      .def("joint_name", &CooperativeModel::jointName, py::arg("joint"), "'robot.joint' of a stacked joint index.")
      .def("__repr__", [](const CooperativeModel& model) {
        return "<coopdyn.CooperativeModel: " + std::to_string(model.numRobots()) + " robots, " +
               std::to_string(model.nv()) + " joints, " + std::to_string(model.numContactComponents()) +
               " contact components>";
      });

  py::class_<CooperativeState>(m, "CooperativeState", R"(The closed chain's state: joints q, v (N,), the object's pose X_WO (4, 4)
and its twist V_WC (6,) = [velocity of C; angular velocity] in world axes. Fields are copies.)")
      .def(py::init([](py::handle q, py::handle v, py::handle X_WO, py::handle V_WC) {
             const Eigen::VectorXd q_in = vectorCopy(q, -1, "q");
             const Eigen::VectorXd v_in = vectorCopy(v, q_in.size(), "v");
             const Eigen::Matrix<double, 6, 1> V = vectorCopy(V_WC, 6, "V_WC");
             return CooperativeState{q_in, v_in, transformArgument(X_WO, "X_WO"), Motion::FromVector(V)};
           }),
           py::arg("q"), py::arg("v"), py::arg("X_WO"), py::arg("V_WC"))
      .def_property(
          "q", [](const CooperativeState& s) { return s.q; },
          [](CooperativeState& s, py::handle q) { s.q = vectorCopy(q, s.q.size(), "q"); })
      .def_property(
          "v", [](const CooperativeState& s) { return s.v; },
          [](CooperativeState& s, py::handle v) { s.v = vectorCopy(v, s.v.size(), "v"); })
      .def_property(
          "X_WO", [](const CooperativeState& s) { return homogeneousMatrix(s.X_WO); },
          [](CooperativeState& s, py::handle X) { s.X_WO = transformArgument(X, "X_WO"); })
      .def_property(
          "V_WC", [](const CooperativeState& s) { return sixVector(s.V_WC); },
          [](CooperativeState& s, py::handle V) {
            s.V_WC = Motion::FromVector(Eigen::Matrix<double, 6, 1>(vectorCopy(V, 6, "V_WC")));
          })
      .def("copy", [](const CooperativeState& s) { return s; });
}

void bindData(py::module_& m) {
  py::class_<CooperativeData>(m, "CooperativeData", R"(The cooperative algorithms' work space and results, for one model.

Its fields are views into this object's memory, overwritten by the next algorithm that writes them.)")
      .def(py::init<const CooperativeModel&>(), py::arg("model"))
      .def_property_readonly("ddq", [](py::object self) { return view(self.cast<CooperativeData&>().ddq, self); },
                             "(N,) joint accelerations.")
      .def_property_readonly("dV_WC", [](py::object self) { return view(self.cast<CooperativeData&>().dV_WC, self); },
                             "(6,) the object's acceleration [a_C; α], world axes.")
      .def_property_readonly("F", [](py::object self) { return view(self.cast<CooperativeData&>().F, self); },
                             "(K,) contact wrench components, robot on object.")
      .def_property_readonly("W", [](py::object self) { return view(self.cast<CooperativeData&>().W, self); },
                             "(d, K) the grasp matrix: the object's wrench at C is W F.")
      .def_property_readonly("A", [](py::object self) { return view(self.cast<CooperativeData&>().A, self); },
                             "(K, N) the contact Jacobian.")
      .def_property_readonly("M", [](py::object self) { return view(self.cast<CooperativeData&>().M, self); },
                             "(N, N) the robots' block-diagonal mass matrix.")
      .def_property_readonly("h", [](py::object self) { return view(self.cast<CooperativeData&>().h, self); },
                             "(N,) C v + g of every robot.")
      .def_property_readonly("M_o", [](py::object self) { return view(self.cast<CooperativeData&>().M_o, self); },
                             "(6, 6) the object's inertia at C, world axes.")
      .def_property_readonly("constraint_velocity",
                             [](py::object self) { return view(self.cast<CooperativeData&>().constraint_velocity, self); },
                             "(K,) A v − Wᵀ V (zero on a closed chain).")
      .def("closure_error",
           [](const CooperativeData& data, int robot) {
             if (robot < 0 || robot >= static_cast<int>(data.closure_error.size())) throw py::index_error("robot out of range");
             return Eigen::Matrix<double, 6, 1>(data.closure_error[static_cast<std::size_t>(robot)]);
           },
           py::arg("robot"), "(6,) [p_E − p_G; rotation vector of R_WE R_WGᵀ] of a robot (a copy).");
}

void bindDynamics(py::module_& m) {
  m.def("update_closed_chain_terms", &updateClosedChainTerms, py::arg("model"), py::arg("data"), py::arg("state"),
        "Every robot's M and C v + g, the grasp kinematics W, A and the closure errors at the state, into data.");
  m.def(
      "closed_chain_forward_dynamics",
      [](const CooperativeModel& model, CooperativeData& data, const CooperativeState& state, py::handle tau, double alpha,
         double beta) {
        closedChainForwardDynamics(model, data, state, vectorCopy(tau, model.nv(), "tau"), {alpha, beta});
      },
      py::arg("model"), py::arg("data"), py::arg("state"), py::arg("tau"), py::arg("alpha") = 0.0, py::arg("beta") = 0.0,
      R"(The closed chain's accelerations and contact forces under joint torques tau (N,), into data.ddq,
data.dV_WC and data.F (star-structured solve; Baumgarte alpha, beta in 1/s). NumericalError naming
a robot whose contact Jacobian loses rank.)");
  m.def(
      "kkt_forward_dynamics",
      [](const CooperativeModel& model, CooperativeData& data, const CooperativeState& state, py::handle tau, double alpha,
         double beta) { kktForwardDynamics(model, data, state, vectorCopy(tau, model.nv(), "tau"), {alpha, beta}); },
      py::arg("model"), py::arg("data"), py::arg("state"), py::arg("tau"), py::arg("alpha") = 0.0, py::arg("beta") = 0.0,
      "The same solution from the dense KKT matrix (a reference for the star-structured one).");
  m.def(
      "static_holding_torques",
      [](const CooperativeModel& model, CooperativeData& data, const CooperativeState& state, double squeeze) {
        Eigen::VectorXd tau(model.nv());
        updateClosedChainTerms(model, data, state);
        staticHoldingTorques(model, data, state, tau,
                             squeeze == 0 ? Eigen::VectorXd() : squeezeTowardsCentre(model, squeeze));
        return tau;
      },
      py::arg("model"), py::arg("data"), py::arg("state"), py::arg("squeeze") = 0.0,
      "(N,) joint torques that hold the system still against gravity at the state (data's terms updated there\n"
      "first), with the minimum-norm contact wrenches and each grasp pushing squeeze N towards the centre of mass.");
  m.def(
      "system_energy",
      [](const CooperativeModel& model, CooperativeData& data, const CooperativeState& state) {
        const SystemEnergy e = systemEnergy(model, data, state);
        return py::make_tuple(e.kinetic, e.potential);
      },
      py::arg("model"), py::arg("data"), py::arg("state"), "(kinetic, potential) energy of robots and object, J.");
  m.def(
      "contact_wrench",
      [](const CooperativeModel& model, const CooperativeData& data, py::handle F, int grasp) {
        if (grasp < 0 || grasp >= model.numRobots()) throw py::index_error("grasp out of range");
        return sixVector(contactWrench(model, data, vectorCopy(F, model.numContactComponents(), "F"), grasp));
      },
      py::arg("model"), py::arg("data"), py::arg("F"), py::arg("grasp"),
      "(6,) [force; moment] of grasp i at its origin, world axes, robot on object, from components F (K,).");
  py::class_<ClosedChainMobility>(m, "ClosedChainMobility", "The closed chain's degrees of freedom and ranks at a state.")
      .def_readonly("mobility", &ClosedChainMobility::mobility, "Degrees of freedom of the closed chain.")
      .def_readonly("grasp_rank", &ClosedChainMobility::grasp_rank)
      .def_readonly("constraint_rank", &ClosedChainMobility::constraint_rank)
      .def_readonly("internal_force_dimension", &ClosedChainMobility::internal_force_dimension, "K − rank W.");
  m.def("closed_chain_mobility", [](const CooperativeModel& model, const CooperativeData& data) {
    return closedChainMobility(model, data);
  }, py::arg("model"), py::arg("data"), "From the last update_closed_chain_terms.");
}

void bindInternalForces(py::module_& m) {
  py::class_<InternalForceParametrization>(m, "InternalForceParametrization",
                                           "F = Φ P + Ψ e: the load-carrying part and the internal (squeeze) forces e.")
      .def_readonly("Phi", &InternalForceParametrization::Phi, "(K, d): W Φ = 1, M_e Φ = 0.")
      .def_readonly("Psi", &InternalForceParametrization::Psi, "(K, m): W Ψ = 0, M_e Ψ = 1.")
      .def_readonly("M_e", &InternalForceParametrization::M_e, "(m, K): e = M_e F.");
  m.def(
      "internal_force_parametrization",
      [](py::handle W, const std::string& choice, py::handle weight) {
        const Eigen::MatrixXd W_in = matrixArgument(W, -1, -1, "W");
        const Eigen::MatrixXd weight_in =
            weight.is_none() ? Eigen::MatrixXd() : matrixArgument(weight, W_in.cols(), W_in.cols(), "weight");
        return internalForceParametrization(W_in, internalForceChoiceFromName(choice), weight_in);
      },
      py::arg("W"), py::arg("choice") = "orthogonal", py::arg("weight") = py::none(),
      "choice: 'orthogonal', 'master_slave' or 'weighted' (with weight (K, K)).");
  py::class_<InternalForceReport>(m, "InternalForceReport", "The squeeze in a set of contact forces, grasp by grasp and pair by pair.")
      .def_readonly("internal_force", &InternalForceReport::internal_force, "Per grasp: squeeze force at G, world (N).")
      .def_readonly("internal_moment", &InternalForceReport::internal_moment, "Per grasp: squeeze moment at G (N m).")
      .def_readonly("max_internal_force", &InternalForceReport::max_internal_force)
      .def_readonly("tension_residual", &InternalForceReport::tension_residual)
      .def_property_readonly("tensions", [](const InternalForceReport& r) {
        std::vector<double> tensions;
        for (const auto& pair : r.pairs) tensions.push_back(pair.tension);
        return tensions;
      }, "Per pair of grasps (0-1, 0-2, …, 1-2, …): the tension along the line between them (N).");
  m.def(
      "internal_force_report",
      [](const CooperativeModel& model, const CooperativeData& data, py::handle F) {
        return internalForceReport(model, data, vectorCopy(F, model.numContactComponents(), "F"));
      },
      py::arg("model"), py::arg("data"), py::arg("F"), "The squeeze in contact components F (K,), grasp by grasp and pair by pair.");
  m.def("squeeze_towards_centre", &squeezeTowardsCentre, py::arg("model"), py::arg("magnitude"),
        "(K,) contact components of a squeeze: each grasp pushes magnitude N towards the centre of mass.");
}

}  // namespace

void bindCooperative(py::module_& m) {
  bindParts(m);
  bindModelAndState(m);
  bindData(m);
  bindDynamics(m);
  bindInternalForces(m);
}

}  // namespace coopdyn::python

#include "support/mujoco_oracle.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <Eigen/LU>

namespace coopdyn::test {

namespace {

std::string numbers(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out.precision(17);
  for (int i = 0; i < v.size(); ++i) out << (i ? " " : "") << v[i];
  return out.str();
}

std::string poseAttributes(const Transform& X) {
  const Eigen::Quaterniond q(X.rotation());
  return "pos=\"" + numbers(X.translation()) + "\" quat=\"" + numbers(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())) + "\"";
}

std::string inertial(const Inertia& I) {
  const Eigen::Matrix3d J = I.inertiaAboutCom();
  Eigen::VectorXd full(6);
  full << J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2);
  return "<inertial pos=\"" + numbers(I.com()) + "\" mass=\"" + numbers(Eigen::VectorXd::Constant(1, I.mass())) +
         "\" fullinertia=\"" + numbers(full) + "\"/>";
}

}  // namespace

std::string mjcfWeldedSystem(const CooperativeModel& model, const CooperativeState& state) {
  std::ostringstream xml;
  xml << "<mujoco model=\"coopdyn\"><compiler angle=\"radian\" inertiafromgeom=\"false\"/>"
      << "<option timestep=\"0.001\" gravity=\"" << numbers(model.gravity()) << "\" jacobian=\"dense\">"
      << "<flag contact=\"disable\"/></option><worldbody>";
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    // A serial chain: open one body per joint, close them all at the end.
    for (int j = 0; j < robot.model.nv(); ++j) {
      const auto& joint = robot.model.joint(j);
      const Transform X = joint.parent < 0 ? robot.X_WB * joint.X_PJ : joint.X_PJ;
      xml << "<body name=\"r" << i << "_l" << j << "\" " << poseAttributes(X) << "><joint name=\"r" << i << "_j" << j
          << "\" type=\"" << (joint.type == JointType::kRevolute ? "hinge" : "slide")
          << "\" axis=\"0 0 1\" limited=\"false\" damping=\"0\" armature=\"0\"/>" << inertial(robot.model.link(j).inertia);
    }
    for (int j = 0; j < robot.model.nv(); ++j) xml << "</body>";
  }
  xml << "<body name=\"object\" " << poseAttributes(state.X_WO) << "><freejoint/>"
      << inertial(model.object().inertiaInObjectFrame()) << "</body></worldbody><equality>";
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    const auto& ee = robot.model.frame(robot.end_effector);
    // Pose of the object in the end-effector's link when the grasp is closed: X_LE X_OG⁻¹.
    const Transform X_LO = ee.X_LF * model.grasp(i).X_OG.inverse();
    const Eigen::Quaterniond q(X_LO.rotation());
    Eigen::VectorXd relpose(7);
    relpose << X_LO.translation(), q.w(), q.x(), q.y(), q.z();
    xml << "<weld body1=\"r" << i << "_l" << ee.link << "\" body2=\"object\" relpose=\"" << numbers(relpose)
        << "\" solimp=\"0.9999 0.9999 0.001 0.5 2\" solref=\"0.02 1\"/>";
  }
  xml << "</equality></mujoco>";
  return xml.str();
}

MujocoSystem::MujocoSystem(const CooperativeModel& model, const CooperativeState& state) : coop_(model) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("coopdyn_mujoco_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << mjcfWeldedSystem(model, state);
  char error[1000] = "";
  m_ = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  std::filesystem::remove(file);
  if (!m_) throw std::runtime_error(std::string("MuJoCo refused the model: ") + error);
  d_ = mj_makeData(m_);
}

MujocoSystem::~MujocoSystem() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void MujocoSystem::setState(const CooperativeState& state, const Eigen::VectorXd& tau) {
  const int N = coop_.nv();
  for (int k = 0; k < N; ++k) {
    d_->qpos[k] = state.q[k];
    d_->qvel[k] = state.v[k];
    d_->qfrc_applied[k] = tau[k];
  }
  const Eigen::Quaterniond q(state.X_WO.rotation());
  for (int a = 0; a < 3; ++a) d_->qpos[N + a] = state.X_WO.translation()[a];
  d_->qpos[N + 3] = q.w();
  d_->qpos[N + 4] = q.x();
  d_->qpos[N + 5] = q.y();
  d_->qpos[N + 6] = q.z();
  // Free joint velocity: linear velocity of the body origin (world), angular velocity (body axes).
  const Eigen::Vector3d& omega = state.V_WC.angular();
  const Eigen::Vector3d p_WC = state.X_WO.transformPoint(coop_.object().com_O);
  const Eigen::Vector3d v_O = state.V_WC.linear() + omega.cross(state.X_WO.translation() - p_WC);
  const Eigen::Vector3d omega_O = state.X_WO.rotation().transpose() * omega;
  for (int a = 0; a < 3; ++a) {
    d_->qvel[N + a] = v_O[a];
    d_->qvel[N + 3 + a] = omega_O[a];
    d_->qfrc_applied[N + a] = 0;
    d_->qfrc_applied[N + 3 + a] = 0;
  }
}

Eigen::VectorXd MujocoSystem::forwardJointAccelerations() {
  mj_forward(m_, d_);
  return Eigen::Map<const Eigen::VectorXd>(d_->qacc, coop_.nv());
}

Eigen::VectorXd MujocoSystem::rigidKktJointAccelerations() const {
  const int nv = m_->nv, nefc = d_->nefc;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(nv, nv);
  mj_fullM(m_, M.data(), d_->qM);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(d_->efc_J, nefc, nv);
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(nv + nefc, nv + nefc);
  kkt.topLeftCorner(nv, nv) = M;
  kkt.topRightCorner(nv, nefc) = J.transpose();
  kkt.bottomLeftCorner(nefc, nv) = J;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv + nefc);
  for (int k = 0; k < nv; ++k) rhs[k] = d_->qfrc_applied[k] - d_->qfrc_bias[k];
  const Eigen::VectorXd x = kkt.fullPivLu().solve(rhs);
  return x.head(coop_.nv());
}

}  // namespace coopdyn::test

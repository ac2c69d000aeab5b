// The C++ side of the Python tests: reads one request per line on standard input, a JSON object
// {"robot": name or URDF path, "q": [...], "v": [...], "a": [...], "frame": k}, and prints the
// library's results for it as one JSON line, computed by the C++ API directly (no binding).
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/model/catalogue.hpp"
#include "coopdyn/model/urdf.hpp"

namespace {

using namespace coopdyn;

std::vector<double> values(const Eigen::MatrixXd& x) {
  std::vector<double> out;
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    for (Eigen::Index c = 0; c < x.cols(); ++c) out.push_back(x(r, c));  // row by row, as NumPy's ravel
  }
  return out;
}

Eigen::VectorXd vectorOf(const nlohmann::json& x) {
  const std::vector<double> v = x.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

nlohmann::json answer(const nlohmann::json& request) {
  const std::string name = request.at("robot");
  const RobotModel model = name.find(".urdf") != std::string::npos ? robotFromUrdfFile(name) : builtinRobot(name);
  RobotData data(model);
  const Eigen::VectorXd q = vectorOf(request.at("q")), v = vectorOf(request.at("v")), a = vectorOf(request.at("a"));
  const int frame = request.at("frame");
  nlohmann::json out;
  out["rnea"] = values(rnea(model, data, q, v, a));
  out["nonlinear_effects"] = values(nonLinearEffects(model, data, q, v));
  out["gravity_torques"] = values(gravityTorques(model, data, q));
  out["crba"] = values(crba(model, data, q));
  out["aba"] = values(aba(model, data, q, v, a));  // a as the torques
  out["coriolis_matrix"] = values(coriolisMatrix(model, data, q, v));
  out["kinetic_energy"] = kineticEnergy(model, data, q, v);
  out["potential_energy"] = potentialEnergy(model, data, q);
  out["frame_jacobian_base"] = values(computeFrameJacobian(model, data, q, frame, ReferenceFrame::kBase));
  out["frame_jacobian_local"] = values(computeFrameJacobian(model, data, q, frame, ReferenceFrame::kLocal));
  out["frame_acceleration_bias"] = values(frameAccelerationBias(model, data, q, v, frame, ReferenceFrame::kBase).toVector());
  computeAllTerms(model, data, q, v);
  out["compute_all_terms_M"] = values(data.M);
  out["compute_all_terms_tau"] = values(data.tau);
  forwardKinematics(model, data, q, v);
  const Transform& X = updateFramePlacement(model, data, frame);
  Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
  H.topLeftCorner<3, 3>() = X.rotation();
  H.topRightCorner<3, 1>() = X.translation();
  out["frame_placement"] = values(H);
  out["frame_velocity"] = values(frameVelocity(model, data, frame, ReferenceFrame::kBase).toVector());
  return out;
}

}  // namespace

int main() {
  std::string line;
  while (std::getline(std::cin, line)) {
    try {
      std::cout << answer(nlohmann::json::parse(line)).dump() << std::endl;
    } catch (const std::exception& error) {
      std::cout << nlohmann::json{{"error", error.what()}}.dump() << std::endl;
    }
  }
  return 0;
}

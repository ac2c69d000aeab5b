#include "coopdyn/model/catalogue.hpp"

#include <numbers>

#include "coopdyn/common/error.hpp"
#include "coopdyn/model/dh.hpp"

namespace coopdyn {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Inertia linkInertia(double mass, const Eigen::Vector3d& com, double ixx, double iyy, double izz) {
  return Inertia(mass, com, Eigen::Vector3d(ixx, iyy, izz).asDiagonal());
}

DhRow revolute(double a, double alpha, double d, double lower_deg, double upper_deg, const Inertia& inertia) {
  DhRow row;
  row.a = a;
  row.alpha = alpha;
  row.d = d;
  row.position_lower = lower_deg * kDeg;
  row.position_upper = upper_deg * kDeg;
  row.inertia = inertia;
  return row;
}

}  // namespace

RobotModel puma560() {
  constexpr double kHalfPi = std::numbers::pi / 2;
  // Corke, mdl_puma560: a, alpha, d; mass, r (centre of mass in DH frame i), I (diagonal).
  const std::vector<DhRow> rows = {
      revolute(0, kHalfPi, 0, -160, 160, linkInertia(0, {0, 0, 0}, 0, 0.35, 0)),
      revolute(0.4318, 0, 0, -45, 225, linkInertia(17.4, {-0.3638, 0.006, 0.2275}, 0.13, 0.524, 0.539)),
      revolute(0.0203, -kHalfPi, 0.15005, -225, 45, linkInertia(4.8, {-0.0203, -0.0141, 0.070}, 0.066, 0.086, 0.0125)),
      revolute(0, kHalfPi, 0.4318, -110, 170, linkInertia(0.82, {0, 0.019, 0}, 1.8e-3, 1.3e-3, 1.8e-3)),
      revolute(0, -kHalfPi, 0, -100, 100, linkInertia(0.34, {0, 0, 0}, 0.3e-3, 0.4e-3, 0.3e-3)),
      revolute(0, 0, 0, -266, 266, linkInertia(0.09, {0, 0, 0.032}, 0.15e-3, 0.15e-3, 0.04e-3)),
  };
  return robotFromDh("puma560", DhConvention::kStandard, rows);
}

RobotModel puma262() {
  // Zhao, Ren & Huang 2000, Table 1 (Craig's convention): a_{i-1} (mm), α_{i-1} (deg), d_i (mm).
  const double a[] = {0, 0, 198.1, 19.1, 0, 0};
  const double alpha[] = {0, -90, 0, -90, 90, -90};
  const double d[] = {0, 73, 51, 203, 0, 0};
  const double span_deg[] = {308, 314, 292, 578, 244, 534};
  std::vector<DhRow> rows;
  for (int i = 0; i < 6; ++i) {
    rows.push_back(revolute(a[i] * 1e-3, alpha[i] * kDeg, d[i] * 1e-3, -span_deg[i] / 2, span_deg[i] / 2, Inertia::Zero()));
  }
  return robotFromDh("puma262", DhConvention::kModified, rows);
}

RobotModel planar3r() {
  constexpr double kLength = 0.203;
  const double masses[] = {0.85, 0.85, 0.625};
  std::vector<DhRow> rows;
  for (int i = 0; i < 3; ++i) {
    // Uniform rod along x of DH frame i (modified DH: frame i sits at joint i).
    const double m = masses[i];
    const double I = m * kLength * kLength / 12;
    rows.push_back(revolute(i == 0 ? 0 : kLength, 0, 0, -180, 180, linkInertia(m, {kLength / 2, 0, 0}, 0, I, I)));
  }
  return robotFromDh("planar3r", DhConvention::kModified, rows, Transform::Translation({kLength, 0, 0}),
                     Eigen::Vector3d(0, -9.8, 0));
}

RobotModel scara() {
  // Modified DH, frame i at joint i. Joints 1, 2 about the vertical; joint 3 slides the quill down
  // (frame 3's z points down: α_2 = 180°); joint 4 turns the tool about it. Links as uniform rods.
  constexpr double kArm1 = 0.4, kArm2 = 0.25, kQuill = 0.3, kTool = 0.1;
  const double m1 = 10, m2 = 6, m3 = 1.5, m4 = 0.5;
  std::vector<DhRow> rows = {
      revolute(0, 0, 0, -150, 150, linkInertia(m1, {kArm1 / 2, 0, 0}, 0.01, m1 * kArm1 * kArm1 / 12, m1 * kArm1 * kArm1 / 12)),
      revolute(kArm1, 0, 0, -145, 145, linkInertia(m2, {kArm2 / 2, 0, 0}, 0.006, m2 * kArm2 * kArm2 / 12, m2 * kArm2 * kArm2 / 12)),
      revolute(kArm2, std::numbers::pi, 0, 0, 0, linkInertia(m3, {0, 0, 0}, m3 * kQuill * kQuill / 12, m3 * kQuill * kQuill / 12, 2e-4)),
      revolute(0, 0, 0, -360, 360, linkInertia(m4, {0, 0, kTool / 2}, m4 * kTool * kTool / 12, m4 * kTool * kTool / 12, 5e-5)),
  };
  rows[2].type = JointType::kPrismatic;
  rows[2].position_lower = 0;
  rows[2].position_upper = 0.2;
  return robotFromDh("scara", DhConvention::kModified, rows, Transform::Translation({0, 0, kTool}));
}

std::vector<std::string> builtinRobotNames() { return {"puma560", "puma262", "planar3r", "scara"}; }

RobotModel builtinRobot(const std::string& name) {
  if (name == "puma560") return puma560();
  if (name == "puma262") return puma262();
  if (name == "planar3r") return planar3r();
  if (name == "scara") return scara();
  std::string known;
  for (const auto& n : builtinRobotNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown built-in robot '" + name + "'; built-in robots are: " + known);
}

}  // namespace coopdyn

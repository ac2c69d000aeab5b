#include "coopdyn/cooperative/parallel_platform.hpp"

#include <cmath>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"
#include "coopdyn/spatial/rotation.hpp"

namespace coopdyn {

namespace {

constexpr double kDeg = M_PI / 180;

Eigen::Vector3d onCircle(double radius, double angle_deg) {
  return {radius * std::cos(angle_deg * kDeg), radius * std::sin(angle_deg * kDeg), 0};
}

// A uniform rod of mass m along z from z0 to z1 of its link frame.
Inertia rod(double mass, double z0, double z1) {
  const double length = std::abs(z1 - z0), transverse = mass * length * length / 12;
  return Inertia(mass, Eigen::Vector3d(0, 0, (z0 + z1) / 2), Eigen::Vector3d(transverse, transverse, 0).asDiagonal());
}

// A small ball (a joint's cross or ball) of mass m at the link origin.
Inertia ball(double mass) {
  const double radius = 0.02, moment = 0.4 * mass * radius * radius;
  return Inertia(mass, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(moment).asDiagonal());
}

// InputError naming the first leg whose length leaves the stroke.
void demandWithinStroke(const HexapodGeometry& geometry, const Eigen::Matrix<double, 6, 1>& lengths) {
  for (int i = 0; i < 6; ++i) {
    if (!(lengths[i] >= geometry.stroke_min && lengths[i] <= geometry.stroke_max)) {
      throw InputError("hexapod leg " + std::to_string(i + 1) + " would be " + formatNumber(lengths[i], 5) +
                       " m long, outside its stroke [" + formatNumber(geometry.stroke_min) + ", " +
                       formatNumber(geometry.stroke_max) + "] m");
    }
  }
}

// InputError where the six legs' lines (the rows [u_i; r_i × u_i] of the inverse Jacobian) span
// fewer than the plate's six directions: with the slides locked the plate would still move
// (a singular pose, or legs that coincide, which the message names).
void demandLegsHoldThePlate(const HexapodGeometry& geometry, const Transform& X_WP) {
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(hexapodInverseJacobian(geometry, X_WP));
  const int rank = numericalRank(Eigen::VectorXd(svd.singularValues()));
  if (rank == 6) return;
  std::string coincide;
  const double scale = geometry.base_points[0].norm() + geometry.plate_points[0].norm();
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t k = i + 1; k < 6; ++k) {
      if ((geometry.base_points[i] - geometry.base_points[k]).norm() <= 1e-9 * scale &&
          (geometry.plate_points[i] - geometry.plate_points[k]).norm() <= 1e-9 * scale) {
        coincide += (coincide.empty() ? "; legs " : ", legs ") + std::to_string(i + 1) + " and " + std::to_string(k + 1) + " coincide";
      }
    }
  }
  throw InputError("the hexapod's legs span only " + std::to_string(rank) +
                   " of the plate's 6 directions here: with its slides locked the plate could still move" + coincide);
}

RobotModel legModel(const HexapodGeometry& g, const std::string& name) {
  RobotModelBuilder builder(name);
  auto add = [&](const char* joint_name, int parent, JointType type, const Eigen::Vector3d& axis, bool actuated,
                 const Inertia& inertia) {
    Joint joint;
    joint.name = joint_name;
    joint.type = type;
    joint.parent = parent;
    joint.actuated = actuated;
    if (type == JointType::kPrismatic) {
      joint.position_lower = g.stroke_min;
      joint.position_upper = g.stroke_max;
    }
    return builder.addLink(std::string(joint_name) + "_link", joint, axis, inertia);
  };
  // Universal joint (x, then y) carrying the cylinder; the slide carrying the piston, its link
  // frame at the spherical joint's centre (q = L); the spherical joint (x, y, z).
  const int u_x = add("u_x", -1, JointType::kRevolute, Eigen::Vector3d::UnitX(), false, ball(g.joint_mass));
  const int u_y = add("u_y", u_x, JointType::kRevolute, Eigen::Vector3d::UnitY(), false, rod(g.cylinder_mass, 0, g.cylinder_length));
  const int slide = add("slide", u_y, JointType::kPrismatic, Eigen::Vector3d::UnitZ(), true, rod(g.piston_mass, -g.piston_length, 0));
  const int s_x = add("s_x", slide, JointType::kRevolute, Eigen::Vector3d::UnitX(), false, ball(g.joint_mass / 3));
  const int s_y = add("s_y", s_x, JointType::kRevolute, Eigen::Vector3d::UnitY(), false, ball(g.joint_mass / 3));
  const int s_z = add("s_z", s_y, JointType::kRevolute, Eigen::Vector3d::UnitZ(), false, ball(g.joint_mass / 3));
  builder.addFrame("plate_joint", s_z, Transform::Identity(), true);
  return std::move(builder).build();
}

}  // namespace

HexapodGeometry symmetricHexapod(double base_radius, double plate_radius, double base_half_angle, double plate_half_angle,
                                 double stroke_min, double stroke_max) {
  COOPDYN_DEMAND(base_radius > 0 && plate_radius > 0, "a hexapod needs positive radii");
  COOPDYN_DEMAND(0 < stroke_min && stroke_min < stroke_max, "a hexapod's stroke must satisfy 0 < min < max");
  HexapodGeometry g;
  const double tb = base_half_angle / kDeg, tp = plate_half_angle / kDeg;
  for (int j = 0; j < 3; ++j) {
    g.base_points[2 * j] = onCircle(base_radius, 120 * j + tb);
    g.plate_points[2 * j] = onCircle(plate_radius, 120 * j + 60 - tp);
    g.base_points[2 * j + 1] = onCircle(base_radius, 120 * (j + 1) - tb);
    g.plate_points[2 * j + 1] = onCircle(plate_radius, 120 * j + 60 + tp);
  }
  g.stroke_min = stroke_min;
  g.stroke_max = stroke_max;
  return g;
}

std::vector<CooperatingRobot> hexapodLegs(const HexapodGeometry& geometry, const std::string& prefix) {
  std::vector<CooperatingRobot> legs;
  for (int i = 0; i < 6; ++i) {
    const std::string name = prefix + std::to_string(i + 1);
    RobotModel model = legModel(geometry, name);
    const int tool = model.toolFrame();
    legs.push_back({name, std::move(model), Transform::Translation(geometry.base_points[static_cast<std::size_t>(i)]), tool});
  }
  return legs;
}

std::vector<Grasp> hexapodGrasps(const HexapodGeometry& geometry, const Transform& X_OP) {
  std::vector<Grasp> grasps;
  for (const Eigen::Vector3d& p : geometry.plate_points) grasps.push_back({X_OP * Transform::Translation(p)});
  return grasps;
}

Eigen::Matrix<double, 6, 1> hexapodLegLengths(const HexapodGeometry& geometry, const Transform& X_WP) {
  // L_i = |X_WP p_i − b_i|, refused outside the stroke and where the legs do not hold the plate.
  Eigen::Matrix<double, 6, 1> lengths;
  for (std::size_t i = 0; i < 6; ++i) {
    lengths[Eigen::Index(i)] = (X_WP.transformPoint(geometry.plate_points[i]) - geometry.base_points[i]).norm();
  }
  demandWithinStroke(geometry, lengths);
  demandLegsHoldThePlate(geometry, X_WP);
  return lengths;
}

Eigen::VectorXd hexapodLegJoints(const HexapodGeometry& geometry, const Transform& X_WP) {
  const Eigen::Matrix<double, 6, 1> lengths = hexapodLegLengths(geometry, X_WP);
  Eigen::VectorXd q(36);
  for (std::size_t i = 0; i < 6; ++i) {
    // The leg's direction u = Rx(α) Ry(β) e_z = (sin β, −sin α cos β, cos α cos β).
    const Eigen::Vector3d u = (X_WP.transformPoint(geometry.plate_points[i]) - geometry.base_points[i]).normalized();
    const double beta = std::asin(std::clamp(u.x(), -1.0, 1.0)), alpha = std::atan2(-u.y(), u.z());
    // The spherical joint turns the leg's frame to the plate's: Rx(a) Ry(b) Rz(c) = (Rx(α) Ry(β))ᵀ R_WP.
    const Eigen::Matrix3d M = (rotationX(alpha) * rotationY(beta)).transpose() * X_WP.rotation();
    const double b = std::asin(std::clamp(M(0, 2), -1.0, 1.0));
    const double a = std::atan2(-M(1, 2), M(2, 2)), c = std::atan2(-M(0, 1), M(0, 0));
    q.segment<6>(6 * Eigen::Index(i)) << alpha, beta, lengths[Eigen::Index(i)], a, b, c;
  }
  return q;
}

Eigen::Matrix<double, 6, 6> hexapodInverseJacobian(const HexapodGeometry& geometry, const Transform& X_WP) {
  Eigen::Matrix<double, 6, 6> J;
  for (std::size_t i = 0; i < 6; ++i) {
    const Eigen::Vector3d r = X_WP.rotation() * geometry.plate_points[i];
    const Eigen::Vector3d u = (X_WP.translation() + r - geometry.base_points[i]).normalized();
    J.row(Eigen::Index(i)) << u.transpose(), r.cross(u).transpose();
  }
  return J;
}

Transform hexapodPlatePose(const HexapodGeometry& geometry, const Eigen::Matrix<double, 6, 1>& lengths,
                           const Transform& guess) {
  // Newton on L(X) = lengths: δx = J⁻¹ (lengths − L(X)), p ← p + δp, R ← exp(δθ) R.
  demandWithinStroke(geometry, lengths);
  Transform X = guess;
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix<double, 6, 1> residual;
    for (std::size_t i = 0; i < 6; ++i) {
      residual[Eigen::Index(i)] =
          lengths[Eigen::Index(i)] - (X.transformPoint(geometry.plate_points[i]) - geometry.base_points[i]).norm();
    }
    if (residual.cwiseAbs().maxCoeff() < 1e-13) return X;
    const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(hexapodInverseJacobian(geometry, X));
    if (!(std::abs(lu.determinant()) > 1e-12)) {
      throw NumericalError("the hexapod's forward kinematics met a singular platform (the legs' Jacobian lost rank)");
    }
    const Eigen::Matrix<double, 6, 1> step = lu.solve(residual);
    X = Transform(rotationFromVector<double>(step.tail<3>()) * X.rotation(), X.translation() + step.head<3>());
  }
  throw NumericalError("the hexapod's forward kinematics did not converge: no plate pose has these leg lengths near the guess");
}

}  // namespace coopdyn

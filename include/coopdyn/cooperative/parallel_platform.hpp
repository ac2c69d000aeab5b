// A Gough–Stewart platform (hexapod) built from coopdyn's own closed-chain pieces: six legs, each
// a serial robot — a passive universal joint at the base (about x, then y), an actuated prismatic
// joint along the leg, a passive spherical joint at the plate (about x, y, z) — all holding the
// top plate P rigidly at their spherical joint's centre. The plate (and whatever it carries) is
// the cooperative system's object; the legs are six of its robots, and other robots may join.
//
// Kinematics in closed form (inverse) and by Newton (forward): leg i joins b_i (world) to p_i
// (plate), L_i = |X_WP p_i − b_i|, and δL_i = u_iᵀ δp + (R p_i × u_i)ᵀ δθ with u_i the unit leg.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopdyn/cooperative/cooperative_model.hpp"

namespace coopdyn {

struct HexapodGeometry {
  std::array<Eigen::Vector3d, 6> base_points;   ///< b_i, the universal joints' centres in the world (m)
  std::array<Eigen::Vector3d, 6> plate_points;  ///< p_i, the spherical joints' centres in P (m)
  double stroke_min = 0;                        ///< shortest leg L_i (m)
  double stroke_max = 1;                        ///< longest leg L_i (m)
  double cylinder_length = 0.3;                 ///< the cylinder, from b_i up the leg (m)
  double cylinder_mass = 1.5;                   ///< kg, a uniform rod
  double piston_length = 0.3;                   ///< the piston, from p_i down the leg (m)
  double piston_mass = 1.0;                     ///< kg, a uniform rod
  double joint_mass = 0.05;                     ///< kg: each universal joint's cross and spherical joint's ball
};

/// Base points in pairs at 0°, 120°, 240° ± base_half_angle on a circle of base_radius (z = 0),
/// plate points in pairs at 60°, 180°, 300° ± plate_half_angle on plate_radius (P's z = 0); leg
/// 2j from base 120j + θ_b to plate 120j + 60 − θ_p, leg 2j + 1 from base 120(j + 1) − θ_b to
/// plate 120j + 60 + θ_p.
HexapodGeometry symmetricHexapod(double base_radius, double plate_radius, double base_half_angle, double plate_half_angle,
                                 double stroke_min, double stroke_max);

/// The six legs, named prefix1 … prefix6: joints u_x, u_y (passive), slide (actuated, limited to
/// the stroke), s_x, s_y, s_z (passive); base frame at b_i with the world's axes; tool frame at
/// the spherical joint's centre, turned with it.
std::vector<CooperatingRobot> hexapodLegs(const HexapodGeometry& geometry, const std::string& prefix = "leg");

/// Rigid grasps of the plate at p_i, with P's axes; X_OP places the plate frame in the object's.
std::vector<Grasp> hexapodGrasps(const HexapodGeometry& geometry, const Transform& X_OP = Transform::Identity());

/// Inverse kinematics in closed form: the leg lengths that put the plate at X_WP. InputError
/// naming the leg when a length leaves the stroke, and where the legs' lines span fewer than the
/// plate's six directions (a singular pose, or coinciding legs, which it names).
Eigen::Matrix<double, 6, 1> hexapodLegLengths(const HexapodGeometry& geometry, const Transform& X_WP);

/// Every leg joint (6 × (u_x, u_y, L, s_x, s_y, s_z), stacked leg by leg) that puts the plate at
/// X_WP: the universal joint's angles from the leg's direction, the spherical joint's from the
/// rest of the plate's orientation (its XYZ angles). InputError as hexapodLegLengths.
Eigen::VectorXd hexapodLegJoints(const HexapodGeometry& geometry, const Transform& X_WP);

/// Forward kinematics by Newton from `guess`: the plate pose whose legs have these lengths.
/// NumericalError when it does not converge (a singular platform or lengths no pose has).
Transform hexapodPlatePose(const HexapodGeometry& geometry, const Eigen::Matrix<double, 6, 1>& lengths,
                           const Transform& guess);

/// The 6 × 6 inverse Jacobian: δL = J δx with δx = [δp; δθ] of the plate (world axes, P's origin).
Eigen::Matrix<double, 6, 6> hexapodInverseJacobian(const HexapodGeometry& geometry, const Transform& X_WP);

}  // namespace coopdyn

// The two systems the cooperative tests use, each with a closed initial configuration found by
// inverse kinematics: two planar 3R arms (Tinós & Terra's appendix) holding a bar, and two PUMA
// 560 holding a box.
#pragma once

#include <random>

#include "coopdyn/coopdyn.hpp"

namespace coopdyn::test {

struct CooperativeFixture {
  CooperativeModel model;
  CooperativeState state;  ///< closed, at rest
};

/// Bases at (0, 0) and (0.4, 0) m, bar 0.1 m long between the grasps, 2.5 kg, 0.0022 kg m²,
/// centre at (0.2, 0.3) m, level; gravity −9.8 ŷ (or zero). Rigid grasps unless told otherwise.
CooperativeFixture twoPlanarArmsHoldingBar(bool gravity = true, ContactType contact = ContactType::kRigid,
                                           std::vector<int> passive_joints_of_first = {});

/// PUMA 560 bases at (0, ∓0.5, 0), facing each other across a 0.4 × 0.2 × 0.1 m, 2 kg box
/// centred at (0.45, 0, 0.2); grasps on the box's ±y faces. Gravity −9.81 ẑ (or zero).
CooperativeFixture twoPuma560HoldingBox(bool gravity = true, const RobotModel& arm = puma560());

/// Two Franka Panda (the catalogue's seven-joint arm) side by side, bases at (0, ∓0.3, 0) facing
/// +x, holding a 0.3 × 0.2 × 0.1 m, 1.5 kg box centred at (0.5, 0, 0.55) by its ±y faces; each
/// arm's joints the grasp's inverse kinematics nearest [0, 0, 0, −90, ±90, 90, 0] deg.
CooperativeFixture twoPandasHoldingBox(bool gravity = true);

/// L PUMA 560 in a ring of radius 0.6 m around a 2 kg disk (radius 0.12 m) at height 0.25 m,
/// each holding the rim (rigidly, or by a contact whose normal points to the disk's axis); for
/// the scaling benchmarks and the friction-cone cases.
CooperativeFixture ringOfPuma560(int robots, const RobotModel& arm = puma560(), ContactType contact = ContactType::kRigid,
                                 double friction = 0.5);

/// A symmetric hexapod (base radius 0.3 m, plate 0.2 m, half angles 10°, stroke 0.35–0.6 m)
/// holding a 5 kg plate-with-workpiece (a 0.4 × 0.4 × 0.05 m box centred 0.03 m above P) at X_WP = (0, 0, 0.42) m, level; every leg joint from the closed-form kinematics.
CooperativeFixture hexapodHoldingPlate(bool gravity = true);

struct GeneralContactFixture {
  GeneralContactModel model;
  GeneralContactState state;  ///< on the contacts, at rest
};

/// Mattone & De Luca's finishing cell, dimensions assumed: the hexapod of hexapodHoldingPlate
/// carrying an 8 kg plate-with-workpiece whose top is a cylinder patch (radius 0.08 m, axis along
/// the plate's x, 0.1 m above it), and the catalogue SCARA (base at (−0.45, 0.1, 0.8) m) whose tool
/// slides on the patch's crest, free to turn about the world's z, under `friction`. s_F = `s_F`.
GeneralContactFixture finishingCell(const SlidingFriction& friction, const Eigen::Vector2d& s_F = {0.02, 0.0},
                                    bool gravity = true);

/// Velocities on the contacts: the task rates ṡ = [V_WC; ṡ_F; ṡ_K] and each robot's q̇_i = J_i⁻¹ T_i ṡ
/// (every robot's J_i square).
void setTaskVelocity(const GeneralContactModel& model, GeneralContactState& state, const Eigen::VectorXd& s_dot);

/// Joint and object velocities that satisfy the closure: a random combination of the null space
/// of [A, −Wᵀ], scaled so that the largest joint speed is `speed`.
void setRandomClosedChainVelocity(const CooperativeModel& model, CooperativeData& data, CooperativeState& state,
                                  std::mt19937& rng, double speed);

}  // namespace coopdyn::test

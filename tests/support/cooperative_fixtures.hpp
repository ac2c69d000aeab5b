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

/// L PUMA 560 in a ring of radius 0.6 m around a 2 kg disk (radius 0.12 m) at height 0.25 m,
/// each holding the rim (rigidly, or by a contact whose normal points to the disk's axis); for
/// the scaling benchmarks and the friction-cone cases.
CooperativeFixture ringOfPuma560(int robots, const RobotModel& arm = puma560(), ContactType contact = ContactType::kRigid,
                                 double friction = 0.5);

/// A symmetric hexapod (base radius 0.3 m, plate 0.2 m, half angles 10°, stroke 0.35–0.6 m)
/// holding a 5 kg plate-with-workpiece (a 0.4 × 0.4 × 0.05 m box centred 0.03 m above P) at X_WP = (0, 0, 0.42) m, level; every leg joint from the closed-form kinematics.
CooperativeFixture hexapodHoldingPlate(bool gravity = true);

/// Joint and object velocities that satisfy the closure: a random combination of the null space
/// of [A, −Wᵀ], scaled so that the largest joint speed is `speed`.
void setRandomClosedChainVelocity(const CooperativeModel& model, CooperativeData& data, CooperativeState& state,
                                  std::mt19937& rng, double speed);

}  // namespace coopdyn::test

// Load distribution under limits: joint-torque limits and friction cones at the non-rigid contacts
// turn the weighted least squares of load_distribution.hpp into a QP in the contact wrenches F,
//   min ½ ‖diag(w) (D + Aᵀ F)‖²   s.t.   W F = P,   (D + Aᵀ F)_p = 0 (passive),
//                                       −τ_max ≤ D + Aᵀ F ≤ τ_max,   F_i ∈ pyramid_i,
// solved by DenseQpSolver (warm-started along a trajectory).
//
// Cones: a point contact (or a soft finger's force) pushes along G's z in space, G's y in the
// plane. The exact cone ‖f_t‖ ≤ μ f_n is replaced by the pyramid of n facets inscribed in it,
//   cos θ_k f_x + sin θ_k f_y ≤ μ cos(π/n) f_n,   θ_k = 2πk/n,
// which never exceeds the true cone and contains the cone of μ cos(π/n): the friction it may leave
// unused is at most a fraction 1 − cos(π/n) of μ (1.9 % at n = 16). In the plane the cone is two
// facets and exact. A soft finger's torsional moment is not limited.
#pragma once

#include <string>
#include <vector>

#include "coopdyn/distribution/dense_qp.hpp"
#include "coopdyn/distribution/load_distribution.hpp"

namespace coopdyn {

struct LoadLimitOptions {
  bool torque_limits = true;        ///< each actuated joint's effort limit (infinite: none)
  int friction_facets = 16;         ///< facets of each spatial friction pyramid (≥ 3)
  double minimum_normal_force = 0;  ///< N, at every non-rigid contact
};

/// 1 − cos(π/n): the largest fraction of μ an n-facet inscribed pyramid leaves unused.
double frictionPyramidShortfall(int facets);

struct LimitedDistributionResult {
  bool feasible = true;
  int iterations = 0;         ///< active-set changes of the QP
  std::string infeasibility;  ///< which limit or cone cannot be met, and by how much
  double violation = 0;       ///< by how much, in the limit's unit (N m, N)
};

class LimitedLoadDistribution {
 public:
  /// Throws InputError for a friction coefficient ≤ 0 at a non-rigid contact, facets < 3 or a
  /// torque limit ≤ 0.
  explicit LimitedLoadDistribution(const CooperativeModel& model, const LoadLimitOptions& options = {});

  /// The minimum-weighted-torque distribution within the limits (weights > 0), from the last
  /// updateDynamicLoads; fills ddata.F and ddata.tau when feasible. Allocation-free.
  LimitedDistributionResult distribute(const CooperativeModel& model, const CooperativeData& cdata,
                                       LoadDistributionData& ddata, const Eigen::VectorXd& weights,
                                       bool warm_start = true);

  int numInequalities() const { return static_cast<int>(rows_.size()); }
  /// The limit behind inequality `row`, in words.
  std::string describeInequality(const CooperativeModel& model, int row) const;
  const DenseQpSolver& solver() const { return qp_; }

 private:
  enum class RowKind { kTorqueUpper, kTorqueLower, kFrictionFacet, kNormalForce };
  struct Row {
    RowKind kind;
    int robot;     ///< robot (torque rows) or grasp (contact rows)
    int index;     ///< joint of the robot (global), or facet number
    double limit;  ///< τ_max (N m), μ, or the minimum normal force (N)
  };

  std::vector<Row> rows_;
  std::vector<int> passive_;    ///< global indices of the passive joints
  Eigen::MatrixXd contact_rows_;  ///< constant rows of C acting on F (cones, normal forces)
  Eigen::VectorXd contact_rhs_;
  Eigen::MatrixXd AQ_, H_, E_, C_;
  Eigen::VectorXd g_, e_, c_;
  DenseQpSolver qp_;
};

}  // namespace coopdyn

// The star-structured elimination shared by closed-chain forward dynamics and load distribution
// (docs/derivations.md §2). Robots couple only through the object, so each robot i is eliminated
// through its contact components on its own and adds a d × d term to one object system:
//   (S₀ + Σ_i W_i G_i⁻¹ W_iᵀ) x = s₀ + Σ_i W_i G_i⁻¹ g_i,
//   G_i = A_i Q_i⁻¹ A_iᵀ,   g_i = A_i Q_i⁻¹ r_i + b_i,
// then F_i = G_i⁻¹ (g_i − W_iᵀ x) and, when asked, s_i = Q_i⁻¹ (r_i − A_iᵀ F_i).
// Q_i is a joint-space metric: the mass matrix M_i in forward dynamics (x = V̇, F the contact
// wrenches, s = q̈, r = τ − h, b the stabilized closure bias), the inverse squared weights W_τ⁻² in
// load distribution (x = λ, F = −F_i, r = D, b = 0). The cost grows linearly with the robots.
//
// Each robot's route is chosen once, when the engine is made for a model:
//   a 6-joint arm with a rigid grasp in space (A_i square): one LU factorization of A_i, with
//     P = A_i⁻¹ W_iᵀ, u = A_i⁻¹ b_i: W_i G_i⁻¹ W_iᵀ = Pᵀ Q_i P, W_i G_i⁻¹ g_i = Pᵀ (r_i + Q_i u),
//     s_i = P x − u, F_i = A_i⁻ᵀ (r_i − Q_i s_i);
//   a 7-joint arm with a rigid grasp in space: the general route at compile-time sizes;
//   anything else (general): Q_i = L Lᵀ, X = L⁻¹ A_iᵀ, G_i = Xᵀ X = S Sᵀ, Z = S⁻¹ W_iᵀ,
//     z = S⁻¹ g_i with g_i = Xᵀ L⁻¹ r_i + b_i; the robot adds Zᵀ Z and Zᵀ z.
// Allocation-free after construction; the workspace is the engine's own.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "coopdyn/cooperative/cooperative_model.hpp"

namespace coopdyn {

struct CooperativeData;

class StarElimination {
 public:
  using ObjectMatrix = CooperativeModel::ObjectMatrix;
  using ObjectVector = CooperativeModel::ObjectVector;

  /// Why a solve failed (the caller words it for its problem).
  enum class Failure {
    kNone,
    kMetricNotPositiveDefinite,  ///< Q_i of `robot` is not positive definite
    kContactDegenerate,          ///< G_i of `robot` is singular: A_i loses rank
    kObjectSystemSingular,       ///< the object system is not positive definite
    kTermsNotFinite              ///< a block of `robot` (Q_i, r_i, A_i, W_i or b_i) is not finite
  };
  struct Outcome {
    Failure failure = Failure::kNone;
    int robot = -1;
    bool ok() const { return failure == Failure::kNone; }
  };

  /// pivot_tolerance: a Cholesky pivot below it times the largest diagonal entry counts as zero
  /// (Q_i, G_i and the object system; the square route's LU keeps 1e-12).
  StarElimination(const CooperativeModel& model, double pivot_tolerance);

  /// Eliminates every robot and solves the object system. Reads A, W (and X_WG, r_CG on the
  /// square route) from data, Q's diagonal blocks (N × N), r (N) and b (K, or null for zero);
  /// `system` (d × d; its lower triangle is read) and `rhs` hold S₀ and s₀ and are overwritten:
  /// rhs with x.
  Outcome solve(const CooperativeModel& model, const CooperativeData& data, const Eigen::MatrixXd& Q,
                const Eigen::VectorXd& r, const Eigen::VectorXd* b, ObjectMatrix& system, ObjectVector& rhs);

  /// After solve: F (K) and, when s is given, s (N).
  void recover(const CooperativeModel& model, const CooperativeData& data, const ObjectVector& x, Eigen::VectorXd& F,
               Eigen::VectorXd* s) const;

  bool madeFor(const CooperativeModel& model) const;

 private:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  enum class Route { kSquareRigidArm, kSevenJointRigidArm, kGeneral };

  // What the elimination of robot i leaves for its recovery.
  struct Robot {
    Route route = Route::kGeneral;
    Eigen::MatrixXd L;  ///< n × n: lower Cholesky factor of Q_i (general routes)
    Eigen::MatrixXd X;  ///< n × k: L⁻¹ A_iᵀ
    SmallMatrix S;      ///< k × k: lower Cholesky factor of G_i
    SmallMatrix Z;      ///< k × d: S⁻¹ W_iᵀ
    SmallVector z;      ///< k: S⁻¹ g_i
    Eigen::VectorXd y;  ///< n: L⁻¹ r_i (general routes), r_i (square route)
    Matrix6 P;          ///< A_i⁻¹ W_iᵀ (square route)
    Vector6 u;          ///< A_i⁻¹ b_i (square route)
    Matrix6 Q;          ///< Q_i (square route)
  };

  static bool termsFinite(const CooperativeModel& model, const CooperativeData& data, const Eigen::MatrixXd& Q,
                          const Eigen::VectorXd& r, const Eigen::VectorXd* b, int i);
  Failure eliminateGeneral(const CooperativeModel& model, const CooperativeData& data, const Eigen::MatrixXd& Q,
                        const Eigen::VectorXd& r, const Eigen::VectorXd* b, int i, ObjectMatrix& system,
                        ObjectVector& rhs);
  template <int n>
  Failure eliminateRigidArm(const CooperativeModel& model, const CooperativeData& data, const Eigen::MatrixXd& Q,
                         const Eigen::VectorXd& r, const Eigen::VectorXd* b, int i, ObjectMatrix& system,
                         ObjectVector& rhs);
  Failure eliminateSquareRigidArm(const CooperativeModel& model, const CooperativeData& data, const Eigen::MatrixXd& Q,
                               const Eigen::VectorXd& r, const Eigen::VectorXd* b, int i, ObjectMatrix& system,
                               ObjectVector& rhs);
  void recoverGeneral(const CooperativeModel& model, const ObjectVector& x, int i, Eigen::VectorXd& F,
                      Eigen::VectorXd* s) const;
  template <int n>
  void recoverRigidArm(const CooperativeModel& model, const ObjectVector& x, int i, Eigen::VectorXd& F,
                       Eigen::VectorXd* s) const;
  void recoverSquareRigidArm(const CooperativeModel& model, const CooperativeData& data, const ObjectVector& x, int i,
                             Eigen::VectorXd& F, Eigen::VectorXd* s) const;

  std::vector<Robot> robots_;
  int object_dof_ = 0;
  double pivot_tolerance_;
};

}  // namespace coopdyn

#include "common/scalar_eigen.hpp"

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/algorithms/kinematics.hpp"

namespace coopdyn {

// C = Σ_i J_iᵀ (I_i J̇_i + B_i J_i), all in frame 0 about its origin: J_i is link i's spatial
// Jacobian (column j: S_j in frame 0), J̇_i column j = v_j × S_j, and
// B_i m = ½ (v_i ×* I_i m − I_i (v_i × m) + m ×* I_i v_i). Then C q̇ = Σ J_iᵀ (I_i J̇_i q̇ + v_i ×* I_i v_i)
// and Ṁ − 2C = Σ (J̇ᵀIJ − JᵀIJ̇) − Jᵀ (I v)×̄ J is skew-symmetric (docs/derivations.md).
template <typename Scalar>
const typename RobotDataTpl<Scalar>::MatrixX& coriolisMatrix(const RobotModelTpl<Scalar>& model,
                                                             RobotDataTpl<Scalar>& data,
                                                             const ConstVectorRef<Scalar>& q,
                                                             const ConstVectorRef<Scalar>& v) {
  using MotionT = MotionTpl<Scalar>;
  using ForceT = ForceTpl<Scalar>;
  forwardKinematics(model, data, q, v);
  const int n = model.nv();
  // Columns of J (S_j in frame 0) and J̇ (v_j × S_j in frame 0), for every joint j.
  auto& S0 = data.J0;
  auto& dS0 = data.dJ;
  for (int j = 0; j < n; ++j) {
    const auto& X_0j = data.X_0L[static_cast<std::size_t>(j)];
    const MotionT S = X_0j.act(data.S[static_cast<std::size_t>(j)]);
    const MotionT v_j = X_0j.act(data.v[static_cast<std::size_t>(j)]);
    S0.col(j) = S.toVector();
    dS0.col(j) = v_j.cross(S).toVector();
  }
  data.C.setZero();
  for (int i = 0; i < n; ++i) {
    const auto& X_0i = data.X_0L[static_cast<std::size_t>(i)];
    const InertiaTpl<Scalar> I = X_0i.act(model.link(i).inertia);
    const MotionT v_i = X_0i.act(data.v[static_cast<std::size_t>(i)]);
    const ForceT h_i = I * v_i;
    for (int c = i; c >= 0; c = model.joint(c).parent) {
      const MotionT S_c = MotionT::FromVector(S0.col(c));
      const ForceT column = I * MotionT::FromVector(dS0.col(c)) +
                           (crossForce(v_i, I * S_c) - I * v_i.cross(S_c) + crossForce(S_c, h_i)) * Scalar(0.5);
      for (int r = i; r >= 0; r = model.joint(r).parent) {
        data.C(r, c) += column.dot(MotionT::FromVector(S0.col(r)));
      }
    }
  }
  return data.C;
}

template const Eigen::MatrixXd& coriolisMatrix<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                                       const ConstVectorRef<double>&);

}  // namespace coopdyn
